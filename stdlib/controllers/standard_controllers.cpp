// The standard-library controller classes, registered explicitly (not by
// static initialisers, which a static archive would drop): ControllerRegistry::global()
// calls registerStandardControllers.
#include "chitin/control/registry.h"
#include "pid.h"
#include "simple_pd.h"

namespace chitin::control {

void registerStandardControllers(ControllerRegistry& registry) {
  registry.add({"SimplePD", [] { return std::unique_ptr<Controller>(new stdlib::SimplePD()); }, "stdlib",
                "tau = kp (goal - angle) - kd d(angle)/dt"});
  registry.add({"PID", [] { return std::unique_ptr<Controller>(new stdlib::PID()); }, "stdlib",
                "PID with output limit and clamping anti-windup"});
}

}  // namespace chitin::control
