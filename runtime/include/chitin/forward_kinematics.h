// Forward kinematics: the pose and spatial velocity of every body, and the
// position / velocity of any point on any body.
#pragma once

#include "chitin/data.h"

namespace chitin {

/// Poses only.
///   q (nq) -> data.body_pose_parent, data.body_pose_world (nbody)
template <typename Scalar>
void forwardKinematics(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                       const typename ModelTpl<Scalar>::ConstVectorRef& q);

/// Poses, velocities and velocity-product accelerations.
///   q (nq), v (nv) -> body_pose_parent, body_pose_world, body_velocity
///   (body coordinates), body_bias_acceleration = v_i x (S_i qd_i) (nbody)
template <typename Scalar>
void forwardKinematics(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                       const typename ModelTpl<Scalar>::ConstVectorRef& q,
                       const typename ModelTpl<Scalar>::ConstVectorRef& v);

/// World position of a point given in body coordinates (after forwardKinematics).
template <typename Scalar>
Vec3Tpl<Scalar> pointPosition(const ModelTpl<Scalar>& model, const DataTpl<Scalar>& data, int body,
                              const Vec3Tpl<Scalar>& local_point);

/// World velocity of a body-fixed point given in body coordinates (after
/// forwardKinematics with velocities).
template <typename Scalar>
Vec3Tpl<Scalar> pointVelocity(const ModelTpl<Scalar>& model, const DataTpl<Scalar>& data, int body,
                              const Vec3Tpl<Scalar>& local_point);

extern template void forwardKinematics(const Model&, Data&, const Model::ConstVectorRef&);
extern template void forwardKinematics(const Model&, Data&, const Model::ConstVectorRef&, const Model::ConstVectorRef&);
extern template Vec3 pointPosition(const Model&, const Data&, int, const Vec3&);
extern template Vec3 pointVelocity(const Model&, const Data&, int, const Vec3&);

}  // namespace chitin
