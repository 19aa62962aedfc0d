// Point Jacobian: how the world velocity of a body-fixed point depends on v.
#pragma once

#include "chitin/data.h"

namespace chitin {

/// J (3 x nv) with  point_velocity_world = J v  for the point `local_point`
/// (body coordinates) on `body`. Needs body_pose_world from forwardKinematics.
/// Columns of dofs that do not move the body are zero. J^T F maps a world
/// force F at the point to generalized forces.
template <typename Scalar>
void pointJacobian(const ModelTpl<Scalar>& model, const DataTpl<Scalar>& data, int body,
                   const Vec3Tpl<Scalar>& local_point, typename ModelTpl<Scalar>::PointJacobianRef jacobian);

extern template void pointJacobian(const Model&, const Data&, int, const Vec3&, Model::PointJacobianRef);

}  // namespace chitin
