// A 1D ball dropped on the ground through the real contact path
// (queryPlane + contactForce), integrated with semi-implicit Euler at a small
// step: with no damping it must rebound to its drop height; with damping it
// must not, and Hunt-Crossley must never pull while the ball leaves.
#include <gtest/gtest.h>

#include "chitin/contact/contact.h"

namespace chitin::contact {
namespace {

struct DropResult {
  double apex = 0;           // highest centre height after the first bounce [m]
  double least_force = 0;    // most negative normal force seen [N]
  double deepest = 0;        // largest penetration [m]
};

DropResult dropBall(const Material& material, double drop_height) {
  const double mass = 0.1, radius = 0.01, g = 9.81, dt = 1e-6;
  const Plane ground = makePlane<double>(Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Zero(), 0);
  double z = radius + drop_height, vz = 0;
  Anchor anchor;
  DropResult result;
  bool bounced = false;
  for (int step = 0; step < 2000000; ++step) {
    const SurfaceHit hit = queryPlane(ground, Eigen::Vector3d(0, 0, z), radius);
    const ContactResult contact =
        contactForceUpdatingAnchor(material, hit, Eigen::Vector3d(0, 0, vz), anchor);
    if (contact.normal_force < result.least_force) result.least_force = contact.normal_force;
    if (hit.touching && hit.depth > result.deepest) result.deepest = hit.depth;
    const double previous_vz = vz;
    vz += dt * (contact.force.z() / mass - g);  // velocity first, then position
    z += dt * vz;
    if (hit.touching) bounced = true;
    if (bounced && previous_vz > 0 && vz <= 0) {  // apex after the rebound
      result.apex = z - radius;
      return result;
    }
  }
  ADD_FAILURE() << "no rebound apex";
  return result;
}

Material springOnly(double k) {
  Material m;
  m.model = NormalModel::Linear;
  m.stiffness = k;
  m.damping = 0;
  return m;
}

TEST(ContactEnergy, UndampedSpringReboundsToDropHeight) {
  const double h = 0.05;
  const DropResult r = dropBall(springOnly(1e4), h);
  EXPECT_NEAR(r.apex, h, 1e-4 * h);
  // Energy balance at the deepest point: m g (h + x) = k x^2 / 2.
  const double x = (0.1 * 9.81 + std::sqrt(0.1 * 9.81 * 0.1 * 9.81 + 2 * 1e4 * 0.1 * 9.81 * h)) / 1e4;
  EXPECT_NEAR(r.deepest, x, 1e-3 * x);
  EXPECT_GE(r.least_force, 0.0);
}

TEST(ContactEnergy, LinearDampingLosesHeight) {
  Material m = springOnly(1e4);
  m.damping = 5;
  const DropResult r = dropBall(m, 0.05);
  EXPECT_LT(r.apex, 0.9 * 0.05);
  EXPECT_GT(r.apex, 0.0);
  EXPECT_GE(r.least_force, 0.0);  // the clamp stops the damper pulling at exit
}

TEST(ContactEnergy, HuntCrossleyLosesHeightWithoutPulling) {
  Material m = springOnly(1e4);
  m.model = NormalModel::HuntCrossley;
  m.damping = 1.0;  // s/m
  const DropResult r = dropBall(m, 0.05);
  EXPECT_LT(r.apex, 0.95 * 0.05);
  EXPECT_GT(r.apex, 0.0);
  EXPECT_GE(r.least_force, 0.0);
}

}  // namespace
}  // namespace chitin::contact
