// The signal-generator, CPG, network, gait and reflex classes are in the
// standard registry; every one declares unique, documented ports and runs
// from its defaults.
#include <cmath>

#include <gtest/gtest.h>

#include "chitin/control/registry.h"

namespace chitin::control {
namespace {

const char* const kClasses[] = {"SineGenerator", "TrajectoryPlayer", "HopfCPG",          "CTRNN",
                                "Matsuoka",      "TripodGait",       "StanceSwingReflex"};

TEST(StdlibRegistry, ClassesAreRegisteredAndRunFromDefaults) {
  ControllerRegistry r;
  registerStandardControllers(r);
  for (const char* name : kClasses) {
    SCOPED_TRACE(name);
    const ControllerClass* c = r.find(name);
    ASSERT_NE(c, nullptr);
    EXPECT_EQ(c->origin, "stdlib");
    std::unique_ptr<Controller> instance = r.create(name);
    Declarations d;
    instance->declare(d);  // throws on a duplicate port name
    ASSERT_FALSE(d.ports().empty());
    for (const PortDeclaration& p : d.ports()) {
      EXPECT_FALSE(p.unit.empty()) << p.name;
      EXPECT_FALSE(p.doc.empty()) << p.name;
    }
    if (std::string(name) == "TrajectoryPlayer") {
      EXPECT_THROW(instance->init(), std::runtime_error);  // needs a file
      continue;
    }
    instance->init();
    for (int k = 0; k < 10; ++k) instance->step(k * 1e-3, 1e-3);
    for (const PortDeclaration& p : d.ports()) EXPECT_TRUE(std::isfinite(*p.value)) << p.name;
  }
  EXPECT_NE(ControllerRegistry::global().find("HopfCPG"), nullptr);
}

}  // namespace
}  // namespace chitin::control
