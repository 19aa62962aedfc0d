// Phase 9: controllers. CONTROLLER stubs are checked by the front end (class,
// samplerate, channels wired to existing features) but the runtime has no
// controller layer yet, so they are listed as not simulated; the run says so
// once. Their OUTPUTVARs drive nothing: use ACTUATOR servos for now.
#include "model/context.h"

namespace chitin::model {

void compileControllers(Context& c) {
  for (const Object* o : c.controllers)
    c.out.not_simulated.push_back(o->describe() + " (class '" + c.text(*o, "class") +
                                  "': controllers come with the controller layer)");
  for (const Object* o : c.unsupported)
    c.out.not_simulated.push_back(o->describe() + (o->kind == "RECORD" ? " (recordings are not written yet)"
                                                                       : " (panels need the interactive viewer)"));
}

}  // namespace chitin::model
