// A controller source that does not compile (model/source_error.chitin).
#include "chitin/controller.h"

class Broken : public chitin::Controller {
 public:
  void declare(chitin::Declarations& d) override { d.output("out", out_); }
  void step(double, double) override { out_ = undeclared_gain * 2; }

 private:
  double out_ = 0;
};

CHITIN_REGISTER_CONTROLLER(Broken, "Broken")
