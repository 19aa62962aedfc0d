// Energy, momentum and centre of mass of the world or of one robot
// (diagnostics, conservation tests and the Robot_* features).
//
// `robot` selects the bodies with Model::body_robot == robot; kAllRobots (the
// default) takes every body. Each needs forwardKinematics(model, data, q, v)
// (poses and body velocities).
#pragma once

#include "chitin/data.h"

namespace chitin {

constexpr int kAllRobots = -1;

/// Sum over bodies of 1/2 v_i^T I_i v_i (spatial velocity and inertia at the
/// body frame; armature excluded), J.
template <typename Scalar>
Scalar kineticEnergy(const ModelTpl<Scalar>& model, const DataTpl<Scalar>& data, int robot = kAllRobots);

/// Gravitational potential -sum m_i g . c_i (c_i the centre of mass of body i,
/// world), J: zero when the centre of mass lies in the plane through the world
/// origin normal to g (z = 0 for the default gravity), positive above it.
template <typename Scalar>
Scalar potentialEnergy(const ModelTpl<Scalar>& model, const DataTpl<Scalar>& data, int robot = kAllRobots);

/// Total spatial momentum [angular about the world origin; linear], world axes.
template <typename Scalar>
Vec6Tpl<Scalar> spatialMomentum(const ModelTpl<Scalar>& model, const DataTpl<Scalar>& data, int robot = kAllRobots);

/// Total mass, kg.
template <typename Scalar>
Scalar totalMass(const ModelTpl<Scalar>& model, int robot = kAllRobots);

/// Centre of mass sum m_i c_i / sum m_i, world, m (the world origin when the mass is 0).
template <typename Scalar>
Vec3Tpl<Scalar> centerOfMass(const ModelTpl<Scalar>& model, const DataTpl<Scalar>& data, int robot = kAllRobots);

/// Angular momentum about the centre of mass, world axes, kg m^2/s:
/// L_c = L_O - c x p, with [L_O; p] = spatialMomentum.
template <typename Scalar>
Vec3Tpl<Scalar> centroidalAngularMomentum(const ModelTpl<Scalar>& model, const DataTpl<Scalar>& data,
                                          int robot = kAllRobots);

extern template double kineticEnergy(const Model&, const Data&, int);
extern template double potentialEnergy(const Model&, const Data&, int);
extern template Vec6 spatialMomentum(const Model&, const Data&, int);
extern template double totalMass(const Model&, int);
extern template Vec3 centerOfMass(const Model&, const Data&, int);
extern template Vec3 centroidalAngularMomentum(const Model&, const Data&, int);

}  // namespace chitin
