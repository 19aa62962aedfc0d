// Normal force laws: values at given depth and rate, the no-pull rule and the
// adhesion limit. Expected values are worked out by hand in the comments.
#include <gtest/gtest.h>

#include "chitin/contact/contact.h"

namespace chitin::contact {
namespace {

Material linear(double k, double c, double adhesion = 0.0) {
  Material m;
  m.model = NormalModel::Linear;
  m.stiffness = k;
  m.damping = c;
  m.adhesion = adhesion;
  return m;
}

Material huntCrossley(double k, double d, double adhesion = 0.0) {
  Material m = linear(k, d, adhesion);
  m.model = NormalModel::HuntCrossley;
  return m;
}

TEST(ContactNormal, LinearSpringDamperValue) {
  // 1000 N/m * 2 mm + 10 N s/m * 0.1 m/s = 2 N + 1 N
  EXPECT_NEAR(normalForce(linear(1000, 10), 0.002, 0.1), 3.0, 1e-12);
  // Pure spring: 1000 * 0.005 = 5 N
  EXPECT_NEAR(normalForce(linear(1000, 10), 0.005, 0.0), 5.0, 1e-12);
}

TEST(ContactNormal, HuntCrossleyValue) {
  // 1000 * 0.002 * (1 + 2 s/m * 0.1 m/s) = 2 * 1.2 N
  EXPECT_NEAR(normalForce(huntCrossley(1000, 2), 0.002, 0.1), 2.4, 1e-12);
  // Sinking in slower than it rebounds: 1000 * 0.004 * (1 - 2 * 0.25) = 2 N
  EXPECT_NEAR(normalForce(huntCrossley(1000, 2), 0.004, -0.25), 2.0, 1e-12);
}

TEST(ContactNormal, HuntCrossleyVanishesAtZeroDepth) {
  const Material m = huntCrossley(1e4, 5);
  EXPECT_EQ(normalForce(m, 0.0, 3.0), 0.0);
  EXPECT_EQ(normalForce(m, 0.0, -3.0), 0.0);
  // Continuous at touch-down even when hitting fast: 1e4 * 1e-9 * (1 + 5*3)
  EXPECT_NEAR(normalForce(m, 1e-9, 3.0), 1.6e-4, 1e-15);
}

TEST(ContactNormal, LinearDampingJumpsAtTouchDown) {
  // The linear law is not continuous at x = 0+: c xdot remains (documented).
  EXPECT_NEAR(normalForce(linear(1e4, 10), 1e-12, 1.0), 10.0, 1e-6);
}

TEST(ContactNormal, NoForceWithoutPenetration) {
  EXPECT_EQ(normalForce(linear(1000, 10, 5.0), 0.0, 1.0), 0.0);
  EXPECT_EQ(normalForce(linear(1000, 10, 5.0), -0.01, -1.0), 0.0);
  EXPECT_EQ(normalForce(huntCrossley(1000, 2, 5.0), -0.01, 1.0), 0.0);
}

TEST(ContactNormal, NeverPullsWithoutAdhesion) {
  // Linear, separating fast: 1000 * 0.001 - 10 * 1 = -9 N -> clamped to 0
  EXPECT_EQ(normalForce(linear(1000, 10), 0.001, -1.0), 0.0);
  // Hunt-Crossley: 1000 * 0.001 * (1 - 2 * 1) = -1 N -> 0
  EXPECT_EQ(normalForce(huntCrossley(1000, 2), 0.001, -1.0), 0.0);
}

TEST(ContactNormal, AdhesionBoundsThePull) {
  // Raw -9 N: limited to the 2 N adhesion, or passed through under a 20 N limit.
  EXPECT_NEAR(normalForce(linear(1000, 10, 2.0), 0.001, -1.0), -2.0, 1e-12);
  EXPECT_NEAR(normalForce(linear(1000, 10, 20.0), 0.001, -1.0), -9.0, 1e-12);
  // Hunt-Crossley raw -1 N under a 5 N limit.
  EXPECT_NEAR(normalForce(huntCrossley(1000, 2, 5.0), 0.001, -1.0), -1.0, 1e-12);
  // Pushing is unaffected by adhesion.
  EXPECT_NEAR(normalForce(linear(1000, 10, 2.0), 0.002, 0.1), 3.0, 1e-12);
}

TEST(ContactNormal, ContactForceAppliesNormalAlongHitNormal) {
  // Hit on a 30 degree slope; the point sinks at 0.1 m/s along -normal.
  SurfaceHit hit;
  hit.touching = true;
  hit.depth = 0.002;
  hit.normal = Eigen::Vector3d(0.0, -0.5, std::sqrt(3.0) / 2.0);
  hit.point = Eigen::Vector3d(0.3, 0.2, 0.1);
  hit.material = 0;
  Material m = linear(1000, 10);
  m.tangential_damping = 0.0;
  const ContactResult r = contactForce(m, hit, Eigen::Vector3d(-0.1 * hit.normal), Anchor());
  EXPECT_NEAR(r.normal_force, 3.0, 1e-12);
  EXPECT_LT((r.force - 3.0 * hit.normal).norm(), 1e-12);
  EXPECT_LT(r.friction_force.norm(), 1e-12);
}

}  // namespace
}  // namespace chitin::contact
