#include "chitin/controller.h"

namespace user {

class Broken : public chitin::Controller {
 public:
  void declare(chitin::Declarations& d) override { d.output("out", out_); }
  void step(double, double) override { out_ = undeclared_gain * 2; }

 private:
  double out_ = 0;
};

}  // namespace user

CHITIN_REGISTER_CONTROLLER(user::Broken, "Broken")
