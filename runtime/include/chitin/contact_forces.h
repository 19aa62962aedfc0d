// Coupling of the contact laws (chitin/contact/) to the multibody: finds each
// sphere's surface hit, evaluates the force law and turns forces into spatial
// forces on the bodies.
#pragma once

#include "chitin/data.h"

namespace chitin {

/// Whether an evaluation may move the friction anchors (the anchors are state).
enum class AnchorUpdate {
  Commit,  // store the law's proposed anchors in data.contact_anchor
  Keep,    // integrator sub-stage: use the stored anchors, leave them unchanged
};

/// Needs forwardKinematics(model, data, q, v). Fills contact_force, contact_point,
/// contact_depth, contact_touching, contact_sliding (ncontact) and
/// body_external_force (nbody, body coordinates) = contact forces + the user's
/// body_applied_wrench.
template <typename Scalar>
void computeContactForces(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data, AnchorUpdate anchors);

/// Adds a world-frame force acting at a body-fixed point (body coordinates) to
/// data.body_applied_wrench, using the current body_pose_world for the moment arm.
template <typename Scalar>
void addPointForce(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data, int body,
                   const Vec3Tpl<Scalar>& local_point, const Vec3Tpl<Scalar>& world_force);

extern template void computeContactForces(const Model&, Data&, AnchorUpdate);
extern template void addPointForce(const Model&, Data&, int, const Vec3&, const Vec3&);

}  // namespace chitin
