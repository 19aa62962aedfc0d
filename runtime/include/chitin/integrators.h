// Configuration-space arithmetic used by the integrators (see step.h for the
// time steppers). The configuration of a free base is (position, quaternion
// w x y z) while its velocity is body-frame (angular, linear), so q and v live
// in different spaces.
#pragma once

#include "chitin/data.h"

namespace chitin {

/// dq/dt for state (q, v): free base p' = R v_lin, quat' = 1/2 quat (x) (0, omega);
/// joints q' = v. Inputs q (nq), v (nv); output q_rate (nq). Used by RK4 and
/// Dormand-Prince, which combine rates linearly and renormalise at the end.
template <typename Scalar>
void configurationRate(const ModelTpl<Scalar>& model, const typename ModelTpl<Scalar>::ConstVectorRef& q,
                       const typename ModelTpl<Scalar>::ConstVectorRef& v,
                       typename ModelTpl<Scalar>::VectorRef q_rate);

/// q_out = q "+" h v: joints add h v; a free base moves by p += h R v_lin and
/// turns by the exact rotation exp(h omega) in its body frame, so the
/// quaternion stays unit. q_out may alias q. Used by semi-implicit Euler.
template <typename Scalar>
void integrateConfiguration(const ModelTpl<Scalar>& model, const typename ModelTpl<Scalar>::ConstVectorRef& q,
                            const typename ModelTpl<Scalar>::ConstVectorRef& v, Scalar h,
                            typename ModelTpl<Scalar>::VectorRef q_out);

/// Rescales every free-base quaternion in q (nq) to unit length.
template <typename Scalar>
void normalizeQuaternions(const ModelTpl<Scalar>& model, typename ModelTpl<Scalar>::VectorRef q);

extern template void configurationRate(const Model&, const Model::ConstVectorRef&, const Model::ConstVectorRef&,
                                       Model::VectorRef);
extern template void integrateConfiguration(const Model&, const Model::ConstVectorRef&, const Model::ConstVectorRef&,
                                            double, Model::VectorRef);
extern template void normalizeQuaternions(const Model&, Model::VectorRef);

}  // namespace chitin
