// Controller shape parameters in stubs (`legs = 4; pattern = trot;
// phases = (...)`): the ports follow them in wiring checks and the feature
// registry, shapes that do not fit are errors at the property, and the
// quadruped example trots.
#include <cmath>

#include "model_test_support.h"

namespace chitin::model::test {
namespace {

std::string example(const std::string& name) { return std::string(CHITIN_EXAMPLES_DIR) + "/" + name; }

// `line:col: error: message` of the first error, as chitin prints it (without the file).
std::string firstError(const Compiled& c) {
  const std::string m = c.messages();
  const std::size_t at = m.find("test.chitin:");
  if (at == std::string::npos) return m;
  return m.substr(at + 12, m.find('\n', at) - at - 12);
}

TEST(ControllerShape, PortsFollowTheLegsInWiringAndFeatures) {
  auto c = compileText(twoJoints(R"(
CONTROLLER cpg { class = "HopfCPG"; legs = 4; pattern = trot; samplerate = 1 ms;
  OUTPUTVAR x_3 { feature = r.arm.a.Joint_GoalAngle; } })"));
  ASSERT_TRUE(c->experiment) << c->messages();
  const control::ControllerSpec& cs = c->experiment->control.controllers.at(0);
  ASSERT_EQ(cs.shape.size(), 2u);
  EXPECT_EQ(cs.shape[0].name, "legs");
  EXPECT_EQ(cs.shape[0].number, 4);
  EXPECT_EQ(cs.shape[1].text, "trot");
  EXPECT_TRUE(c->experiment->features.find("cpg.phase_3"));   // a port of the fourth oscillator
  EXPECT_FALSE(c->experiment->features.find("cpg.phase_4"));  // no fifth
  EXPECT_FALSE(c->experiment->features.find("cpg.pattern"));  // a choice is no number to log or set

  auto five = compileText(twoJoints(R"(
CONTROLLER cpg { class = "HopfCPG"; legs = 4; pattern = trot;
  OUTPUTVAR x_4 { feature = r.arm.a.Joint_GoalAngle; } })"));
  EXPECT_FALSE(five->experiment);
  EXPECT_TRUE(five->hasMessage("class HopfCPG has no output 'x_4'")) << five->messages();
}

TEST(ControllerShape, APatternForOtherLegsIsAnErrorAtThePattern) {
  auto c = compileText(twoJoints("CONTROLLER cpg { class = \"HopfCPG\"; legs = 4; pattern = tripod; }"));
  EXPECT_FALSE(c->experiment);
  EXPECT_EQ(firstError(*c), "10:57: error: controller 'cpg': HopfCPG: pattern 'tripod' is for 6 legs, but legs = 4");

  auto phases = compileText(twoJoints("CONTROLLER g { class = \"TripodGait\"; legs = 4; phases = (0, 0.5, 0.5); }"));
  EXPECT_EQ(firstError(*phases), "10:57: error: controller 'g': TripodGait: phases gives 3 lags, but legs = 4 (one "
                                 "lag per leg, in cycles)");
}

TEST(ControllerShape, ValuesOfTheWrongKindAreErrorsWithTheFix) {
  auto typo = compileText(twoJoints("CONTROLLER g { class = \"TripodGait\"; pattern = trott; }"));
  EXPECT_EQ(firstError(*typo), "10:48: error: controller 'g': unknown pattern 'trott'");
  EXPECT_TRUE(typo->hasMessage("did you mean 'trot'?")) << typo->messages();
  auto quoted = compileText(twoJoints("CONTROLLER g { class = \"TripodGait\"; legs = 4; pattern = \"trot\"; }"));
  EXPECT_TRUE(quoted->hasMessage("(write the name without quotes)")) << quoted->messages();
  auto half = compileText(twoJoints("CONTROLLER g { class = \"TripodGait\"; legs = 4.5; }"));
  EXPECT_TRUE(half->hasMessage("'legs' is a count: write a whole number without a unit")) << half->messages();
  auto degrees = compileText(twoJoints("CONTROLLER g { class = \"TripodGait\"; legs = 4; phases = (0, 180 deg, 180 deg, 0); }"));
  EXPECT_TRUE(degrees->hasMessage("'phases' is a list of bare numbers in cycles")) << degrees->messages();
  auto odd = compileText(twoJoints("CONTROLLER g { class = \"StanceSwingReflex\"; legs = 5; }"));
  EXPECT_EQ(firstError(*odd), "10:52: error: controller 'g': StanceSwingReflex: legs must be even (left and right "
                              "legs), got 5");
  // A fixed pattern replaces the numeric gait: `gait` is no parameter then.
  auto both = compileText(twoJoints("CONTROLLER cpg { class = \"HopfCPG\"; pattern = tripod; gait = 2; }"));
  EXPECT_TRUE(both->hasMessage("class HopfCPG has no parameter 'gait'")) << both->messages();
}

TEST(ControllerShape, ShapeCannotBeSetFromTheCommandLine) {
  CompileOptions o;
  o.overrides.push_back(override("g.legs", Value::makeNumber(4)));
  auto c = compileText(twoJoints("CONTROLLER g { class = \"TripodGait\"; legs = 6; }"), o);
  EXPECT_FALSE(c->experiment);
  EXPECT_TRUE(c->hasMessage("'g.legs' decides which ports the controller has: it cannot be changed with --set"))
      << c->messages();
}

TEST(ControllerShape, QuadrupedExampleTrotsForward) {
  CompileOptions o;
  o.output_dir = freshDir("quadruped");
  o.duration = 3;
  auto c = compileFile(example("quadruped/quadruped.chitin"), o);
  ASSERT_TRUE(c->experiment) << c->messages();
  EXPECT_EQ(c->experiment->model.nv, 6 + 12);
  auto simulation = makeSimulation(*c->experiment);
  const sim::RunSummary s = simulation->run();
  simulation->finish();
  EXPECT_FALSE(s.diverged);
  const Table body = readCsv(o.output_dir + "/body.csv");
  const int x = body.column("dog.base.Body_Position.x"), z = body.column("dog.base.Body_Position.z");
  double low = 1;
  for (const auto& row : body.rows) low = std::min(low, row[z]);
  EXPECT_GT(body.rows.back()[x] - body.rows.front()[x], 0.3);  // > 10 cm/s, about 0.4 body lengths/s
  EXPECT_GT(low, 0.09);                                        // it stays up (10.5 cm at the start)
  // The diagonal pairs swing together and alternate with each other.
  const Table gait = readCsv(o.output_dir + "/gait.csv");
  const int l1 = gait.column("dog.gait.L1_swing"), r1 = gait.column("dog.gait.R1_swing"),
            l2 = gait.column("dog.gait.L2_swing"), r2 = gait.column("dog.gait.R2_swing");
  for (const auto& row : gait.rows) {
    EXPECT_EQ(row[l1], row[r2]) << "t = " << row[0];
    EXPECT_EQ(row[r1], row[l2]) << "t = " << row[0];
    EXPECT_NE(row[l1], row[r1]) << "t = " << row[0];
  }
}

}  // namespace
}  // namespace chitin::model::test
