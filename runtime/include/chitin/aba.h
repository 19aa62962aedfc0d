// Articulated-body algorithm: forward dynamics in O(n).
#pragma once

#include <vector>

#include "chitin/data.h"

namespace chitin {

/// Accelerations from forces: qacc = M^-1 (tau - h(q, v) + sum_i J_i^T f_ext_i).
/// Inputs:  q (nq), v (nv), tau (nv: joint torques/forces; free base: body-frame
///          wrench [torque; force] about its origin); body_force: optional
///          external spatial forces, body coordinates (nbody).
/// Output:  data.qacc (nv), returned; body poses, velocities and accelerations.
/// Pure rigid-body dynamics: damping, friction, limits and contact are added by
/// forwardDynamics().
template <typename Scalar>
const VecXTpl<Scalar>& aba(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                           const typename ModelTpl<Scalar>::ConstVectorRef& q,
                           const typename ModelTpl<Scalar>::ConstVectorRef& v,
                           const typename ModelTpl<Scalar>::ConstVectorRef& tau,
                           const std::vector<Vec6Tpl<Scalar>>* body_force = nullptr);

/// Same, reusing the poses and velocities of a forwardKinematics(model, data, q, v)
/// call made just before (saves the first pass when contacts needed them anyway).
template <typename Scalar>
const VecXTpl<Scalar>& abaAfterKinematics(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                                          const typename ModelTpl<Scalar>::ConstVectorRef& tau,
                                          const std::vector<Vec6Tpl<Scalar>>* body_force = nullptr);

extern template const VecX& aba(const Model&, Data&, const Model::ConstVectorRef&, const Model::ConstVectorRef&,
                                const Model::ConstVectorRef&, const std::vector<Vec6>*);
extern template const VecX& abaAfterKinematics(const Model&, Data&, const Model::ConstVectorRef&,
                                               const std::vector<Vec6>*);

}  // namespace chitin
