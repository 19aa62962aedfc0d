// A controller source that does not compile (model/source_error.chitin): a
// misspelt declaration.
#include "chitin/controller.h"

struct Echo : chitin::Controller {
  double in = 0;
  void declare(chitin::Declarations& d) override { d.inputt("in", in); }
  void step(double, double) override {}
};

CHITIN_REGISTER_CONTROLLER(Echo, "Echo")
