// The standard-library controller classes, registered explicitly (not by
// static initialisers, which a static archive would drop): ControllerRegistry::global()
// calls registerStandardControllers.
//
// Each class also gets a step entry point, chitin_stdlib_step_<Class>: a
// plain C function that calls the class's step() by its qualified name, so
// a generated control tick calls it directly instead of through the vtable
// (ControllerClass::step_entry; compiler/codegen/emit_tick.cpp). They live in
// this file because it is always linked (global() calls it), and the host
// executable exports them to JIT-compiled code.
#include "chitin/control/registry.h"
#include "ctrnn.h"
#include "hopf_cpg.h"
#include "matsuoka.h"
#include "pid.h"
#include "simple_pd.h"
#include "sine_generator.h"
#include "stance_swing_reflex.h"
#include "tripod_gait.h"

// Generated ticks call these (declared by the generated code itself).
#define CHITIN_STDLIB_STEP_ENTRY(Class)                                                                    \
  extern "C" void chitin_stdlib_step_##Class(void* controller, double t, double period) {              \
    static_cast<chitin::stdlib::Class*>(static_cast<chitin::Controller*>(controller))->chitin::stdlib::Class::step( \
        t, period);                                                                                        \
  }
CHITIN_STDLIB_STEP_ENTRY(SimplePD)
CHITIN_STDLIB_STEP_ENTRY(PID)
CHITIN_STDLIB_STEP_ENTRY(SineGenerator)
CHITIN_STDLIB_STEP_ENTRY(TrajectoryPlayer)
CHITIN_STDLIB_STEP_ENTRY(HopfCPG)
CHITIN_STDLIB_STEP_ENTRY(CTRNN)
CHITIN_STDLIB_STEP_ENTRY(Matsuoka)
CHITIN_STDLIB_STEP_ENTRY(TripodGait)
CHITIN_STDLIB_STEP_ENTRY(StanceSwingReflex)
#undef CHITIN_STDLIB_STEP_ENTRY

namespace chitin::control {

void registerStandardControllers(ControllerRegistry& registry) {
  auto add = [&](const char* name, std::function<std::unique_ptr<Controller>()> create, const char* doc,
                 const char* cpp_type) {
    registry.add({name, std::move(create), "stdlib", doc, std::string("chitin_stdlib_step_") + name, cpp_type});
  };
  add("SimplePD", [] { return std::unique_ptr<Controller>(new stdlib::SimplePD()); },
      "tau = kp (goal - angle) - kd d(angle)/dt", "chitin::stdlib::SimplePD");
  add("PID", [] { return std::unique_ptr<Controller>(new stdlib::PID()); },
      "PID with output limit and clamping anti-windup", "chitin::stdlib::PID");
  add("SineGenerator", [] { return std::unique_ptr<Controller>(new stdlib::SineGenerator()); },
      "y = offset + amplitude sin(2 pi frequency t + phase)", "chitin::stdlib::SineGenerator");
  add("TrajectoryPlayer", [] { return std::unique_ptr<Controller>(new stdlib::TrajectoryPlayer()); },
      "CSV trajectory (time, values) played back with linear interpolation", "chitin::stdlib::TrajectoryPlayer");
  add("HopfCPG", [] { return std::unique_ptr<Controller>(new stdlib::HopfCPG()); },
      "six coupled Hopf oscillators; tripod, tetrapod and wave phase biases", "chitin::stdlib::HopfCPG");
  add("CTRNN", [] { return std::unique_ptr<Controller>(new stdlib::CTRNN()); },
      "Beer's continuous-time recurrent neural network, up to 16 neurons", "chitin::stdlib::CTRNN");
  add("Matsuoka", [] { return std::unique_ptr<Controller>(new stdlib::Matsuoka()); },
      "two mutually inhibiting neurons with adaptation; y = y1 - y2", "chitin::stdlib::Matsuoka");
  add("TripodGait", [] { return std::unique_ptr<Controller>(new stdlib::TripodGait()); },
      "gait phase to coxa/femur/tibia goal angles for two alternating tripods", "chitin::stdlib::TripodGait");
  add("StanceSwingReflex", [] { return std::unique_ptr<Controller>(new stdlib::StanceSwingReflex()); },
      "per-leg stance/swing reflexes on contact and coxa angle, Cruse rules 1-3", "chitin::stdlib::StanceSwingReflex");
}

}  // namespace chitin::control
