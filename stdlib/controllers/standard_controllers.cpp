// The standard-library controller classes, registered explicitly (not by
// static initialisers, which a static archive would drop): ControllerRegistry::global()
// calls registerStandardControllers.
#include "chitin/control/registry.h"
#include "ctrnn.h"
#include "hopf_cpg.h"
#include "matsuoka.h"
#include "pid.h"
#include "simple_pd.h"
#include "sine_generator.h"
#include "stance_swing_reflex.h"
#include "tripod_gait.h"

namespace chitin::control {

void registerStandardControllers(ControllerRegistry& registry) {
  registry.add({"SimplePD", [] { return std::unique_ptr<Controller>(new stdlib::SimplePD()); }, "stdlib",
                "tau = kp (goal - angle) - kd d(angle)/dt"});
  registry.add({"PID", [] { return std::unique_ptr<Controller>(new stdlib::PID()); }, "stdlib",
                "PID with output limit and clamping anti-windup"});
  registry.add({"SineGenerator", [] { return std::unique_ptr<Controller>(new stdlib::SineGenerator()); }, "stdlib",
                "y = offset + amplitude sin(2 pi frequency t + phase)"});
  registry.add({"TrajectoryPlayer", [] { return std::unique_ptr<Controller>(new stdlib::TrajectoryPlayer()); },
                "stdlib", "CSV trajectory (time, values) played back with linear interpolation"});
  registry.add({"HopfCPG", [] { return std::unique_ptr<Controller>(new stdlib::HopfCPG()); }, "stdlib",
                "six coupled Hopf oscillators; tripod, tetrapod and wave phase biases"});
  registry.add({"CTRNN", [] { return std::unique_ptr<Controller>(new stdlib::CTRNN()); }, "stdlib",
                "Beer's continuous-time recurrent neural network, up to 16 neurons"});
  registry.add({"Matsuoka", [] { return std::unique_ptr<Controller>(new stdlib::Matsuoka()); }, "stdlib",
                "two mutually inhibiting neurons with adaptation; y = y1 - y2"});
  registry.add({"TripodGait", [] { return std::unique_ptr<Controller>(new stdlib::TripodGait()); }, "stdlib",
                "gait phase to coxa/femur/tibia goal angles for two alternating tripods"});
  registry.add({"StanceSwingReflex", [] { return std::unique_ptr<Controller>(new stdlib::StanceSwingReflex()); },
                "stdlib", "per-leg stance/swing reflexes on contact and coxa angle, Cruse rules 1-3"});
}

}  // namespace chitin::control
