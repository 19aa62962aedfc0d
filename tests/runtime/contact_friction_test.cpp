// Stick-slip friction through the anchored tangential spring. Ground plane
// z = 0, normal +z, depth 10 mm on k = 1000 N/m: N = 10 N, so the static
// limit is 0.5 * 10 = 5 N and the dynamic one 0.4 * 10 = 4 N; kt = 2000 N/m.
#include <gtest/gtest.h>

#include "chitin/contact/contact.h"

namespace chitin::contact {
namespace {

using Eigen::Vector3d;

Material frictionMaterial() {
  Material m;
  m.model = NormalModel::Linear;
  m.stiffness = 1000;
  m.damping = 0;
  m.mu_static = 0.5;
  m.mu_dynamic = 0.4;
  m.tangential_stiffness = 2000;
  m.tangential_damping = 0;
  return m;
}

SurfaceHit groundHit(const Vector3d& point) {
  SurfaceHit hit;
  hit.touching = true;
  hit.depth = 0.01;
  hit.normal = Vector3d::UnitZ();
  hit.point = point;
  hit.material = 0;
  return hit;
}

Anchor anchorAt(const Vector3d& p, bool sliding = false) {
  Anchor a;
  a.active = true;
  a.sliding = sliding;
  a.position = p;
  return a;
}

TEST(ContactFriction, TouchDownAnchorsAtContactPoint) {
  const ContactResult r =
      contactForce(frictionMaterial(), groundHit(Vector3d(0.3, -0.2, 0)), Vector3d::Zero(), Anchor());
  EXPECT_TRUE(r.anchor.active);
  EXPECT_FALSE(r.anchor.sliding);
  EXPECT_LT((r.anchor.position - Vector3d(0.3, -0.2, 0)).norm(), 1e-15);
  EXPECT_LT((r.force - Vector3d(0, 0, 10)).norm(), 1e-12);
}

TEST(ContactFriction, SmallDisplacementSticks) {
  // 1 mm from the anchor: spring 2000 * 0.001 = 2 N < 5 N, pointing back.
  const Anchor anchor = anchorAt(Vector3d::Zero());
  const ContactResult r =
      contactForce(frictionMaterial(), groundHit(Vector3d(0.001, 0, 0)), Vector3d::Zero(), anchor);
  EXPECT_FALSE(r.sliding);
  EXPECT_LT((r.friction_force - Vector3d(-2, 0, 0)).norm(), 1e-12);
  EXPECT_LT((r.force - Vector3d(-2, 0, 10)).norm(), 1e-12);
  EXPECT_EQ(r.anchor.position, anchor.position);
  EXPECT_TRUE(r.anchor.active);
}

TEST(ContactFriction, LargeDisplacementSlipsAtDynamicLimit) {
  // 5 mm along (0.6, 0.8): trial 10 N > 5 N -> slide with 4 N against it; the
  // anchor moves to 4 / 2000 = 2 mm behind the point along the motion.
  const ContactResult r = contactForce(frictionMaterial(), groundHit(Vector3d(0.003, 0.004, 0)),
                                       Vector3d::Zero(), anchorAt(Vector3d::Zero()));
  EXPECT_TRUE(r.sliding);
  EXPECT_TRUE(r.anchor.sliding);
  EXPECT_LT((r.friction_force - Vector3d(-2.4, -3.2, 0)).norm(), 1e-12);
  EXPECT_LT((r.anchor.position - Vector3d(0.0018, 0.0024, 0)).norm(), 1e-15);
  // The dragged anchor sits on the friction cone: its spring gives mu_d N.
  EXPECT_NEAR(2000 * (Vector3d(0.003, 0.004, 0) - r.anchor.position).norm(), 4.0, 1e-12);
}

TEST(ContactFriction, StateMachineHasHysteresis) {
  // 2.25 mm -> 4.5 N: inside the static cone, outside the dynamic one.
  const SurfaceHit hit = groundHit(Vector3d(0.00225, 0, 0));
  const ContactResult sticking =
      contactForce(frictionMaterial(), hit, Vector3d::Zero(), anchorAt(Vector3d::Zero(), false));
  EXPECT_FALSE(sticking.sliding);
  EXPECT_NEAR(sticking.friction_force.x(), -4.5, 1e-12);
  const ContactResult sliding =
      contactForce(frictionMaterial(), hit, Vector3d::Zero(), anchorAt(Vector3d::Zero(), true));
  EXPECT_TRUE(sliding.sliding);
  EXPECT_NEAR(sliding.friction_force.x(), -4.0, 1e-12);
}

TEST(ContactFriction, SlidingSticksAgainInsideDynamicCone) {
  // Sliding state, 1 mm stretch (2 N < 4 N): back to sticking, anchor kept.
  const ContactResult r = contactForce(frictionMaterial(), groundHit(Vector3d(0.001, 0, 0)),
                                       Vector3d::Zero(), anchorAt(Vector3d::Zero(), true));
  EXPECT_FALSE(r.sliding);
  EXPECT_FALSE(r.anchor.sliding);
  EXPECT_NEAR(r.friction_force.x(), -2.0, 1e-12);
  EXPECT_EQ(r.anchor.position, Vector3d::Zero());
}

TEST(ContactFriction, TangentialDampingUsesOnlyTangentialVelocity) {
  Material m = frictionMaterial();
  m.tangential_damping = 100;
  // v = (0.01, 0, -0.2): the normal part must not enter friction: -100 * 0.01 = -1 N.
  const ContactResult r =
      contactForce(m, groundHit(Vector3d::Zero()), Vector3d(0.01, 0, -0.2), anchorAt(Vector3d::Zero()));
  EXPECT_FALSE(r.sliding);
  EXPECT_LT((r.friction_force - Vector3d(-1, 0, 0)).norm(), 1e-12);
}

TEST(ContactFriction, StretchIsMeasuredInTheTangentPlane) {
  // Anchor 3 mm straight below the point: no tangential stretch, no friction.
  const ContactResult r = contactForce(frictionMaterial(), groundHit(Vector3d::Zero()),
                                       Vector3d::Zero(), anchorAt(Vector3d(0, 0, -0.003)));
  EXPECT_LT(r.friction_force.norm(), 1e-15);
}

TEST(ContactFriction, LiftOffResetsAnchor) {
  SurfaceHit away;  // not touching
  Anchor anchor = anchorAt(Vector3d(1, 2, 0), true);
  const ContactResult r =
      contactForceUpdatingAnchor(frictionMaterial(), away, Vector3d(0.1, 0, 0.1), anchor);
  EXPECT_FALSE(anchor.active);
  EXPECT_FALSE(anchor.sliding);
  EXPECT_EQ(r.force, Vector3d::Zero());
  EXPECT_EQ(r.normal_force, 0.0);
}

TEST(ContactFriction, PureVariantLeavesAnchorAlone) {
  const Anchor before = anchorAt(Vector3d::Zero());
  Anchor anchor = before;
  const ContactResult pure = contactForce(frictionMaterial(), groundHit(Vector3d(0.003, 0.004, 0)),
                                          Vector3d::Zero(), static_cast<const Anchor&>(anchor));
  EXPECT_EQ(anchor.position, before.position);
  EXPECT_FALSE(anchor.sliding);
  const ContactResult updating = contactForceUpdatingAnchor(
      frictionMaterial(), groundHit(Vector3d(0.003, 0.004, 0)), Vector3d::Zero(), anchor);
  EXPECT_TRUE(anchor.sliding);
  EXPECT_EQ(anchor.position, pure.anchor.position);
  EXPECT_EQ(updating.force, pure.force);
}

TEST(ContactFriction, AdhesivePullGivesNoFriction) {
  Material m = frictionMaterial();
  m.damping = 100;
  m.adhesion = 1;
  // Separating at 1 m/s: 10 - 100 = -90 N -> -1 N pull; no friction capacity.
  const ContactResult r = contactForce(m, groundHit(Vector3d(0.001, 0, 0)), Vector3d(0, 0, 1),
                                       anchorAt(Vector3d::Zero()));
  EXPECT_NEAR(r.normal_force, -1.0, 1e-12);
  EXPECT_LT(r.friction_force.norm(), 1e-15);
  EXPECT_LT((r.force - Vector3d(0, 0, -1)).norm(), 1e-12);
}

TEST(ContactFriction, ContinuedSlidingDragsAnchor) {
  // Slide along +x in 1 mm steps at 0.1 m/s: each evaluation drags the anchor
  // so it stays 2 mm behind, and the force stays at 4 N.
  Material m = frictionMaterial();
  m.tangential_damping = 10;
  Anchor anchor = anchorAt(Vector3d::Zero());
  for (int i = 1; i <= 20; ++i) {
    const Vector3d p(0.001 * i, 0, 0);
    const ContactResult r = contactForceUpdatingAnchor(m, groundHit(p), Vector3d(0.1, 0, 0), anchor);
    if (i >= 3) {  // 3 mm: 6 N + 1 N damping > 5 N
      EXPECT_TRUE(r.sliding) << i;
      EXPECT_NEAR(r.friction_force.x(), -4.0, 1e-12) << i;
      EXPECT_NEAR(anchor.position.x(), p.x() - 0.002, 1e-15) << i;
    }
  }
}

}  // namespace
}  // namespace chitin::contact
