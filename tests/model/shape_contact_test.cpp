// BODY shapes as collision geometry, initial velocities, body runaway
// detection and the Hunt-Crossley restitution, each against a closed form.
#include <cmath>

#include "chitin/health_check.h"
#include "model_test_support.h"

namespace chitin::model::test {
namespace {

constexpr double kG = 9.81;

std::unique_ptr<sim::Simulation> simulate(const Compiled& c, sim::RunSummary* summary = nullptr) {
  auto simulation = makeSimulation(*c.experiment);
  const sim::RunSummary s = simulation->run();
  simulation->finish();
  if (summary != nullptr) *summary = s;
  return simulation;
}

/// World position of the base body's origin (body 0).
Vec3 basePosition(const sim::Simulation& s) { return s.data().q.segment<3>(s.model().body_q_address[0]); }

const std::string kFloor = R"(
MATERIAL floor { stiffness = 1e4 N/m; damping = 50 N*s/m; mu_static = 0.5; mu_dynamic = 0.4; }
ENVIRONMENT world { GROUND ground { material = floor; } }
)";

TEST(ShapeContact, BoxRestsOnItsFourBottomCorners) {
  // 4 corners carry m g: each sinks m g / (4 k), so the centre rests at h/2 - m g / (4 k).
  auto c = compileText(kFloor + R"(
ROBOT crate { BODY box { mass = 1.5 kg; box = (20 cm, 10 cm, 6 cm); position = (0, 0, 8 cm); } }
EXPERIMENT drop { duration = 2 s; timestep = 0.2 ms; integrator = rk4; }
)");
  ASSERT_TRUE(c->experiment) << c->messages();
  EXPECT_EQ(c->diags.warningCount(), 0u) << c->messages();
  EXPECT_EQ(c->experiment->model.ncontact, 8);  // no obstacles: corners only
  sim::RunSummary summary;
  auto s = simulate(*c, &summary);
  EXPECT_FALSE(summary.diverged);
  const Vec3 p = basePosition(*s);
  EXPECT_NEAR(p.z(), 0.03 - 1.5 * kG / (4 * 1e4), 1e-7);
  EXPECT_NEAR(p.x(), 0, 1e-9);
}

TEST(ShapeContact, SphereBodyRestsAtRadiusMinusDepth) {
  auto c = compileText(kFloor + R"(
ROBOT ball { BODY b { mass = 0.4 kg; sphere = 3 cm; position = (0, 0, 5 cm); } }
EXPERIMENT drop { duration = 2 s; timestep = 0.2 ms; integrator = rk4; }
)");
  ASSERT_TRUE(c->experiment) << c->messages();
  EXPECT_EQ(c->experiment->model.ncontact, 1);
  auto s = simulate(*c);
  EXPECT_NEAR(basePosition(*s).z(), 0.03 - 0.4 * kG / 1e4, 1e-7);
}

TEST(ShapeContact, CylinderStandsOnItsRim) {
  // Standing upright, the 12 points of the lower rim share the weight.
  auto c = compileText(kFloor + R"(
ROBOT can { BODY b { mass = 0.6 kg; cylinder = (radius = 4 cm, length = 10 cm); position = (0, 0, 6 cm); } }
EXPERIMENT drop { duration = 2 s; timestep = 0.2 ms; integrator = rk4; }
)");
  ASSERT_TRUE(c->experiment) << c->messages();
  EXPECT_EQ(c->experiment->model.ncontact, 24);
  auto s = simulate(*c);
  EXPECT_NEAR(basePosition(*s).z(), 0.05 - 0.6 * kG / (12 * 1e4), 1e-7);
}

TEST(ShapeContact, BoxLyingAcrossABeamRestsOnItsFaceSamples) {
  // The crate (40 x 10 x 6 cm) is longer than the beam is wide (25 cm), so its
  // corners miss it; the bottom face's samples at x = -10, 0, 10 cm (spacing
  // 40 cm / 4) and y = +-5 cm carry the weight: 6 points, depth m g / (6 k).
  auto c = compileText(R"(
MATERIAL floor { stiffness = 1e4 N/m; damping = 50 N*s/m; }
ENVIRONMENT world { OBSTACLE beam { box = (25 cm, 1 m, 20 cm); position = (0, 0, 10 cm); material = floor; } }
ROBOT crate { BODY box { mass = 1.2 kg; box = (40 cm, 10 cm, 6 cm); position = (0, 0, 23.5 cm); } }
EXPERIMENT drop { duration = 2 s; timestep = 0.2 ms; integrator = rk4; }
)");
  ASSERT_TRUE(c->experiment) << c->messages();
  auto s = simulate(*c);
  EXPECT_NEAR(basePosition(*s).z(), 0.23 - 1.2 * kG / (6 * 1e4), 1e-7);
}

const std::string kFlipped = R"(
ROBOT bug {
  orientation = rpy(180 deg, 0, 0);          // upside down: legs up, trunk falls on its back
  position = (0, 0, 20 cm);
  BODY trunk { mass = 1 kg; box = (30 cm, 12 cm, 5 cm); COLLIDE }
  CHAIN leg {
    attach = (0, 6 cm, 0);
    LINK coxa  { dh = (alpha = 90 deg, a = 0, d = 0, theta = 0); mass = 0.05 kg; length = 4 cm; damping = 0.01; }
    LINK tibia { dh = (alpha = 0, a = 4 cm, d = 0, theta = 0); mass = 0.05 kg; length = 8 cm; damping = 0.01;
                 CONTACT foot { at = (8 cm, 0, 0); radius = 5 mm; } }
  }
}
EXPERIMENT fall { duration = 1 s; timestep = 0.1 ms; integrator = rk4; }
)";

std::string flipped(const std::string& collide) {
  std::string text = kFlipped;
  text.replace(text.find("COLLIDE"), 7, collide);
  return kFloor + text;
}

TEST(ShapeContact, FlippedRobotsTrunkStaysAboveTheFloor) {
  auto c = compileText(flipped(""));
  ASSERT_TRUE(c->experiment) << c->messages();
  auto s = simulate(*c);
  const auto& pose = s->data().body_pose_world[0];
  double lowest = 1;
  for (double x : {-0.15, 0.15})
    for (double y : {-0.06, 0.06})
      for (double z : {-0.025, 0.025}) lowest = std::min(lowest, pose.actPoint(Vec3(x, y, z)).z());
  EXPECT_GT(lowest, -1e-3);  // the penalty depth (a few 0.1 mm), not a fall through
  EXPECT_LT(lowest, 1e-3);   // and it does lie on the floor
}

TEST(ShapeContact, CollideFalseTurnsTheShapeOff) {
  auto c = compileText(flipped("collide = false;"));
  ASSERT_TRUE(c->experiment) << c->messages();
  EXPECT_EQ(c->experiment->model.ncontact, 1);  // the foot only
  auto s = simulate(*c);
  EXPECT_LT(basePosition(*s).z(), -0.05);  // the whole trunk (5 cm thick) went through the floor
}

TEST(ShapeContact, ShapeStartingInsideTheGroundWarns) {
  auto on = compileText(kFloor + R"(
ROBOT crate { BODY box { mass = 1 kg; box = (20 cm, 10 cm, 6 cm); position = (0, 0, 2 cm); } }
EXPERIMENT drop { duration = 0.1 s; }
)");
  ASSERT_TRUE(on->experiment) << on->messages();
  EXPECT_TRUE(on->hasMessage("the box of BODY 'crate.box' starts 10.000 mm inside GROUND 'world.ground'"))
      << on->messages();
  auto off = compileText(kFloor + R"(
ROBOT crate { BODY box { mass = 1 kg; box = (20 cm, 10 cm, 6 cm); position = (0, 0, 2 cm); collide = false; } }
EXPERIMENT drop { duration = 0.1 s; }
)");
  ASSERT_TRUE(off->experiment) << off->messages();
  EXPECT_TRUE(off->hasMessage("and `collide = false`: it passes through")) << off->messages();
}

TEST(ShapeContact, FixedBasesGetNoShapePoints) {
  auto c = compileText(kFloor + R"(
ROBOT post { base = fixed; BODY b { mass = 1 kg; box = (10 cm, 10 cm, 1 m); } }
EXPERIMENT e { duration = 0.01 s; }
)");
  ASSERT_TRUE(c->experiment) << c->messages();
  EXPECT_EQ(c->experiment->model.ncontact, 0);
  EXPECT_EQ(c->diags.warningCount(), 0u) << c->messages();
}

TEST(ShapeContact, LinkCapsuleRestsOnItsEndSphere) {
  // A rod (m, L) on a pivot at height H falls onto a frictionless floor and
  // rests on its tip sphere: torque balance F L sin(t) = m g (L/2) sin(t) gives
  // F = m g / 2, so the tip sinks m g / (2 k) and cos(t) = (H - r + depth) / L.
  auto c = compileText(R"(
MATERIAL slick { stiffness = 1e4 N/m; damping = 30 N*s/m; mu_static = 0; mu_dynamic = 0; }
ENVIRONMENT world { GROUND ground { material = slick; } }
ROBOT arm {
  base = fixed;
  BODY pivot { mass = 0.1 kg; sphere = 1 cm; position = (0, 0, 10 cm); }
  CHAIN links { LINK rod { dh = (alpha = 90 deg, a = 0, d = 0, theta = -90 deg); mass = 0.3 kg; length = 0.5 m;
                           radius = 2 cm; initial = 89 deg; damping = 0.05; } }
}
EXPERIMENT fall { duration = 3 s; timestep = 0.1 ms; integrator = rk4; }
)");
  ASSERT_TRUE(c->experiment) << c->messages();
  EXPECT_EQ(c->experiment->model.ncontact, 2);  // the end spheres (no obstacles: no samples)
  auto s = simulate(*c);
  const double depth = 0.3 * kG / (2 * 1e4);
  EXPECT_NEAR(std::abs(s->data().q[0]), std::acos((0.1 - 0.02 + depth) / 0.5), 1e-6);
}

TEST(ShapeContact, CapsuleOnAFixedLinkRidesOnItsHostSampledForObstacles) {
  // With an obstacle in the world the capsule gets ceil(L / r) = 5 parts: 6
  // spheres r apart; on a fixed link they sit on its host, through its frame.
  auto c = compileText(R"(
ENVIRONMENT world { OBSTACLE step { box = (10 cm, 10 cm, 2 cm); position = (1 m, 0, 1 cm); } }
ROBOT arm {
  base = fixed;
  BODY pivot { mass = 0.1 kg; sphere = 1 cm; position = (0, 0, 1 m); }
  CHAIN links {
    LINK upper { dh = (alpha = 0, a = 0, d = 0, theta = 0); mass = 0.3 kg; length = 0.2 m; }
    LINK plate { joint = fixed; dh = (alpha = 0, a = 0.2 m, d = 0, theta = 90 deg); mass = 0.1 kg; length = 0.1 m;
                 radius = 2 cm; }
  }
}
EXPERIMENT e { duration = 0.01 s; }
)");
  ASSERT_TRUE(c->experiment) << c->messages();
  const Model& m = c->experiment->model;
  ASSERT_EQ(m.ncontact, 6);
  for (int k = 0; k < 6; ++k) {
    EXPECT_EQ(m.contact_body[k], 1);  // upper
    EXPECT_LT((m.contact_position[k] - Vec3(0.2, 0.02 * k, 0)).norm(), 1e-12) << k;
    EXPECT_EQ(m.contact_radius[k], 0.02);
    EXPECT_EQ(m.contact_parts[k], k == 0 || k == 5 ? contact::kAllParts : contact::kBoxParts | contact::kHeightfieldParts);
  }
}

// ---- initial velocities ----

TEST(InitialVelocity, ThrownBodyFollowsTheBallisticClosedForm) {
  // No contact anywhere. A sphere's inertia is isotropic, so its angular
  // velocity stays constant in the world: R(t) = exp([w] t) R0. The start is
  // tilted, so world-frame values must be rotated into the body's coordinates.
  auto c = compileText(R"(
ROBOT stone { BODY b { mass = 0.2 kg; sphere = 2 cm; position = (0, 0, 1 m); orientation = rpy(30 deg, 20 deg, 90 deg);
                        velocity = (2 m/s, -1 m/s, 4 m/s); angular_velocity = (1 rad/s, -2 rad/s, 3 rad/s); } }
EXPERIMENT toss { duration = 0.5 s; timestep = 1 ms; integrator = rk4; }
)");
  ASSERT_TRUE(c->experiment) << c->messages();
  auto s = simulate(*c);
  const double t = 0.5;
  const Vec3 expected = Vec3(0, 0, 1) + Vec3(2, -1, 4) * t + Vec3(0, 0, -kG) * t * t / 2;
  EXPECT_LT((basePosition(*s) - expected).norm(), 1e-9);
  const Vec3 w(1, -2, 3);
  const Mat3 r0 = (Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ()) * Eigen::AngleAxisd(20 * M_PI / 180, Vec3::UnitY()) *
                   Eigen::AngleAxisd(30 * M_PI / 180, Vec3::UnitX()))
                      .toRotationMatrix();
  const Mat3 rt = Eigen::AngleAxisd(w.norm() * t, w.normalized()).toRotationMatrix() * r0;
  EXPECT_LT((s->data().body_pose_world[0].rotation - rt).norm(), 1e-8);
}

TEST(InitialVelocity, PendulumStartedWithARateReachesTheEnergyHeight) {
  auto c = compileText(R"(
ROBOT pendulum {
  base = fixed;
  BODY pivot { mass = 0.1 kg; sphere = 1 cm; position = (0, 0, 1 m); }
  CHAIN arm { LINK rod { dh = (alpha = 90 deg, a = 0, d = 0, theta = -90 deg); mass = 0.5 kg; length = 0.5 m;
                         com = (0.5 m, 0, 0); inertia = (ixx = 1e-8, iyy = 1e-8, izz = 1e-8, ixy = 0, ixz = 0, iyz = 0);
                         initial_velocity = 2 rad/s; } }
}
EXPERIMENT swing { duration = 0.4 s; timestep = 0.1 ms; integrator = rk4; }
)");
  ASSERT_TRUE(c->experiment) << c->messages();
  auto simulation = makeSimulation(*c->experiment);
  double highest = 0;
  for (int k = 0; k < 4000; ++k) {
    ASSERT_TRUE(simulation->tick());
    highest = std::max(highest, simulation->data().q[0]);
  }
  // (m L^2 + Izz) w0^2 / 2 = m g L (1 - cos theta_max)
  const double m = 0.5, L = 0.5, inertia = m * L * L + 1e-8;
  const double theta_max = std::acos(1 - inertia * 4 / (2 * m * kG * L));
  EXPECT_NEAR(highest, theta_max, 1e-7);
}

TEST(InitialVelocity, FixedBaseCannotStartMoving) {
  auto c = compileText(R"(
ROBOT post { base = fixed; BODY b { mass = 1 kg; sphere = 1 cm; velocity = (1 m/s, 0, 0); } }
EXPERIMENT e { duration = 0.01 s; }
)");
  EXPECT_FALSE(c->experiment);
  EXPECT_TRUE(c->hasMessage("is welded to the world (a fixed base) and cannot start moving")) << c->messages();
}

// ---- runaway of bodies ----

TEST(BodyRunaway, ALaunchedBodyStopsTheRunNamingIt) {
  const std::string dir = freshDir("launch");
  CompileOptions o;
  o.output_dir = dir;
  auto c = compileText(kFloor + R"(
ROBOT bullet { BODY ball { mass = 1 kg; sphere = 2 cm; position = (0, 0, 2 cm); } }
EXPERIMENT shot {
  duration = 1 s; timestep = 0.1 ms;
  PERTURB kick { at = 0.1 s; duration = 1 ms; body = bullet.ball; force = (0, 0, 1e6 N); }
  LOG pose { file = "pose.csv"; interval = 1 ms; record = bullet.ball.Body_Position; }
}
)",
                       o);
  ASSERT_TRUE(c->experiment) << c->messages();
  sim::RunSummary summary;
  auto s = simulate(*c, &summary);
  EXPECT_TRUE(summary.diverged);
  const std::string message = describeHealth(s->model(), s->data().health);
  EXPECT_NE(message.find("body 'bullet.ball' moves at"), std::string::npos) << message;
  EXPECT_NE(message.find("faster than the runaway bound"), std::string::npos) << message;
  EXPECT_NEAR(s->data().health.time, 0.1, 2e-3) << message;
  // The bound for this model: scale L = 1 m, band [-100 m, 100.04 m].
  const double bound = 100 + 2 * std::sqrt(2 * kG * 200.04);
  EXPECT_NEAR(s->model().opt.max_body_speed, bound, 1e-9);
  const Table t = readCsv(dir + "/pose.csv");
  EXPECT_GE(t.rows.size(), 100u);  // the log up to the stop is kept
}

TEST(BodyRunaway, ABodyFallingFarBelowEverythingStops) {
  auto c = compileText(kFloor + R"(
ROBOT rock { BODY b { mass = 1 kg; sphere = 2 cm; position = (0, 0, 1 m); collide = false; } }
EXPERIMENT fall { duration = 6 s; timestep = 1 ms; integrator = euler; }
)");
  ASSERT_TRUE(c->experiment) << c->messages();
  sim::RunSummary summary;
  auto s = simulate(*c, &summary);
  EXPECT_TRUE(summary.diverged);
  const std::string message = describeHealth(s->model(), s->data().health);
  EXPECT_NE(message.find("body 'rock.b' is at height"), std::string::npos) << message;
  // Band: the lowest point (the ground, z = 0) minus 100 L, with L = 1 m (the body at 1 m).
  EXPECT_NEAR(s->model().opt.min_height, -100, 1e-9);
  // Free fall from 1 m to -102 m takes sqrt(2 * 103 / g) (one step of lag).
  EXPECT_NEAR(s->data().health.time, std::sqrt(2 * 101 / kG), 3e-3);
}

// ---- Hunt-Crossley restitution ----

TEST(HuntCrossley, ReboundMatchesTheDocumentedRestitution) {
  // docs/contact.md: d = damping / (stiffness * 1 cm) [s/m] and, for small
  // d v, e = 1 - (2/3) d v. Here d = 100 / (1e6 * 0.01) = 0.01 s/m.
  auto c = compileText(R"(
MATERIAL soft { stiffness = 1e6 N/m; damping = 100 N*s/m; model = huntcrossley; }
ENVIRONMENT world { GROUND ground { material = soft; } }
ROBOT ball { BODY b { mass = 1 kg; sphere = 1 cm; position = (0, 0, 6 cm); } }
EXPERIMENT bounce { duration = 0.3 s; timestep = 10 us; integrator = rk4; }
)");
  ASSERT_TRUE(c->experiment) << c->messages();
  auto simulation = makeSimulation(*c->experiment);
  const double h0 = 0.05;  // drop height of the sphere's bottom
  bool touched = false, left = false;
  double apex = 0;
  while (simulation->tick() && simulation->data().time < 0.3) {
    const double z = simulation->data().q[2] - 0.01;
    if (z < 0) touched = true;
    if (touched && z > 0) left = true;
    if (left) apex = std::max(apex, z);
  }
  ASSERT_TRUE(left);
  const double v = std::sqrt(2 * kG * h0), d = 100 / (1e6 * 0.01);
  const double e = std::sqrt(apex / h0);
  EXPECT_NEAR(1 - e, (2.0 / 3.0) * d * v, 0.03 * (2.0 / 3.0) * d * v);
}

}  // namespace
}  // namespace chitin::model::test
