// Numbers that do not fit (issue 17): every time that becomes a tick count
// (run length, LOG interval, channel delay and sample period) is converted
// with checked arithmetic (chitin/time_steps.h) and rejected at its property
// when it does not fit; the seed is a whole number 0 .. 2^64 - 1.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include "chitin/control/channel.h"
#include "chitin/time_steps.h"
#include "model_test_support.h"

namespace chitin::model::test {
namespace {

/// twoJoints' robot with a PD stub whose angle input has `channel` written
/// into it, and the experiment `experiment` (without its closing brace).
std::string described(const std::string& channel, const std::string& experiment) {
  std::string text = twoJoints(R"(
CONTROLLER pd {
  class = "SimplePD"; samplerate = 1 ms; kp = 2;
  INPUTVAR angle  { feature = r.arm.a.Joint_Angle; )" + channel + R"( }
  INPUTVAR goal   { feature = r.arm.a.Joint_GoalAngle; }
  OUTPUTVAR torque { feature = r.arm.a.Joint_Torque; }
}
)");
  const std::string standard = "EXPERIMENT e { duration = 0.2 s; timestep = 1 ms; seed = 3; }";
  text.replace(text.find(standard), standard.size(), "EXPERIMENT e { " + experiment + " }");
  return text;
}

/// The line of the first occurrence of `needle` in `text` (1-based).
int lineOf(const std::string& text, const std::string& needle) {
  const std::size_t at = text.find(needle);
  EXPECT_NE(at, std::string::npos) << needle;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

/// Whether a diagnostic "test.chitin:LINE:..: error: ...needle..." was given.
bool errorAtLine(const Compiled& c, int line, const std::string& needle) {
  for (const Diagnostic& d : c.diags.diagnostics())
    if (d.severity == Severity::Error && static_cast<int>(d.range.line) == line &&
        d.message.find(needle) != std::string::npos)
      return true;
  return false;
}

const char* kTiming = "duration = 0.2 s; timestep = 1 ms;";

// ---- the one conversion ----

TEST(StepCount, RoundsWhatFitsAndRefusesWhatDoesNot) {
  EXPECT_EQ(countSteps(0.2, 1e-3, kMaxRunSteps).steps, 200);
  EXPECT_TRUE(countSteps(0.2, 1e-3, kMaxRunSteps).whole);
  const StepCount rounded = countSteps(2.5e-3, 1e-3, kMaxRunSteps);
  EXPECT_TRUE(rounded.ok());
  EXPECT_FALSE(rounded.whole);
  EXPECT_EQ(rounded.steps, 3);
  // 2^31 and 2^32 ticks, 1e300 s and infinity: past the limit, never wrapped into a small count.
  for (double seconds : {2147483.648, 4294967.296, 1e300, std::numeric_limits<double>::infinity()})
    EXPECT_EQ(countSteps(seconds, 1e-3, kMaxPeriodTicks).status, StepCount::Status::TooMany) << seconds;
  EXPECT_EQ(countSteps(2147483.647, 1e-3, kMaxPeriodTicks).steps, 2147483647);
  EXPECT_EQ(countSteps(-1, 1e-3, kMaxRunSteps).status, StepCount::Status::BadInput);
  EXPECT_EQ(countSteps(std::nan(""), 1e-3, kMaxRunSteps).status, StepCount::Status::BadInput);
  EXPECT_EQ(countSteps(1, 0, kMaxRunSteps).status, StepCount::Status::BadInput);
}

// ---- channel delays ----

TEST(Limits, HugeDelaysAreErrorsAtTheDelayNotDelayZero) {
  // 1e300 s, 2^31 and 2^32 ticks (the last used to wrap to delay 0), 1e6 s (a 8 GB ring).
  for (const char* delay : {"1e300", "2147483.648 s", "4294967.296 s", "1e6 s"}) {
    const std::string text = described(std::string("delay = ") + delay + ";", kTiming);
    CompileOptions options;  // no end: the delay is not longer than the experiment
    options.duration = std::numeric_limits<double>::infinity();
    auto c = compileText(text, options);
    EXPECT_FALSE(c->experiment) << delay;
    EXPECT_TRUE(errorAtLine(*c, lineOf(text, "delay ="), "a channel delays by at most 1048576 steps (1048.576 s"))
        << delay << "\n"
        << c->messages();
  }
}

TEST(Limits, TheLongestDelayFitsAndIsExact) {
  CompileOptions options;
  options.duration = std::numeric_limits<double>::infinity();
  const std::string text = described("delay = 1048.576 s;", kTiming);
  auto c = compileText(text, options);
  ASSERT_TRUE(c->experiment) << c->messages();
  const control::ChannelCheck check =
      control::checkChannel(c->experiment->control.controllers[0].inputs[0].channel, 1e-3);
  ASSERT_TRUE(check.ok()) << check.error;
  EXPECT_EQ(check.timing.delay_ticks, control::kMaxDelayTicks);
  EXPECT_TRUE(check.warning.empty()) << check.warning;
}

TEST(Limits, ADelayLongerThanTheExperimentIsAnError) {
  const std::string text = described("delay = 0.5 s;", kTiming);
  auto c = compileText(text);
  EXPECT_FALSE(c->experiment);
  EXPECT_TRUE(errorAtLine(*c, lineOf(text, "delay ="), "is longer than the experiment (0.2 s)")) << c->messages();
  EXPECT_TRUE(compileText(described("delay = 0.1 s;", kTiming))->experiment);
}

// ---- LOG intervals ----

TEST(Limits, LogIntervalBeyondTheTickCounterIsAnError) {
  // 1 h at 1 us is 3.6e9 steps: it used to wrap and log every step, with a false warning.
  const std::string text = described("", R"(duration = 1 ms; timestep = 1 us;
    LOG l { file = "limits_hour.csv"; interval = 3600 s; record = r.arm.a.Joint_Angle; })");
  auto c = compileText(text);
  EXPECT_FALSE(c->experiment);
  EXPECT_TRUE(errorAtLine(*c, lineOf(text, "interval ="), "is more than 2147483647 time steps")) << c->messages();
  EXPECT_FALSE(c->hasMessage("rounded to 1 time steps")) << c->messages();
  EXPECT_TRUE(c->hasMessage("the longest interval at this time step is 2147.48 s")) << c->messages();

  auto fine = compileText(described("", R"(duration = 1 ms; timestep = 1 us;
    LOG l { file = "limits_ten.csv"; interval = 10 ms; record = r.arm.a.Joint_Angle; })"));
  ASSERT_TRUE(fine->experiment) << fine->messages();
  EXPECT_EQ(fine->experiment->spec.logs[0].interval, 10000);
  EXPECT_EQ(fine->diags.warningCount(), 0u) << fine->messages();
}

// ---- durations ----

TEST(Limits, DurationsThatDoNotFitAreErrors) {
  const std::string huge = described("", "duration = 1e300; timestep = 1 ms;");
  auto c = compileText(huge);
  EXPECT_FALSE(c->experiment);
  EXPECT_TRUE(errorAtLine(*c, lineOf(huge, "duration ="), "is more than 9007199254740992 time steps"))
      << c->messages();
  EXPECT_TRUE(c->hasMessage("the longest run at this time step is 9.0072e+12 s")) << c->messages();

  const std::string short_run = described("", "duration = 0.4 ms; timestep = 1 ms;");
  c = compileText(short_run);
  EXPECT_FALSE(c->experiment);
  EXPECT_TRUE(errorAtLine(*c, lineOf(short_run, "duration ="), "is shorter than one time step (0.001 s)"))
      << c->messages();

  CompileOptions options;  // --duration: the same checks, named after the option
  options.duration = 1e300;
  c = compileText(described("", kTiming), options);
  EXPECT_FALSE(c->experiment);
  EXPECT_TRUE(c->hasMessage("error: --duration: the duration (1e+300 s) is more than")) << c->messages();
  options.duration = 1e-6;
  c = compileText(described("", kTiming), options);
  EXPECT_TRUE(c->hasMessage("error: --duration: the duration (1e-06 s) is shorter than one time step"))
      << c->messages();
}

/// Stops the run (through its stop flag) after `ticks` ticks.
class StopAfter final : public sim::ControllerHook {
 public:
  StopAfter(std::atomic<bool>& stop, long ticks) : stop_(stop), left_(ticks) {}
  void control(const Model&, const Data&, sim::SimState&) override {
    if (--left_ == 0) stop_.store(true);
  }

 private:
  std::atomic<bool>& stop_;
  long left_;
};

TEST(Limits, AnInfiniteDurationRunsUntilInterrupted) {
  CompileOptions options;
  options.duration = std::numeric_limits<double>::infinity();
  auto c = compileText(described("", kTiming), options);
  ASSERT_TRUE(c->experiment) << c->messages();
  EXPECT_TRUE(std::isinf(c->experiment->spec.duration));
  std::unique_ptr<sim::Simulation> simulation = makeSimulation(*c->experiment);
  std::atomic<bool> stop{false};
  StopAfter hook(stop, 1500);  // longer than the experiment's own 0.2 s
  simulation->addController(&hook);
  const sim::RunSummary summary = simulation->run(-1, &stop);
  EXPECT_TRUE(summary.interrupted);
  EXPECT_EQ(summary.steps, 1500);
  EXPECT_NEAR(summary.simulated_time, 1.5, 1e-12);
}

TEST(Limits, TooManyStepsWarnsAtTheTimestep) {
  // 0.2 s at 1e-12 s: 2e11 steps.
  const std::string text = described("", "duration = 0.2 s; timestep = 1e-12;");
  auto c = compileText(text);
  EXPECT_TRUE(c->hasMessage("the duration of EXPERIMENT 'e' is 200000000000 time steps")) << c->messages();
  EXPECT_TRUE(c->hasMessage("more than 1000000000 steps")) << c->messages();
  auto fine = compileText(described("", kTiming));
  EXPECT_FALSE(fine->hasMessage("time steps")) << fine->messages();
}

// ---- seeds ----

TEST(Limits, SeedIsAWholeNumberUpTo2To64) {
  struct Case {
    const char* written;
    bool ok;
    std::uint64_t seed;
  };
  const Case cases[] = {
      {"0", true, 0},
      {"7", true, 7},
      {"1e19", true, 10000000000000000000ull},
      {"18446744073709551615", true, 18446744073709551615ull},  // read exactly, not through a double
      {"18446744073709551614", true, 18446744073709551614ull},
      {"18446744073709551616", false, 0},
      {"1e30", false, 0},
      {"0.5", false, 0},
      {"-1", false, 0},
  };
  for (const Case& k : cases) {
    const std::string text = described("", std::string(kTiming) + " seed = " + k.written + ";");
    auto c = compileText(text);
    if (k.ok) {
      ASSERT_TRUE(c->experiment) << k.written << "\n" << c->messages();
      EXPECT_EQ(c->experiment->seed, k.seed) << k.written;
      EXPECT_EQ(c->experiment->control.seed, k.seed) << k.written;
    } else {
      EXPECT_FALSE(c->experiment) << k.written;
      EXPECT_TRUE(errorAtLine(*c, lineOf(text, "seed ="), "18446744073709551615")) << k.written << "\n"
                                                                                    << c->messages();
    }
  }
  CompileOptions options;
  options.seed = std::numeric_limits<std::uint64_t>::max();
  auto c = compileText(described("", kTiming), options);
  ASSERT_TRUE(c->experiment) << c->messages();
  EXPECT_EQ(c->experiment->control.seed, std::numeric_limits<std::uint64_t>::max());
}

TEST(Limits, ParseSeedTakesDigitsOnly) {
  EXPECT_EQ(parseSeed("0"), std::optional<std::uint64_t>(0));
  EXPECT_EQ(parseSeed("18446744073709551615"), std::optional<std::uint64_t>(18446744073709551615ull));
  for (const char* bad : {"", "-1", "+1", "0.5", "1e3", "18446744073709551616", "99999999999999999999", "7 "})
    EXPECT_FALSE(parseSeed(bad)) << bad;
}

// Messages name a robot by its own name, not its base body's path.
TEST(RunMessages, RobotsAreNamedByTheirOwnName) {
  auto c = compileText(described("", kTiming));
  ASSERT_TRUE(c->experiment) << c->messages();
  const Model& m = c->experiment->model;
  ASSERT_EQ(m.nrobot, 1);
  EXPECT_EQ(m.robot_name[0], "r");
  EXPECT_EQ(m.body_name[m.robot_base_body[0]], "r.torso");
  EXPECT_EQ(m.dofDescription(0), "joint 'r.arm.a' of robot 'r'");
}

}  // namespace
}  // namespace chitin::model::test
