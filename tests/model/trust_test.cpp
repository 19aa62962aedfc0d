// Issue 11, "nothing silently accepted, nothing silently wrong": unit slips,
// units of `source =` controller parameters, NaN from a controller output,
// wildcard and const `--set`, and the adaptive integrator's tolerances.
#include <cmath>
#include <map>

#include "chitin/control/registry.h"
#include "chitin/controller.h"
#include "model_test_support.h"

namespace chitin::model::test {
namespace {

/// A robot `name` with one revolute hip (`name.leg.hip`), `extra` inside the
/// ROBOT block, and then `rest` (the EXPERIMENT).
std::string oneHip(const std::string& name, const std::string& extra, const std::string& rest) {
  return "ROBOT " + name + " {\n  base = fixed;\n  BODY torso { mass = 1 kg; sphere = 5 cm; }\n" +
         "  CHAIN leg { LINK hip { dh = (alpha = 90 deg, a = 0, d = 0, theta = 0);\n" +
         "                         mass = 0.1 kg; length = 10 cm; } }\n" +
         extra + "}\n" + rest;
}

// ---- unit slips (the messages: tests/diagnostics/unit_slip_*.chitin) --------------

TEST(UnitSlips, BareLogIntervalLongerThanTheRunWarns) {
  const std::string dir = freshDir("unit_slip_log");
  CompileOptions options;
  options.output_dir = dir;
  auto c = compileText(
      oneHip("bot", "",
             R"(EXPERIMENT e { duration = 1 s;
  LOG angles { file = "a.csv"; interval = 100; record = bot.leg.hip.Joint_Angle; } })"),
      options);
  ASSERT_TRUE(c->experiment) << c->messages();
  EXPECT_TRUE(c->hasMessage("warning: the interval of LOG 'e.angles' is 100 without a unit, taken as a period of "
                            "100 s: longer than the experiment (1 s), it writes a row only once, at t = 0"))
      << c->messages();
  EXPECT_TRUE(c->hasMessage("did you mean '100 Hz'?")) << c->messages();
}

TEST(UnitSlips, PeriodsWithUnitsOrAShortDurationOnTheCommandLineAreQuiet) {
  const std::string dir = freshDir("unit_slip_quiet_log");
  CompileOptions options;
  options.output_dir = dir;
  options.duration = 0.001;  // shorter than both periods: a smoke run, not a slip
  auto c = compileText(oneHip("bot", "", R"(
EXPERIMENT e { duration = 1 s; LOG angles { file = "a.csv"; interval = 0.01; record = bot.leg.hip.Joint_Angle; }
               LOG slow { file = "b.csv"; interval = 2 s; record = bot.leg.hip.Joint_Angle; } }
)"),
                       options);
  ASSERT_TRUE(c->experiment) << c->messages();
  EXPECT_EQ(c->messages(), "");
}

TEST(UnitSlips, AnglesWithUnitsOrWithinATurnAreQuiet) {
  auto c = compileText(R"(
const HIP0 = 0.5;
ROBOT bot {
  base = fixed;
  BODY torso { mass = 1 kg; sphere = 5 cm; }
  CHAIN leg { LINK hip { dh = (alpha = 90 deg, a = 0, d = 0, theta = -6); mass = 0.1 kg; length = 10 cm;
                         limits = (-400 deg, 400 deg); initial = HIP0; } }
}
EXPERIMENT e { duration = 1 s; }
)");
  ASSERT_TRUE(c->experiment) << c->messages();
  EXPECT_EQ(c->messages(), "");
}

// ---- rtol / atol -----------------------------------------------------------------

// A point mass m on a rod L (joint inertia m L^2 + izz) released from 60 deg:
// theta'' = -m g L sin(theta) / (m L^2 + izz). Large amplitude, so the small-angle
// closed form does not hold; the reference is a classic RK4 written here with a
// step 2000 times smaller than the model's, independent of chitin's integrators.
constexpr double kMass = 0.5, kLength = 0.5, kIzz = 1e-8, kG = 9.81, kTheta0 = M_PI / 3, kDuration = 2.0;

double referenceAngle(double t_end) {
  const double k = kMass * kG * kLength / (kMass * kLength * kLength + kIzz);
  auto acc = [k](double th) { return -k * std::sin(th); };
  double th = kTheta0, w = 0;
  const int n = 400000;
  const double h = t_end / n;
  for (int i = 0; i < n; ++i) {
    const double k1t = w, k1w = acc(th);
    const double k2t = w + 0.5 * h * k1w, k2w = acc(th + 0.5 * h * k1t);
    const double k3t = w + 0.5 * h * k2w, k3w = acc(th + 0.5 * h * k2t);
    const double k4t = w + h * k3w, k4w = acc(th + h * k3t);
    th += h / 6 * (k1t + 2 * k2t + 2 * k3t + k4t);
    w += h / 6 * (k1w + 2 * k2w + 2 * k3w + k4w);
  }
  return th;
}

std::string pendulum(const std::string& experiment_extra) {
  return R"(
ROBOT p {
  base = fixed;
  BODY pivot { mass = 0.1 kg; sphere = 1 cm; position = (0, 0, 1 m); }
  CHAIN arm {
    LINK rod {
      dh = (alpha = 90 deg, a = 0, d = 0, theta = -90 deg);
      mass = 0.5 kg; length = 50 cm; com = (50 cm, 0, 0);
      inertia = (ixx = 1e-8, iyy = 1e-8, izz = 1e-8, ixy = 0, ixz = 0, iyz = 0);
      initial = 60 deg;
    }
  }
}
ENVIRONMENT world { gravity = (0, 0, -9.81 m/s^2); }
EXPERIMENT swing { duration = 2 s; )" +
         experiment_extra + " }\n";
}

struct Outcome {
  double error = 0;
  long substeps = 0;
};

Outcome swing(const std::string& tolerances) {
  auto c = compileText(pendulum("integrator = dopri5; timestep = 50 ms; " + tolerances));
  EXPECT_TRUE(c->experiment) << c->messages();
  if (!c->experiment) return {};
  auto sim = makeSimulation(*c->experiment);
  sim->run();
  double angle = 0;
  sim->read(*c->experiment->features.find("p.arm.rod.Joint_Angle")->ref, &angle);
  EXPECT_NEAR(sim->data().time, kDuration, 1e-12);
  return {std::abs(angle - referenceAngle(kDuration)), sim->data().dp_accepted};
}

TEST(Tolerances, TighterRtolGivesSmallerErrorForMoreSubsteps) {
  const Outcome loose = swing("rtol = 1e-3; atol = 1e-3;");
  const Outcome tight = swing("rtol = 1e-10; atol = 1e-12;");
  EXPECT_LT(tight.error, 1e-7);
  EXPECT_GT(loose.error, 1000 * tight.error);  // measured: 6e-7 in 40 substeps, 3e-11 in 258
  EXPECT_GT(tight.substeps, 2 * loose.substeps);
  EXPECT_GE(loose.substeps, 40);  // at least one substep per 50 ms time step
}

TEST(Tolerances, DefaultsAreTheSchemas) {
  auto c = compileText(pendulum("integrator = dopri5; timestep = 1 ms;"));
  ASSERT_TRUE(c->experiment) << c->messages();
  EXPECT_DOUBLE_EQ(c->experiment->model.opt.dp_relative_tolerance, 1e-6);
  EXPECT_DOUBLE_EQ(c->experiment->model.opt.dp_absolute_tolerance, 1e-8);
}

TEST(Tolerances, OnlyWithDopri5AndPositive) {
  auto rk4 = compileText(pendulum("integrator = rk4; timestep = 1 ms; rtol = 1e-8;"));
  EXPECT_FALSE(rk4->experiment);
  EXPECT_TRUE(rk4->hasMessage("'rtol' applies only to the adaptive integrator")) << rk4->messages();
  auto negative = compileText(pendulum("integrator = dopri5; timestep = 1 ms; atol = -1e-9;"));
  EXPECT_FALSE(negative->experiment);
  EXPECT_TRUE(negative->hasMessage("'atol' must be a positive number, got -1e-09")) << negative->messages();
  CompileOptions set;
  set.overrides.push_back({"swing.rtol", Value::makeNumber(0, {}, {}), {}});
  auto zero = compileText(pendulum("integrator = dopri5; timestep = 1 ms;"), set);
  EXPECT_FALSE(zero->experiment);
  EXPECT_TRUE(zero->hasMessage("'rtol' must be a positive number, got 0")) << zero->messages();
}

// ---- NaN from a controller output ------------------------------------------------

// Output 0 until t >= 12.45 ms, then NaN (as a user's division by zero would).
class NanAfter : public Controller {
 public:
  void declare(Declarations& d) override { d.output("torque", torque_, "N m"); }
  void step(double t, double) override { torque_ = t >= 0.01245 ? std::nan("") : 0.0; }

 private:
  double torque_ = 0;
};

TEST(ControllerNaN, StopsTheRunNamingTheOutputAndKeepsTheLog) {
  const std::string dir = freshDir("controller_nan");
  control::ControllerRegistry registry = control::ControllerRegistry::global();
  registry.add({"NanAfter", [] { return std::unique_ptr<Controller>(new NanAfter()); }, "test", ""});
  CompileOptions options;
  options.controllers = &registry;
  options.output_dir = dir;
  auto c = compileText(
      oneHip("quad",
             R"(  CONTROLLER brain { class = "NanAfter"; samplerate = 0.5 ms;
                     OUTPUTVAR torque { feature = leg.hip.Joint_Torque; } }
)",
             R"(EXPERIMENT e { duration = 0.1 s;
  LOG angles { file = "angles.csv"; interval = 1 ms; record = quad.leg.hip.Joint_Angle; } })"),
      options);
  ASSERT_TRUE(c->experiment) << c->messages();
  auto sim = makeSimulation(*c->experiment);
  const sim::RunSummary summary = sim->run();
  sim->finish();
  EXPECT_TRUE(summary.diverged);
  EXPECT_EQ(summary.steps, 125);  // the tick at t = 12.5 ms ran the controller and stopped before stepping
  ASSERT_FALSE(summary.warnings.empty());
  EXPECT_EQ(summary.warnings.front(),
            "simulation stopped: controller 'quad.brain' output 'torque' produced NaN at t = 0.0125 s");
  const Table log = readCsv(dir + "/angles.csv");
  ASSERT_EQ(log.rows.size(), 13u);  // t = 0, 1, ..., 12 ms: every row before the fault, none after
  for (const auto& row : log.rows) EXPECT_TRUE(std::isfinite(row[1]));
}

// ---- --set of a const, and wildcards ------------------------------------------

constexpr const char* kTwoLegs = R"(
const HIP0 = 10 deg;
ROBOT bot {
  base = fixed;
  BODY torso { mass = 1 kg; sphere = 5 cm; }
  CHAIN left { LINK hip { dh = (alpha = 90 deg, a = 0, d = 0, theta = 0); mass = 0.1 kg; length = 10 cm;
                          initial = HIP0; damping = 0.1; } }
  CHAIN right { LINK hip { dh = (alpha = 90 deg, a = 0, d = 0, theta = 0); mass = 0.1 kg; length = 10 cm;
                           initial = -HIP0 / 2; damping = 0.2; } }
}
EXPERIMENT e { duration = 0.1 s; }
)";

/// kTwoLegs with `--set NAME=0.4` of a const (the front end applies it).
std::unique_ptr<Compiled> withConst(const std::string& name) {
  auto c = std::make_unique<Compiled>();
  FileId id = c->sources.add("test.chitin", kTwoLegs);
  std::map<std::string, ConstOverride> consts;
  consts[name] = ConstOverride{Value::makeNumber(0.4), {}};
  FrontEndOptions front_end;
  front_end.const_overrides = &consts;
  c->description = runFrontEnd(id, front_end, c->sources, c->diags);
  if (!c->diags.hasErrors()) c->experiment = compileModel(*c->description, c->diags, {});
  return c;
}

TEST(ConstOverride, ChangesEveryUseBeforeEvaluation) {
  auto c = withConst("HIP0");
  ASSERT_TRUE(c->experiment) << c->messages();
  const Model& m = c->experiment->model;
  ASSERT_EQ(m.nq, 2);
  EXPECT_DOUBLE_EQ(m.qpos0[0], 0.4);
  EXPECT_DOUBLE_EQ(m.qpos0[1], -0.2);
}

TEST(ConstOverride, UnknownNameSuggestsTheNearestConst) {
  auto c = withConst("HIP");
  EXPECT_FALSE(c->experiment);
  EXPECT_TRUE(c->hasMessage("--set 'HIP' names no const of the file's top level")) << c->messages();
  EXPECT_TRUE(c->hasMessage("did you mean 'HIP0'?")) << c->messages();
}

TEST(WildcardOverride, StarSetsEveryMatchAndMustMatch) {
  CompileOptions o;
  Value damping = Value::makeNumber(0.7);
  damping.bare = true;
  o.overrides.push_back({"bot.*.hip.damping", damping, {}});
  auto c = compileText(kTwoLegs, o);
  ASSERT_TRUE(c->experiment) << c->messages();
  EXPECT_DOUBLE_EQ(c->experiment->model.dof_damping[0], 0.7);
  EXPECT_DOUBLE_EQ(c->experiment->model.dof_damping[1], 0.7);

  CompileOptions typo;
  typo.overrides.push_back({"bot.*.hip.dampin", damping, {}});
  typo.overrides.push_back({"bot.**.damping", damping, {}});
  auto bad = compileText(kTwoLegs, typo);
  EXPECT_FALSE(bad->experiment);
  EXPECT_TRUE(bad->hasMessage("'bot.*.hip.dampin' matches no feature or parameter")) << bad->messages();
  EXPECT_TRUE(bad->hasMessage("did you mean 'bot.*.hip.damping'?")) << bad->messages();
  EXPECT_TRUE(bad->hasMessage("'**' is not a wildcard")) << bad->messages();
}

}  // namespace
}  // namespace chitin::model::test
