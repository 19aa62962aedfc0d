// The examples, compiled and run, each against a physical outcome computed
// independently of the simulator.
#include <cmath>

#include "model_test_support.h"

namespace chitin::model::test {
namespace {

std::string example(const std::string& name) { return std::string(CHITIN_EXAMPLES_DIR) + "/" + name; }

/// Runs a compiled experiment to its end; returns the summary.
sim::RunSummary runToEnd(const CompiledExperiment& x) {
  auto simulation = makeSimulation(x);
  sim::RunSummary s = simulation->run();
  simulation->finish();
  return s;
}

/// Times of the downward zero crossings of column `col` (linear interpolation).
std::vector<double> downCrossings(const Table& t, int col) {
  std::vector<double> out;
  for (std::size_t i = 1; i < t.rows.size(); ++i) {
    const double a = t.rows[i - 1][col], b = t.rows[i][col];
    if (a > 0 && b <= 0) {
      const double t0 = t.rows[i - 1][0], t1 = t.rows[i][0];
      out.push_back(t0 + (t1 - t0) * a / (a - b));
    }
  }
  return out;
}

double meanPeriod(const std::vector<double>& crossings) {
  return (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
}

TEST(Examples, SimplePendulumPeriod) {
  CompileOptions o;
  o.output_dir = freshDir("pendulum");
  auto c = compileFile(example("pendulum/pendulum.chitin"), o);
  ASSERT_TRUE(c->experiment) << c->messages();
  EXPECT_EQ(c->diags.warningCount(), 0u) << c->messages();
  const sim::RunSummary s = runToEnd(*c->experiment);
  EXPECT_FALSE(s.diverged);
  const Table t = readCsv(o.output_dir + "/pendulum.csv");
  const auto crossings = downCrossings(t, t.column("pendulum.arm.rod.Joint_Angle"));
  ASSERT_GE(crossings.size(), 3u);
  // Small amplitude (5 deg): T = 2 pi sqrt(L/g) (the amplitude correction is 5e-4).
  const double expected = 2 * M_PI * std::sqrt(0.5 / 9.81);
  EXPECT_NEAR(meanPeriod(crossings), expected, 2e-3 * expected);
}

TEST(Examples, DoublePendulumSlowModePeriod) {
  CompileOptions o;
  o.output_dir = freshDir("double_pendulum");
  auto c = compileFile(example("pendulum/double_pendulum.chitin"), o);
  ASSERT_TRUE(c->experiment) << c->messages();
  runToEnd(*c->experiment);
  const Table t = readCsv(o.output_dir + "/double_pendulum.csv");
  const int upper = t.column("pendulum2.arm.upper.Joint_Angle");
  const int lower = t.column("pendulum2.arm.lower.Joint_Angle");
  // Slow normal mode of two equal point masses on equal rods: w^2 = (2 - sqrt 2) g / L.
  const double expected = 2 * M_PI / std::sqrt((2 - std::sqrt(2.0)) * 9.81 / 0.5);
  const auto crossings = downCrossings(t, upper);
  ASSERT_GE(crossings.size(), 3u);
  EXPECT_NEAR(meanPeriod(crossings), expected, 5e-3 * expected);
  // A pure mode keeps its shape: the elbow angle stays (sqrt 2 - 1) times the shoulder's.
  double worst = 0;
  for (const auto& row : t.rows)
    if (std::abs(row[upper]) > 0.03) worst = std::max(worst, std::abs(row[lower] / row[upper] - (std::sqrt(2.0) - 1)));
  EXPECT_LT(worst, 0.02);
}

TEST(Examples, ArmReachesTheCommandedPose) {
  CompileOptions o;
  o.output_dir = freshDir("arm");
  auto c = compileFile(example("arm/arm.chitin"), o);
  ASSERT_TRUE(c->experiment) << c->messages();
  const sim::RunSummary s = runToEnd(*c->experiment);
  EXPECT_FALSE(s.diverged);
  const Table t = readCsv(o.output_dir + "/arm.csv");
  const auto& last = t.rows.back();
  const double q1 = last[t.column("arm.links.shoulder.Joint_Angle")];
  const double q2 = last[t.column("arm.links.elbow.Joint_Angle")];
  EXPECT_NEAR(q1, 45 * M_PI / 180, 1e-3);
  EXPECT_NEAR(q2, -60 * M_PI / 180, 1e-3);
  // The elbow sits at the end of the 30 cm upper arm, 20 cm above the floor.
  EXPECT_NEAR(last[t.column("arm.links.elbow.Link_Position.x")], 0.3 * std::cos(q1), 1e-6);
  EXPECT_NEAR(last[t.column("arm.links.elbow.Link_Position.y")], 0.3 * std::sin(q1), 1e-6);
  EXPECT_NEAR(last[t.column("arm.links.elbow.Link_Position.z")], 0.2, 1e-9);
  // The encoder quantises to 0.1 deg.
  const double step = 0.1 * M_PI / 180;
  EXPECT_NEAR(last[t.column("arm.elbowencoder.Sensor_Value")], step * std::round(q2 / step), 1e-12);
  // Halfway the servos are still moving: the test can tell "reached" from "started there".
  EXPECT_GT(std::abs(t.rows[10][t.column("arm.links.shoulder.Joint_Angle")] - q1), 0.05);
}

TEST(Examples, HexapodStandsOnItsPDControllers) {
  CompileOptions o;
  o.output_dir = freshDir("hexapod");
  // The gait stopped (no stride, no lift): the 18 PD controllers hold the pose.
  o.overrides.push_back(override("simplebot.gait.stride", Value::makeNumber(0)));
  o.overrides.push_back(override("simplebot.gait.lift", Value::makeNumber(0)));
  auto c = compileFile(example("hexapod/hexapod.chitin"), o);
  ASSERT_TRUE(c->experiment) << c->messages();
  EXPECT_EQ(c->experiment->model.nv, 6 + 18);
  EXPECT_EQ(c->experiment->control.controllers.size(), 19u);
  auto simulation = makeSimulation(*c->experiment);
  const sim::RunSummary s = simulation->run();
  simulation->finish();
  EXPECT_FALSE(s.diverged);
  EXPECT_NEAR(s.simulated_time, 10, 1e-6);
  const Table t = readCsv(o.output_dir + "/body.csv");
  const int z = t.column("simplebot.base.Body_Position.z");
  double low = 1, high = 0;
  for (const auto& row : t.rows) {
    low = std::min(low, row[z]);
    high = std::max(high, row[z]);
  }
  // Started with the feet just touching at 10.5 cm; it may sag or sway by millimetres, not fall.
  EXPECT_GT(low, 0.095);
  EXPECT_LT(high, 0.11);
  // All six feet still on the ground.
  for (const std::string leg : {"leftfront", "leftmid", "leftrear", "rightfront", "rightmid", "rightrear"}) {
    const FeatureEntry* e = c->experiment->features.find("simplebot." + leg + ".tibia.foot.Contact_Active");
    ASSERT_TRUE(e && e->ref);
    double active = 0;
    simulation->read(*e->ref, &active);
    EXPECT_EQ(active, 1.0) << leg;
  }
}

/// Distance travelled by the box along the slope over the run.
double slide(const std::string& dir, const std::vector<ParameterOverride>& overrides) {
  CompileOptions o;
  o.output_dir = freshDir(dir);
  o.overrides = overrides;
  auto c = compileFile(example("slope/slope.chitin"), o);
  EXPECT_TRUE(c->experiment) << c->messages();
  if (!c->experiment) return -1;
  runToEnd(*c->experiment);
  const Table t = readCsv(o.output_dir + "/slope.csv");
  const int x = t.column("block.box.Body_Position.x"), zc = t.column("block.box.Body_Position.z");
  const double dx = t.rows.back()[x] - t.rows.front()[x], dz = t.rows.back()[zc] - t.rows.front()[zc];
  EXPECT_LE(dz, 1e-4);  // never climbs
  return std::hypot(dx, dz);
}

TEST(Examples, SlopeSticksWithWood) {
  EXPECT_LT(slide("slope_wood", {}), 1e-3);  // mu_static 0.5 > tan 20 deg
}

TEST(Examples, SlopeSlidesOnIce) {
  Value ice = Value::makeReference({"ice"}, {});
  const double d = slide("slope_ice", {override("world.ground.material", ice)});
  // Sliding from rest for 1 s: d = g (sin a - mu_d cos a) / 2 with ice's mu_dynamic = 0.03.
  const double a = 20 * M_PI / 180;
  const double expected = 9.81 * (std::sin(a) - 0.03 * std::cos(a)) / 2;
  EXPECT_NEAR(d, expected, 0.03 * expected);
}

TEST(Examples, SlopeSlidesWhenFrictionIsLoweredOnTheGround) {
  // world.ground.mu_static is a parameter of the ground's own copy of its material.
  const double d = slide("slope_mu", {override("world.ground.mu_static", Value::makeNumber(0.2)),
                                      override("world.ground.mu_dynamic", Value::makeNumber(0.1))});
  const double a = 20 * M_PI / 180;
  const double expected = 9.81 * (std::sin(a) - 0.1 * std::cos(a)) / 2;
  EXPECT_NEAR(d, expected, 0.03 * expected);
}

}  // namespace
}  // namespace chitin::model::test
