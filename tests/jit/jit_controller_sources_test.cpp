// `source = "file.cpp";` controllers through the model compiler and the JIT:
// the class compiles in process and runs; compile errors point into the
// source; a source without a registration, a missing file and a missing
// compiler are errors at the stub.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "jit/jit_controller_sources.h"
#include "model_test_support.h"

namespace chitin::model::test {
namespace {

std::string controllerSource(const std::string& name) {
  return std::string(CHITIN_CONTROLLER_TEST_DATA) + "/" + name;
}

// The two-joint arm with one stub whose class comes from `source`.
std::string withSourceStub(const std::string& class_name, const std::string& source) {
  return twoJoints(R"(CONTROLLER scale { class = ")" + class_name + R"("; source = ")" + source + R"("; gain = 3;
  INPUTVAR in { feature = r.arm.a.Joint_GoalAngle; }
  OUTPUTVAR out { feature = r.arm.b.Joint_GoalAngle; } })");
}

CompileOptions jitOptions() {
  jit::JitOptions jit;
  jit.cache_dir = (std::filesystem::temp_directory_path() / "chitin_jit_controller_sources_cache").string();
  CompileOptions o;
  o.source_compiler = std::make_shared<jit::JitControllerSources>(jit);
  return o;
}

TEST(ControllerSources, ClassCompiledFromSourceRuns) {
  CompileOptions o = jitOptions();
  ParameterOverride in;
  in.path = "r.arm.a.Joint_GoalAngle";
  in.value = Value::makeNumber(0.1);
  o.overrides.push_back(in);
  auto c = compileText(withSourceStub("SourceScaleAndCount", controllerSource("scale_and_count.cpp")), o);
  ASSERT_TRUE(c->experiment) << c->messages();
  EXPECT_EQ(c->experiment->controller_classes->find("SourceScaleAndCount")->origin,
            "jit:" + controllerSource("scale_and_count.cpp"));
  auto s = makeSimulation(*c->experiment);
  s->tick();
  s->tick();
  // out = gain * in + 0.001 count: 3 * 0.1 + 0.001 at the second tick
  const FeatureEntry* out = c->experiment->features.find("r.arm.b.Joint_GoalAngle");
  ASSERT_TRUE(out && out->ref);
  double value = 0;
  s->read(*out->ref, &value);
  EXPECT_NEAR(value, 0.301, 1e-12);
}

// A SENSOR's and an ACTUATOR's `source =` (tests/data/sensors): the classes
// run in process, and the experiment (its registry of the classes, then the
// code behind them) is destroyed without touching unloaded code.
TEST(ControllerSources, SensorAndActuatorClassesFromSourceRun) {
  CompileOptions o = jitOptions();
  o.output_dir = freshDir("sensor_source");
  auto c = compileFile(std::string(CHITIN_SENSOR_TEST_DATA) + "/spring_pendulum_source.chitin", o);
  ASSERT_TRUE(c->experiment) << c->messages();
  {
    auto s = makeSimulation(*c->experiment);
    s->tick();
    const double q = readPath(*c->experiment, *s, "pendulum.arm.rod.Joint_Angle");
    const double qd = readPath(*c->experiment, *s, "pendulum.arm.rod.Joint_Velocity");
    EXPECT_NEAR(readPath(*c->experiment, *s, "pendulum.arm.rod.gauge.strain"), 0.002 * q + 0.0005 * qd, 1e-15);
    EXPECT_NEAR(readPath(*c->experiment, *s, "pendulum.arm.rod.spring.torque"), -2 * M_PI / 180, 1e-15);
  }
  c.reset();
}

TEST(ControllerSources, PathIsRelativeToTheDescription) {
  const std::string dir = freshDir("controller_source_relative");
  std::filesystem::create_directories(dir + "/ctrl");
  std::filesystem::copy_file(controllerSource("scale_and_count.cpp"), dir + "/ctrl/scale_and_count.cpp");
  std::filesystem::copy_file(controllerSource("scale_and_count_helpers.h"), dir + "/ctrl/scale_and_count_helpers.h");
  {
    std::ofstream f(dir + "/robot.chitin");
    f << withSourceStub("SourceScaleAndCount", "ctrl/scale_and_count.cpp");
  }
  auto c = compileFile(dir + "/robot.chitin", jitOptions());
  EXPECT_TRUE(c->experiment) << c->messages();
}

TEST(ControllerSources, CompileErrorPointsIntoTheSource) {
  auto c = compileText(withSourceStub("Broken", controllerSource("does_not_compile.cpp")), jitOptions());
  EXPECT_FALSE(c->experiment);
  const std::string m = c->messages();
  EXPECT_NE(m.find("test.chitin:10:"), std::string::npos) << m;  // the `source` property
  EXPECT_NE(m.find("does not compile"), std::string::npos) << m;
  EXPECT_NE(m.find("does_not_compile.cpp:8:"), std::string::npos) << m;  // clang's position in the source
  EXPECT_NE(m.find("undeclared_gain"), std::string::npos) << m;
}

TEST(ControllerSources, SourceWithoutRegistrationIsAnError) {
  auto c = compileText(withSourceStub("Forgotten", controllerSource("registers_nothing.cpp")), jitOptions());
  EXPECT_FALSE(c->experiment);
  EXPECT_TRUE(c->hasMessage("registers no controller, sensor or actuator class")) << c->messages();
  EXPECT_TRUE(c->hasMessage("CHITIN_REGISTER_CONTROLLER")) << c->messages();
}

TEST(ControllerSources, MissingFileIsAnError) {
  auto c = compileText(withSourceStub("X", controllerSource("no_such_file.cpp")), jitOptions());
  EXPECT_FALSE(c->experiment);
  EXPECT_TRUE(c->hasMessage("no_such_file.cpp' does not exist")) << c->messages();
}

TEST(ControllerSources, WithoutACompilerTheStubIsAnError) {
  auto c = compileText(withSourceStub("SourceScaleAndCount", controllerSource("scale_and_count.cpp")));
  EXPECT_FALSE(c->experiment);
  EXPECT_TRUE(c->hasMessage("C++ sources are compiled by the JIT")) << c->messages();
}

}  // namespace
}  // namespace chitin::model::test
