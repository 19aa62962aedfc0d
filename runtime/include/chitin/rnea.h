// Recursive Newton-Euler inverse dynamics, O(n).
#pragma once

#include <vector>

#include "chitin/data.h"

namespace chitin {

/// Generalized forces that produce the given motion:
///   tau = M(q) qacc + h(q, v) - sum_i J_i^T f_ext_i      (armature included in M)
/// Inputs:  q (nq), v (nv), qacc (nv); body_force: optional external spatial
///          forces on each body, body coordinates about the body origin (nbody).
/// Outputs: data.rnea_force (nv, returned);
///          data.joint_wrench (nbody): the force the parent exerts on body i
///          through joint i, body-i coordinates about the joint (body) origin;
///          for a free base it is the wrench needed to move the base (zero
///          when the motion is consistent with tau = 0 on the base);
///          body_pose_*, body_velocity, body_acceleration as side products.
/// Gravity is Model::gravity.
template <typename Scalar>
const VecXTpl<Scalar>& rnea(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                            const typename ModelTpl<Scalar>::ConstVectorRef& q,
                            const typename ModelTpl<Scalar>::ConstVectorRef& v,
                            const typename ModelTpl<Scalar>::ConstVectorRef& qacc,
                            const std::vector<Vec6Tpl<Scalar>>* body_force = nullptr);

extern template const VecX& rnea(const Model&, Data&, const Model::ConstVectorRef&, const Model::ConstVectorRef&,
                                 const Model::ConstVectorRef&, const std::vector<Vec6>*);

}  // namespace chitin
