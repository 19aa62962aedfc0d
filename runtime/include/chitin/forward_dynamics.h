// The full right-hand side of the equations of motion: kinematics, contact,
// passive joint forces and the articulated-body algorithm.
#pragma once

#include "chitin/contact_forces.h"
#include "chitin/data.h"

namespace chitin {

/// Joint damping, smoothed Coulomb friction and soft limits for state (q, v),
/// into data.passive_force (nv). Free-base dofs get zero.
template <typename Scalar>
void computePassiveForces(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                          const typename ModelTpl<Scalar>::ConstVectorRef& q,
                          const typename ModelTpl<Scalar>::ConstVectorRef& v);

/// qacc = dv/dt at state (q, v) with inputs data.applied_force and
/// data.body_applied_wrench, contacts against model.terrain and gravity.
/// Inputs q (nq), v (nv). Output data.qacc (nv), returned, plus every derived
/// quantity (poses, velocities, contact results, passive_force, total_force).
template <typename Scalar>
const VecXTpl<Scalar>& forwardDynamics(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                                       const typename ModelTpl<Scalar>::ConstVectorRef& q,
                                       const typename ModelTpl<Scalar>::ConstVectorRef& v,
                                       AnchorUpdate anchors);

extern template void computePassiveForces(const Model&, Data&, const Model::ConstVectorRef&,
                                          const Model::ConstVectorRef&);
extern template const VecX& forwardDynamics(const Model&, Data&, const Model::ConstVectorRef&,
                                            const Model::ConstVectorRef&, AnchorUpdate);

}  // namespace chitin
