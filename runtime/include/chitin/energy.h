// Energy and momentum of the whole world (diagnostics and conservation tests).
#pragma once

#include "chitin/data.h"

namespace chitin {

/// Sum over bodies of 1/2 v_i^T I_i v_i (armature excluded). Needs
/// forwardKinematics(model, data, q, v).
template <typename Scalar>
Scalar kineticEnergy(const ModelTpl<Scalar>& model, const DataTpl<Scalar>& data);

/// Gravitational potential, -sum m_i g . com_i (world), zero at the world origin.
/// Needs forwardKinematics.
template <typename Scalar>
Scalar potentialEnergy(const ModelTpl<Scalar>& model, const DataTpl<Scalar>& data);

/// Total spatial momentum [angular about the world origin; linear], world axes.
/// Needs forwardKinematics with velocities.
template <typename Scalar>
Vec6Tpl<Scalar> spatialMomentum(const ModelTpl<Scalar>& model, const DataTpl<Scalar>& data);

extern template double kineticEnergy(const Model&, const Data&);
extern template double potentialEnergy(const Model&, const Data&);
extern template Vec6 spatialMomentum(const Model&, const Data&);

}  // namespace chitin
