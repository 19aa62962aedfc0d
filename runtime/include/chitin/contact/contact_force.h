// Penalty contact force on a sphere from the surface it penetrates: a normal
// spring-damper (linear or Hunt-Crossley) plus stick-slip Coulomb friction
// through a tangential spring-damper tied to an anchor on the surface.
#pragma once

#include <Eigen/Core>

#include "chitin/contact/material.h"
#include "chitin/contact/terrain.h"

namespace chitin::contact {

/// Friction state of one contact sphere. Part of the simulation state: it is
/// saved in checkpoints and must be restored with them.
template <typename Scalar>
struct AnchorTpl {
  using Vec3 = Eigen::Matrix<Scalar, 3, 1>;
  bool active = false;            ///< the sphere is in contact and the anchor is meaningful
  bool sliding = false;           ///< slip phase (limit mu_d) rather than stick phase (limit mu_s)
  Vec3 position = Vec3::Zero();   ///< world point [m] the tangential spring is tied to
};

template <typename Scalar>
struct ContactResultTpl {
  using Vec3 = Eigen::Matrix<Scalar, 3, 1>;
  Vec3 force = Vec3::Zero();           ///< total force on the sphere [N, world], applied at hit.point
  Scalar normal_force = Scalar(0);     ///< N along hit.normal [N]: > 0 push, < 0 adhesive pull
  Vec3 friction_force = Vec3::Zero();  ///< tangential part of `force` [N, world]
  bool sliding = false;                ///< friction is at the dynamic limit mu_d max(N, 0)
  AnchorTpl<Scalar> anchor;            ///< anchor after this evaluation (proposed next state)
};

/// Normal force magnitude [N] along the surface normal for penetration depth
/// `depth` [m] and penetration rate `depth_rate` [m/s] (> 0 sinking in):
///   Linear:        F = k x + c xdot
///   HuntCrossley:  F = k x (1 + d xdot)
/// then clamped to F >= -adhesion. Returns 0 when depth <= 0.
template <typename Scalar>
Scalar normalForce(const MaterialTpl<Scalar>& material, Scalar depth, Scalar depth_rate);

/// Contact force, pure variant: reads `anchor`, returns the proposed next
/// anchor in the result. Use it inside integrator sub-stages (RK4, Dormand-
/// Prince trial steps) and commit the anchor only for the accepted step.
///   hit             from querySurface (world frame)
///   point_velocity  velocity [m/s, world] of the sphere's material point at
///                   hit.point (the terrain is static)
/// Normal: x = hit.depth, xdot = -normal . v, N = normalForce(x, xdot).
/// Friction: delta = tangential part of (hit.point - anchor), vt = tangential
/// part of v, trial Ft = -kt delta - ct vt. Stick phase: keep trial if
/// |trial| <= mu_s max(N,0), else start sliding. Slip phase: keep sliding while
/// |trial| > mu_d max(N,0), else stick again. While sliding Ft = mu_d max(N,0)
/// trial/|trial| and the anchor is dragged to hit.point + Ft / kt, so the
/// spring alone carries the sliding force. Not touching: zero force, anchor
/// inactive. A new contact anchors at hit.point and starts in the stick phase.
template <typename Scalar>
ContactResultTpl<Scalar> contactForce(const MaterialTpl<Scalar>& material,
                                      const SurfaceHitTpl<Scalar>& hit,
                                      const typename SurfaceHitTpl<Scalar>::Vec3& point_velocity,
                                      const AnchorTpl<Scalar>& anchor);

/// Same as contactForce, and writes the proposed anchor back into `anchor`.
/// For single-evaluation steps (semi-implicit Euler).
template <typename Scalar>
ContactResultTpl<Scalar> contactForceUpdatingAnchor(const MaterialTpl<Scalar>& material,
                                                    const SurfaceHitTpl<Scalar>& hit,
                                                    const typename SurfaceHitTpl<Scalar>::Vec3& point_velocity,
                                                    AnchorTpl<Scalar>& anchor) {
  ContactResultTpl<Scalar> result = contactForce(material, hit, point_velocity, anchor);
  anchor = result.anchor;
  return result;
}

using Anchor = AnchorTpl<double>;
using ContactResult = ContactResultTpl<double>;

}  // namespace chitin::contact

#include "chitin/contact/contact_force.hxx"
