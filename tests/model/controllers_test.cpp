// Controller stubs through the model compiler: wiring errors, parameters and
// ports as features, hierarchical wiring, plugins, seeds, and the examples
// that depend on controllers (the seed paper's stub, the walking hexapod and
// its delay/noise variants).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "model_test_support.h"

namespace chitin::model::test {
namespace {

std::string example(const std::string& name) { return std::string(CHITIN_EXAMPLES_DIR) + "/" + name; }

const char* kPD = R"(
CONTROLLER pd {
  class = "SimplePD"; samplerate = 1 ms; kp = 2;
  INPUTVAR angle  { feature = r.arm.a.Joint_Angle; delay = 2 ms; noisemodel = uniform; noiseamplitude = 0.01; }
  INPUTVAR goal   { feature = r.arm.a.Joint_GoalAngle; }
  OUTPUTVAR torque { feature = r.arm.a.Joint_Torque; }
}
)";


TEST(Controllers, StubBecomesControllerSpec) {
  auto c = compileText(twoJoints(kPD));
  ASSERT_TRUE(c->experiment) << c->messages();
  const control::ControlSpec& spec = c->experiment->control;
  ASSERT_EQ(spec.controllers.size(), 1u);
  const control::ControllerSpec& pd = spec.controllers[0];
  EXPECT_EQ(pd.name, "pd");
  EXPECT_EQ(pd.class_name, "SimplePD");
  EXPECT_DOUBLE_EQ(pd.period, 1e-3);
  ASSERT_EQ(pd.parameters.size(), 1u);
  EXPECT_EQ(pd.parameters[0].first, "kp");
  ASSERT_EQ(pd.inputs.size(), 2u);
  EXPECT_DOUBLE_EQ(pd.inputs[0].channel.delay, 2e-3);
  EXPECT_EQ(pd.inputs[0].channel.noise, control::NoiseModel::Uniform);
  EXPECT_EQ(spec.seed, 3u);
  EXPECT_TRUE(c->experiment->experiments_not_run.empty());
}

TEST(Controllers, UnknownClassListsTheAvailableOnes) {
  auto c = compileText(twoJoints(R"(CONTROLLER pd { class = "SimplePd"; })"));
  EXPECT_FALSE(c->experiment);
  EXPECT_TRUE(c->hasMessage("unknown controller class 'SimplePd'")) << c->messages();
  EXPECT_TRUE(c->hasMessage("SimplePD")) << c->messages();
  EXPECT_TRUE(c->hasMessage("TripodGait")) << c->messages();
}

TEST(Controllers, UnknownPortHasDidYouMean) {
  std::string stub = kPD;
  stub.replace(stub.find("INPUTVAR angle"), 14, "INPUTVAR angel");
  auto c = compileText(twoJoints(stub));
  EXPECT_FALSE(c->experiment);
  EXPECT_TRUE(c->hasMessage("has no input 'angel'")) << c->messages();
  EXPECT_TRUE(c->hasMessage("did you mean 'angle'?")) << c->messages();
}

TEST(Controllers, UnknownParameterListsTheClassParameters) {
  std::string stub = kPD;
  stub.replace(stub.find("kp = 2"), 6, "kpp = 2");
  auto c = compileText(twoJoints(stub));
  EXPECT_FALSE(c->experiment);
  EXPECT_TRUE(c->hasMessage("has no parameter 'kpp'")) << c->messages();
  EXPECT_TRUE(c->hasMessage("did you mean 'kp'?")) << c->messages();
  EXPECT_TRUE(c->hasMessage("'kd'")) << c->messages();
}

TEST(Controllers, MissingInputIsAnError) {
  auto c = compileText(twoJoints(R"(CONTROLLER pd { class = "SimplePD";
      INPUTVAR angle { feature = r.arm.a.Joint_Angle; } OUTPUTVAR torque { feature = r.arm.a.Joint_Torque; } })"));
  EXPECT_FALSE(c->experiment);
  EXPECT_TRUE(c->hasMessage("input 'goal'")) << c->messages();
}

TEST(Controllers, PeriodNotAMultipleOfTheStepIsAnError) {
  std::string stub = kPD;
  stub.replace(stub.find("samplerate = 1 ms"), 17, "samplerate = 1.5 ms");
  auto c = compileText(twoJoints(stub));
  EXPECT_FALSE(c->experiment);
  EXPECT_TRUE(c->hasMessage("not a whole multiple of the time step")) << c->messages();
  EXPECT_TRUE(c->hasMessage("test.chitin:")) << c->messages();  // at the stub
}

TEST(Controllers, SameTickCycleIsAnErrorAndADelayBreaksIt) {
  const std::string cycle = R"(
CONTROLLER p1 { class = "SimplePD";
  INPUTVAR angle { feature = r.arm.a.Joint_Angle; } INPUTVAR goal { feature = r.arm.a.Joint_GoalAngle; DELAY1 }
  OUTPUTVAR torque { feature = r.arm.b.Joint_GoalAngle; } }
CONTROLLER p2 { class = "SimplePD";
  INPUTVAR angle { feature = r.arm.b.Joint_Angle; } INPUTVAR goal { feature = r.arm.b.Joint_GoalAngle; }
  OUTPUTVAR torque { feature = r.arm.a.Joint_GoalAngle; } }
)";
  std::string bad = cycle;
  bad.replace(bad.find("DELAY1"), 6, "");
  auto c = compileText(twoJoints(bad));
  EXPECT_FALSE(c->experiment);
  EXPECT_TRUE(c->hasMessage("cycle")) << c->messages();
  std::string good = cycle;
  good.replace(good.find("DELAY1"), 6, "delay = 1 ms;");
  auto d = compileText(twoJoints(good));
  EXPECT_TRUE(d->experiment) << d->messages();
}

TEST(Controllers, ParametersAndChannelPropertiesAreSettableFeatures) {
  CompileOptions o;
  Value three = Value::makeNumber(3);
  three.bare = true;  // `--set pd.kp=3`: no unit, so it fits N m/rad (a dimensionless 3 with a unit would not)
  o.overrides.push_back(override("pd.kp", three));
  o.overrides.push_back(override("pd.kd", Value::makeNumber(0.25, *unitDimension("N m s/rad"))));  // not written in the stub
  o.overrides.push_back(override("pd.angle.delay", Value::makeNumber(5e-3, Dimension::time1())));
  auto c = compileText(twoJoints(kPD), o);
  ASSERT_TRUE(c->experiment) << c->messages();
  const control::ControllerSpec& pd = c->experiment->control.controllers[0];
  EXPECT_DOUBLE_EQ(pd.inputs[0].channel.delay, 5e-3);
  auto s = makeSimulation(*c->experiment);
  EXPECT_DOUBLE_EQ(readPath(*c->experiment, *s, "pd.kp"), 3);
  EXPECT_DOUBLE_EQ(readPath(*c->experiment, *s, "pd.kd"), 0.25);
  const FeatureEntry* kp = c->experiment->features.find("pd.kp");
  EXPECT_EQ(kp->access, Access::Parameter);
  // Written while running, it reaches the controller.
  const double five = 5;
  s->write(*kp->ref, &five);
  control::Scheduler& sched = *c->experiment->schedulers.back();
  EXPECT_DOUBLE_EQ(*sched.port(sched.find("pd"), "kp"), 5);
  s->run();
  // The output is readable through its OUTPUTVAR.
  EXPECT_TRUE(std::isfinite(readPath(*c->experiment, *s, "pd.torque.Output_Value")));
  EXPECT_GT(sched.invocations(0), 100);
}

TEST(Controllers, HierarchicalOutputDrivesAnotherControllersParameter) {
  // A sine generator sets the PD's kp; a third controller reads the generator's output.
  const std::string stubs = std::string(kPD) + R"(
CONTROLLER wave { class = "SineGenerator"; amplitude = 1; offset = 2; frequency = 2 Hz;
  OUTPUTVAR y { feature = pd.kp; } }
CONTROLLER pd2 { class = "SimplePD";
  INPUTVAR angle { feature = r.arm.b.Joint_Angle; } INPUTVAR goal { feature = wave.y.Output_Value; }
  OUTPUTVAR torque { feature = r.arm.b.Joint_Torque; } }
)";
  auto c = compileText(twoJoints(stubs));
  ASSERT_TRUE(c->experiment) << c->messages();
  auto s = makeSimulation(*c->experiment);
  for (int i = 0; i < 37; ++i) s->tick();
  const double y = readPath(*c->experiment, *s, "wave.y.Output_Value");
  EXPECT_NE(y, 2.0);
  EXPECT_DOUBLE_EQ(readPath(*c->experiment, *s, "pd.kp"), y);
  EXPECT_DOUBLE_EQ(readPath(*c->experiment, *s, "pd2.goal.Input_Value"), y);
  // The generator runs before both consumers.
  control::Scheduler& sched = *c->experiment->schedulers.back();
  EXPECT_EQ(sched.order().front(), sched.find("wave"));
}

#ifdef CHITIN_TEST_CONTROLLER_PLUGIN
TEST(Controllers, PluginLoadsFromTheStub) {
  const std::string stubs = std::string(R"(
CONTROLLER scale { class = "TestScaleAndCount"; plugin = ")") + CHITIN_TEST_CONTROLLER_PLUGIN + R"("; gain = 3;
  INPUTVAR in { feature = r.arm.a.Joint_GoalAngle; }
  OUTPUTVAR out { feature = r.arm.b.Joint_GoalAngle; } }
)";
  CompileOptions o;
  o.overrides.push_back(override("r.arm.a.Joint_GoalAngle", Value::makeNumber(0.1)));
  auto c = compileText(twoJoints(stubs), o);
  ASSERT_TRUE(c->experiment) << c->messages();
  auto s = makeSimulation(*c->experiment);
  s->tick();
  s->tick();
  // out = gain * in + count: 3 * 0.1 + 1 at the second tick
  EXPECT_NEAR(readPath(*c->experiment, *s, "r.arm.b.Joint_GoalAngle"), 1.3, 1e-12);
  EXPECT_NEAR(readPath(*c->experiment, *s, "scale.gain"), 3, 1e-12);
}
#endif

TEST(Controllers, PluginThatCannotLoadIsAnError) {
  auto c = compileText(twoJoints(R"(CONTROLLER x { class = "Nope"; plugin = "no_such_lib.so"; })"));
  EXPECT_FALSE(c->experiment);
  EXPECT_TRUE(c->hasMessage("cannot load plugin")) << c->messages();
}

// ---- the examples ----

std::vector<double> seedStubAngles(long seed, const std::string& dir) {
  CompileOptions o;
  o.output_dir = freshDir(dir);
  o.seed = seed;
  o.overrides.push_back(override("robot1.leg1.segment1.Joint_GoalAngle", Value::makeNumber(0.5)));
  auto c = compileFile(example("seed-stub/seed_stub.chitin"), o);
  EXPECT_TRUE(c->experiment) << c->messages();
  if (!c->experiment) return {};
  auto s = makeSimulation(*c->experiment);
  const sim::RunSummary r = s->run();
  s->finish();
  EXPECT_FALSE(r.diverged);
  const Table t = readCsv(o.output_dir + "/seed_stub.csv");
  std::vector<double> out;
  const int a = t.column("robot1.leg1.segment1.Joint_Angle");
  for (const auto& row : t.rows) out.push_back(row[static_cast<std::size_t>(a)]);
  return out;
}

TEST(Examples, SeedStubJointFollowsTheGoal) {
  const std::vector<double> angle = seedStubAngles(1, "seed_stub_a");
  ASSERT_GT(angle.size(), 100u);
  double mean = 0;
  int n = 0;
  for (std::size_t i = angle.size() / 2; i < angle.size(); ++i, ++n) mean += angle[i];
  mean /= n;
  EXPECT_NEAR(mean, 0.5, 0.03);
}

TEST(Examples, SeedReproducesTheRunAndAnotherSeedChangesIt) {
  const auto a = seedStubAngles(11, "seed_a");
  const auto b = seedStubAngles(11, "seed_b");
  const auto d = seedStubAngles(12, "seed_d");
  EXPECT_EQ(a, b);
  EXPECT_NE(a, d);
}

struct Walk {
  double distance = 0, drift = 0, max_tilt_deg = 0, min_height = 1;
  bool diverged = false;
};

Walk walk(const std::string& file, double duration, std::optional<long> seed, const std::string& dir,
          const std::vector<ParameterOverride>& overrides = {}) {
  CompileOptions o;
  o.output_dir = freshDir(dir);
  o.duration = duration;
  o.seed = seed;
  o.overrides = overrides;
  Walk w;
  auto c = compileFile(example(file), o);
  EXPECT_TRUE(c->experiment) << c->messages();
  if (!c->experiment) return w;
  auto s = makeSimulation(*c->experiment);
  w.diverged = s->run().diverged;
  s->finish();
  const Table t = readCsv(o.output_dir + "/body.csv");
  const int x = t.column("simplebot.base.Body_Position.x"), y = t.column("simplebot.base.Body_Position.y"),
            z = t.column("simplebot.base.Body_Position.z"), qx = t.column("simplebot.base.Body_Orientation.x"),
            qy = t.column("simplebot.base.Body_Orientation.y");
  for (const auto& row : t.rows) {
    // Tilt of the body z axis from vertical: cos = 1 - 2 (qx^2 + qy^2).
    const double c_tilt = 1 - 2 * (row[qx] * row[qx] + row[qy] * row[qy]);
    w.max_tilt_deg = std::max(w.max_tilt_deg, std::acos(std::clamp(c_tilt, -1.0, 1.0)) * 180 / M_PI);
    w.min_height = std::min(w.min_height, row[z]);
  }
  w.distance = t.rows.back()[x] - t.rows.front()[x];
  w.drift = t.rows.back()[y] - t.rows.front()[y];
  return w;
}

constexpr double kBodyLength = 0.30;  // m, simplebot.base box

TEST(Examples, HexapodWalksHalfABodyLengthPerSecond) {
  const double T = 4;  // of the example's 10 s, to keep the test short
  const Walk w = walk("hexapod/hexapod.chitin", T, std::nullopt, "hexapod_walk");
  EXPECT_FALSE(w.diverged);
  EXPECT_GE(w.distance, 0.5 * kBodyLength * T) << "speed " << w.distance / T / kBodyLength << " body lengths/s";
  EXPECT_LT(w.max_tilt_deg, 30);
  EXPECT_GT(w.min_height, 0.06);
  std::cout << "hexapod: " << w.distance / T / kBodyLength << " body lengths/s, drift " << w.drift
            << " m, max tilt " << w.max_tilt_deg << " deg\n";
}

// examples/hexapod-delay/README.md: the femur angle and velocity inputs of
// the walker delayed by 4 (the walker of examples/hexapod), 8, 16 and 32 ms,
// as `--set simplebot.<leg>_femur.{angle,velocity}.delay` overrides. Up to
// 16 ms the walk slows down a little; at 32 ms the femur loops go unstable
// and the robot falls over within the first second.
std::vector<ParameterOverride> femurDelay(double seconds) {
  std::vector<ParameterOverride> o;
  for (const char* leg : {"lf", "lm", "lr", "rf", "rm", "rr"})
    for (const char* input : {"angle", "velocity"})
      o.push_back(override(std::string("simplebot.") + leg + "_femur." + input + ".delay",
                           Value::makeNumber(seconds, Dimension::time1())));
  return o;
}

TEST(Examples, HexapodDelayDegradesTheWalkReproducibly) {
  const double T = 4;
  const char* file = "hexapod-delay/hexapod_delay.chitin";
  const Walk d4 = walk(file, T, std::nullopt, "hx_d4", femurDelay(4e-3));
  const Walk d8 = walk(file, T, std::nullopt, "hx_d8", femurDelay(8e-3));
  const Walk d16 = walk(file, T, std::nullopt, "hx_d16", femurDelay(16e-3));
  const Walk d32 = walk(file, T, std::nullopt, "hx_d32", femurDelay(32e-3));
  const Walk again = walk(file, T, std::nullopt, "hx_d32_again", femurDelay(32e-3));
  const Walk other = walk(file, T, 7, "hx_d32_seed7", femurDelay(32e-3));
  const Walk d16_other = walk(file, T, 7, "hx_d16_seed7", femurDelay(16e-3));
  for (const auto& [name, w] : {std::pair{"4 ms", d4}, {"8 ms", d8}, {"16 ms", d16}, {"32 ms", d32}})
    std::cout << "femur delay " << name << ": " << w.distance / T / kBodyLength << " body lengths/s, drift "
              << w.drift << " m, max tilt " << w.max_tilt_deg << " deg\n";
  // Up to 16 ms: still walking upright, each doubling a little slower.
  for (const Walk* w : {&d4, &d8, &d16}) {
    EXPECT_GE(w->distance, 0.5 * kBodyLength * T);
    EXPECT_LT(w->max_tilt_deg, 20);
  }
  EXPECT_GT(d4.distance, d8.distance);
  EXPECT_GT(d8.distance, d16.distance);
  EXPECT_LT(d16_other.max_tilt_deg, 20);  // not a lucky seed
  // 32 ms: the robot falls over (body more than 90 degrees from upright) and
  // does not get anywhere near as far; with another seed too.
  EXPECT_GT(d32.max_tilt_deg, 90);
  EXPECT_LT(d32.distance, 0.5 * d4.distance);
  EXPECT_GT(other.max_tilt_deg, 90);
  // The same seed gives the same run bit for bit; another seed another one.
  EXPECT_EQ(d32.distance, again.distance);
  EXPECT_EQ(d32.drift, again.drift);
  EXPECT_EQ(d32.max_tilt_deg, again.max_tilt_deg);
  EXPECT_NE(d32.distance, other.distance);
}

// File parameters: a stub names a CSV trajectory next to its description file.
std::string writeTrajectoryExperiment(const std::string& dir, const std::string& file_line) {
  std::ofstream(dir + "/ramp.csv") << "time,angle\n0,0\n1,1\n";
  const std::string path = dir + "/replay.chitin";
  std::ofstream(path) << twoJoints(R"(
CONTROLLER replay { class = "TrajectoryPlayer"; samplerate = 1 ms; )" + file_line + R"(
  OUTPUTVAR y { feature = r.arm.a.Joint_GoalAngle; } }
)");
  return path;
}

TEST(Controllers, FileParameterNamesACsvNextToTheDescription) {
  const std::string dir = freshDir("file_parameter");
  auto c = compileFile(writeTrajectoryExperiment(dir, "file = \"ramp.csv\";"));
  ASSERT_TRUE(c->experiment) << c->messages();
  const control::ControllerSpec& replay = c->experiment->control.controllers.at(0);
  ASSERT_EQ(replay.file_parameters.size(), 1u);
  EXPECT_EQ(replay.file_parameters[0].second, (std::filesystem::path(dir) / "ramp.csv").lexically_normal().string());
  auto s = makeSimulation(*c->experiment);
  for (int i = 0; i < 150; ++i) s->tick();
  // The ramp is y = t: after 150 ticks of 1 ms the goal lags by at most one period.
  const double goal = readPath(*c->experiment, *s, "r.arm.a.Joint_GoalAngle");
  EXPECT_GT(goal, 0.148);
  EXPECT_LE(goal, 0.150 + 1e-12);
}

TEST(Controllers, FileParameterErrorsPointAtTheStub) {
  const std::string dir = freshDir("file_parameter_errors");
  auto missing = compileFile(writeTrajectoryExperiment(dir, "file = \"no_such.csv\";"));
  EXPECT_FALSE(missing->experiment);
  EXPECT_TRUE(missing->hasMessage("replay.chitin:")) << missing->messages();
  EXPECT_TRUE(missing->hasMessage("no_such.csv")) << missing->messages();
  auto number = compileFile(writeTrajectoryExperiment(dir, "file = 3;"));
  EXPECT_FALSE(number->experiment);
  EXPECT_TRUE(number->hasMessage("names a file: give it as a string")) << number->messages();
}

TEST(Controllers, LogRecordsClassParametersTheStubDoesNotWrite) {
  const std::string file = "params.csv";  // compiled only, never written
  std::string text = twoJoints(kPD);
  text.replace(text.find("EXPERIMENT e {"), std::string("EXPERIMENT e {").size(),
               "EXPERIMENT e { LOG p { file = \"" + file + "\"; interval = 10 ms; record = pd.kd, pd.kp; }");
  auto c = compileText(text);
  ASSERT_TRUE(c->experiment) << c->messages();
  ASSERT_EQ(c->experiment->spec.logs.size(), 1u);
  const sim::LogSpec& log = c->experiment->spec.logs[0];
  ASSERT_EQ(log.signals.size(), 2u);
  EXPECT_EQ(log.signals[0].path, "pd.kd");  // SimplePD's default, never written in the stub

  std::string typo = twoJoints(kPD);
  typo.replace(typo.find("EXPERIMENT e {"), std::string("EXPERIMENT e {").size(),
               "EXPERIMENT e { LOG p { file = \"" + file + "\"; record = pd.kq; }");
  auto bad = compileText(typo);
  EXPECT_FALSE(bad->experiment);
  EXPECT_TRUE(bad->hasMessage("'pd.kq' is not simulated by this runtime")) << bad->messages();
  EXPECT_TRUE(bad->hasMessage("did you mean 'k")) << bad->messages();
}

}  // namespace
}  // namespace chitin::model::test
