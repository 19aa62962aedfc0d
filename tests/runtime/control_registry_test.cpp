// The controller registry: the standard library, static registration in the
// executable, a plugin built by the tests, registration scopes (the JIT route)
// and error messages.
#include <algorithm>
#include <sstream>

#include <gtest/gtest.h>

#include "chitin/control/registry.h"

namespace {

// Registered by a static initialiser of this test executable: goes to global().
class StaticEcho : public chitin::Controller {
 public:
  void declare(chitin::Declarations& d) override {
    d.input("in", in_);
    d.output("out", out_);
  }
  void step(double, double) override { out_ = in_; }
  double in_ = 0, out_ = 0;
};

}  // namespace

CHITIN_REGISTER_CONTROLLER(StaticEcho, "TestStaticEcho")

namespace user_space {
// A class a generated tick can name: the registration records its C++ type.
class NamedEcho : public chitin::Controller {
 public:
  void declare(chitin::Declarations& d) override { d.output("out", out_); }
  void step(double, double) override {}
  double out_ = 0;
};
}  // namespace user_space

namespace chitin::control {
namespace {

double* port(Declarations& d, const char* name) {
  const PortDeclaration* p = d.find(name);
  EXPECT_TRUE(p) << name;
  return p ? p->value : nullptr;
}

TEST(ControlRegistry, GlobalHoldsStandardAndStaticClasses) {
  ControllerRegistry& global = ControllerRegistry::global();
  ASSERT_TRUE(global.find("SimplePD"));
  ASSERT_TRUE(global.find("PID"));
  EXPECT_EQ(global.find("SimplePD")->origin, "stdlib");
  ASSERT_TRUE(global.find("TestStaticEcho"));
  EXPECT_EQ(global.find("TestStaticEcho")->origin, "static");
  const std::vector<PortInfo> ports = global.describe("SimplePD");
  ASSERT_EQ(ports.size(), 6u);
  EXPECT_EQ(ports[0].name, "kp");
  EXPECT_EQ(ports[0].kind, PortKind::Parameter);
  EXPECT_EQ(ports[0].default_value, 1.0);
  EXPECT_EQ(ports[0].unit, "N m/rad");
  EXPECT_EQ(ports[4].name, "velocity");
  EXPECT_TRUE(ports[4].optional);
}

TEST(ControlRegistry, UnknownClassListsAvailableAndNearest) {
  ControllerRegistry r;
  registerStandardControllers(r);
  // The standard library grows; check the classes this test relies on and the
  // message's shape, not the whole list.
  const std::vector<std::string> names = r.names();
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
  EXPECT_NE(std::find(names.begin(), names.end(), "PID"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "SimplePD"), names.end());
  std::string available;
  for (const std::string& n : names) available += (available.empty() ? "" : ", ") + n;
  EXPECT_EQ(r.unknownClassMessage("SimplePd"),
            "unknown controller class 'SimplePd' (did you mean 'SimplePD'?); available: " + available);
  EXPECT_THROW(r.create("Nope"), UnknownControllerError);
  EXPECT_THROW(registerStandardControllers(r), std::invalid_argument);  // duplicates
}

TEST(ControlRegistry, InstancesHaveIndependentState) {
  ControllerRegistry r;
  registerStandardControllers(r);
  auto a = r.create("PID"), b = r.create("PID");
  Declarations da, db;
  a->declare(da);
  b->declare(db);
  *port(da, "ki") = 1;
  *port(db, "ki") = 1;
  a->init();
  b->init();
  *port(da, "goal") = 1;
  for (int k = 0; k < 10; ++k) {
    a->step(k * 0.01, 0.01);
    b->step(k * 0.01, 0.01);
  }
  EXPECT_GT(*port(da, "torque"), 1.0);
  EXPECT_EQ(*port(db, "torque"), 0.0);
}

TEST(ControlRegistry, PluginLoadsAndItsClassesInstantiate) {
  ControllerRegistry r;
  const std::vector<std::string> names = r.loadPlugin(CHITIN_TEST_CONTROLLER_PLUGIN);
  EXPECT_EQ(names, (std::vector<std::string>{"TestScaleAndCount", "TestConstant"}));
  ASSERT_TRUE(r.find("TestScaleAndCount"));
  EXPECT_EQ(r.find("TestScaleAndCount")->origin, CHITIN_TEST_CONTROLLER_PLUGIN);
  EXPECT_FALSE(ControllerRegistry::global().find("TestScaleAndCount")) << "plugin classes go to the loading registry";

  auto c = r.create("TestScaleAndCount");
  Declarations d;
  c->declare(d);
  EXPECT_EQ(*port(d, "gain"), 2.0);  // the default
  c->init();
  *port(d, "in") = 1.5;
  c->step(0, 0.001);
  EXPECT_EQ(*port(d, "out"), 3.0);
  c->step(0.001, 0.001);
  EXPECT_EQ(*port(d, "out"), 4.0);
  std::stringstream state;
  c->saveState(state);
  auto copy = r.create("TestScaleAndCount");
  Declarations dc;
  copy->declare(dc);
  copy->loadState(state);
  *port(dc, "in") = 1.5;
  copy->step(0.002, 0.001);
  EXPECT_EQ(*port(dc, "out"), 5.0);

  // Loading again is a no-op; another registry gets the same classes.
  EXPECT_EQ(r.loadPlugin(CHITIN_TEST_CONTROLLER_PLUGIN), names);
  ControllerRegistry other;
  EXPECT_EQ(other.loadPlugin(CHITIN_TEST_CONTROLLER_PLUGIN), names);
  EXPECT_TRUE(other.find("TestConstant"));
}

TEST(ControlRegistry, MissingPluginNamesTheFileAndDlerror) {
  ControllerRegistry r;
  try {
    r.loadPlugin("/nonexistent/libmyctrl.so");
    FAIL() << "expected PluginError";
  } catch (const PluginError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("'/nonexistent/libmyctrl.so'"), std::string::npos) << message;
    EXPECT_NE(message.find("No such file"), std::string::npos) << message;  // from dlerror()
  }
}

TEST(ControlRegistry, RegistrationScopeCollectsForAnotherRegistry) {
  // The JIT route: run a module's static initialisers inside a scope, then commit.
  ControllerRegistry jit;
  {
    RegistrationScope scope;
    EXPECT_TRUE(registerControllerClass(
        "JitEcho", +[]() -> std::unique_ptr<Controller> { return std::make_unique<StaticEcho>(); }, "JitEcho"));
    EXPECT_FALSE(registerControllerClass(
        "JitEcho", +[]() -> std::unique_ptr<Controller> { return nullptr; }, "dup"));
    ASSERT_EQ(scope.entries().size(), 1u);
    scope.commit(jit, "jit:echo.cpp");
  }
  ASSERT_TRUE(jit.find("JitEcho"));
  EXPECT_EQ(jit.find("JitEcho")->origin, "jit:echo.cpp");
  EXPECT_FALSE(ControllerRegistry::global().find("JitEcho"));
  EXPECT_TRUE(jit.create("JitEcho"));
}

TEST(ControlRegistry, RegistrationRecordsTheNameableCppType) {
  ControllerRegistry r;
  {
    RegistrationScope scope;
    EXPECT_TRUE(registerControllerClassOfType(
        "Named", +[]() -> std::unique_ptr<Controller> { return std::make_unique<user_space::NamedEcho>(); }, "",
        typeid(user_space::NamedEcho).name()));
    // A class in an unnamed namespace cannot be named by generated code.
    EXPECT_TRUE(registerControllerClassOfType(
        "Unnamed", +[]() -> std::unique_ptr<Controller> { return std::make_unique<StaticEcho>(); }, "",
        typeid(StaticEcho).name()));
    EXPECT_TRUE(registerControllerClass(
        "Untyped", +[]() -> std::unique_ptr<Controller> { return std::make_unique<StaticEcho>(); }, ""));
    scope.commit(r, "test");
  }
  EXPECT_EQ(r.find("Named")->cpp_type, "user_space::NamedEcho");
  EXPECT_EQ(r.find("Unnamed")->cpp_type, "");
  EXPECT_EQ(r.find("Untyped")->cpp_type, "");
  // The standard library says how a generated tick calls it without the vtable.
  const ControllerClass* pd = ControllerRegistry::global().find("SimplePD");
  ASSERT_TRUE(pd);
  EXPECT_EQ(pd->step_entry, "chitin_stdlib_step_SimplePD");
  EXPECT_EQ(pd->cpp_type, "chitin::stdlib::SimplePD");
}

TEST(ControlRegistry, DuplicatePortNamesAreRejected) {
  class Bad : public Controller {
   public:
    void declare(Declarations& d) override {
      d.parameter("x", a_, 1);
      d.input("x", b_);
    }
    void step(double, double) override {}
    double a_ = 0, b_ = 0;
  };
  Bad bad;
  Declarations d;
  EXPECT_THROW(bad.declare(d), std::invalid_argument);
}

}  // namespace
}  // namespace chitin::control
