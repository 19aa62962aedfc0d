// Controller_Steps and Perturb_Active in logs and as controller inputs,
// against the scheduler's rule (step() at tick 0, then every m ticks) and the
// pulse's tick coverage (docs/simulation.md, the feature table), counted in
// whole ticks here rather than read back from the runtime.
#include <gtest/gtest.h>

#include <cmath>

#include "model_test_support.h"

namespace chitin::model::test {
namespace {

// h = 0.25 ms; gen steps every m = 8 ticks; watch runs every tick, after gen
// (description order: reading a feature adds no dependency). The pulse covers
// the ticks 400 .. 599 exactly: [0.1 s, 0.15 s).
const char* kStepsAndPulse = R"(
ROBOT r { BODY b { mass = 1 kg; sphere = 5 cm; position = (0, 0, 1 m); } }
CONTROLLER gen { class = "SineGenerator"; samplerate = 2 ms; amplitude = 1; frequency = 1 Hz; }
CONTROLLER watch { class = "SimplePD"; kp = 0; kd = 0;
  INPUTVAR angle { feature = gen.Controller_Steps; }
  INPUTVAR goal { feature = e.kick.Perturb_Active; } }
EXPERIMENT e { duration = 0.3 s; timestep = 0.25 ms;
  PERTURB kick { at = 0.1 s; duration = 0.05 s; body = r.b; force = (2 N, 0, 0); }
  LOG coarse { file = "coarse.csv"; interval = 10 ms;
               record = gen.Controller_Steps, watch.Controller_Steps, e.kick.Perturb_Active; }
  LOG fine { file = "fine.csv"; interval = 2.5 ms;
             record = gen.Controller_Steps, e.kick.Perturb_Active, watch.angle.Input_Value, watch.goal.Input_Value; } }
)";

constexpr int kGenTicks = 8;                          // 2 ms / 0.25 ms
constexpr long kPulseFirst = 400, kPulseEnd = 600;    // ticks 0.1 s / h and 0.15 s / h
constexpr double kH = 0.25e-3;

long tickOf(double t) { return std::lround(t / kH); }
// step() calls at the ticks 0 .. k - 1 of a controller stepping at every m-th tick from tick 0.
double callsBefore(long k, int m) { return static_cast<double>((k + m - 1) / m); }
double pulseActs(long k) { return k >= kPulseFirst && k < kPulseEnd ? 1 : 0; }

std::unique_ptr<Compiled> runStepsAndPulse(const std::string& dir) {
  CompileOptions o;
  o.output_dir = freshDir(dir);
  o.force = true;
  auto c = compileText(kStepsAndPulse, o);
  if (!c->experiment) return c;
  auto s = makeSimulation(*c->experiment);
  s->run();
  s->finish();
  return c;
}

TEST(ControllerSteps, LogRowsCountTheCallsBeforeTheirTime) {
  auto c = runStepsAndPulse("controller_steps");
  ASSERT_TRUE(c->experiment) << c->messages();
  const Table coarse = readCsv(c->experiment->spec.logs[0].file);
  ASSERT_EQ(coarse.rows.size(), 31u);  // t = 0, 10 ms, ..., 300 ms
  const int gen = coarse.column("gen.Controller_Steps"), watch = coarse.column("watch.Controller_Steps");
  for (const std::vector<double>& row : coarse.rows) {
    const long k = tickOf(row[0]);
    EXPECT_EQ(row[gen], std::round(row[0] / 2e-3)) << "t = " << row[0];  // t / 2 ms: 0 at t = 0, 5 at 10 ms
    EXPECT_EQ(row[gen], callsBefore(k, kGenTicks)) << "t = " << row[0];
    EXPECT_EQ(row[watch], static_cast<double>(k)) << "t = " << row[0];  // every tick
  }
  EXPECT_EQ(coarse.rows.back()[gen], 150);
  // Rows every 10 ticks: the first call at tick 0 shows in the row at 2.5 ms, k not a multiple of 8.
  const Table fine = readCsv(c->experiment->spec.logs[1].file);
  ASSERT_EQ(fine.rows.size(), 121u);
  const int steps = fine.column("gen.Controller_Steps");
  EXPECT_EQ(fine.rows[0][steps], 0);
  EXPECT_EQ(fine.rows[1][steps], 2);  // ticks 0 and 8 before tick 10
  EXPECT_EQ(fine.rows[2][steps], 3);  // 0, 8, 16 before tick 20
  for (const std::vector<double>& row : fine.rows)
    EXPECT_EQ(row[steps], callsBefore(tickOf(row[0]), kGenTicks)) << "t = " << row[0];
}

TEST(ControllerSteps, AnInputOfALaterControllerSeesTheCountAfterThisTicksStep) {
  auto c = runStepsAndPulse("controller_steps_input");
  ASSERT_TRUE(c->experiment) << c->messages();
  const Table fine = readCsv(c->experiment->spec.logs[1].file);
  const int input = fine.column("watch.angle.Input_Value");
  EXPECT_EQ(fine.rows[0][input], 0);  // nothing delivered before the first tick
  for (std::size_t r = 1; r < fine.rows.size(); ++r) {
    // The row at k shows the value delivered at tick k - 1, read after gen's step there: 1 + floor((k - 1) / 8).
    const long k = tickOf(fine.rows[r][0]);
    EXPECT_EQ(fine.rows[r][input], static_cast<double>(1 + (k - 1) / kGenTicks)) << "t = " << fine.rows[r][0];
  }
}

TEST(PerturbActive, OneExactlyInTheRowsWithinThePulse) {
  auto c = runStepsAndPulse("perturb_active");
  ASSERT_TRUE(c->experiment) << c->messages();
  const Table coarse = readCsv(c->experiment->spec.logs[0].file);
  const int active = coarse.column("e.kick.Perturb_Active");
  int ones = 0;
  for (const std::vector<double>& row : coarse.rows) {
    const bool within = row[0] >= 0.1 - 1e-12 && row[0] < 0.15 - 1e-12;
    EXPECT_EQ(row[active], within ? 1 : 0) << "t = " << row[0];
    ones += row[active] == 1;
  }
  EXPECT_EQ(ones, 5);  // 0.10 .. 0.14
  const Table fine = readCsv(c->experiment->spec.logs[1].file);
  const int row_active = fine.column("e.kick.Perturb_Active"), input = fine.column("watch.goal.Input_Value");
  for (std::size_t r = 0; r < fine.rows.size(); ++r) {
    const long k = tickOf(fine.rows[r][0]);
    EXPECT_EQ(fine.rows[r][row_active], pulseActs(k)) << "t = " << fine.rows[r][0];  // the tick starting at t
    // An input at tick k - 1 reads that tick's: the row after it shows it.
    EXPECT_EQ(fine.rows[r][input], r == 0 ? 0 : pulseActs(k - 1)) << "t = " << fine.rows[r][0];
  }
}

// A pulse edge inside a tick: the partly covered tick counts (c > 0), the
// first tick after it does not; the wrench is added in exactly those ticks.
TEST(PerturbActive, APartlyCoveredTickCounts) {
  std::string text = kStepsAndPulse;
  const std::string pulse = "at = 0.1 s; duration = 0.05 s;";
  text.replace(text.find(pulse), pulse.size(), "at = 100.1 ms; duration = 49.8 ms;");  // ticks 400.4 .. 599.6
  CompileOptions o;
  o.output_dir = freshDir("perturb_partial");
  auto c = compileText(text, o);
  ASSERT_TRUE(c->experiment) << c->messages();
  auto s = makeSimulation(*c->experiment);
  const FeatureEntry* active = c->experiment->features.find("e.kick.Perturb_Active");
  const FeatureEntry* force = c->experiment->features.find("r.b.Body_ExternalForce");
  ASSERT_TRUE(active && active->ref && force && force->ref);
  for (long k = 0; k < 700; ++k) {
    double a = -1, after[3];
    s->read(*active->ref, &a);
    s->tick();
    s->read(*force->ref, after);
    EXPECT_EQ(a, k >= 400 && k <= 599 ? 1 : 0) << "tick " << k;
    // Body_ExternalForce holds the last tick's perturbation: c * 2 N, c = 0.6 at both edges.
    const double c_k = k == 400 || k == 599 ? 0.6 : a;
    EXPECT_NEAR(after[0], 2 * c_k, 1e-9) << "tick " << k;
  }
}

TEST(PerturbActive, APerturbationOfAnotherExperimentIsNotSimulated) {
  std::string text = kStepsAndPulse;
  text += "EXPERIMENT other { duration = 0.1 s; PERTURB p { at = 0; duration = 1 ms; body = r.b; } }\n";
  text.replace(text.find("record = gen.Controller_Steps, watch"), std::string("record = ").size(),
               "record = other.p.Perturb_Active, ");
  CompileOptions o;
  o.output_dir = freshDir("perturb_other");
  o.experiment = "e";
  auto c = compileText(text, o);
  EXPECT_FALSE(c->experiment);
  EXPECT_TRUE(c->hasMessage("'other.p.Perturb_Active' has no value during the run")) << c->messages();
}

}  // namespace
}  // namespace chitin::model::test
