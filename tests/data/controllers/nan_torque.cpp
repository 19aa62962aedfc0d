// A `source =` controller that goes wrong (tests/diagnostics): its output is
// 0 until t >= `after`, then NaN, as a division by zero in a user's controller
// would make it. The run must name this controller and output, not the joint.
#include <limits>

#include "chitin/controller.h"

namespace user {

class NanTorque : public chitin::Controller {
 public:
  void declare(chitin::Declarations& d) override {
    d.parameter("after", after_, 0.0, "s", "time from which the output is NaN");
    d.output("torque", torque_, "N m");
  }
  void step(double t, double) override { torque_ = t >= after_ ? std::numeric_limits<double>::quiet_NaN() : 0.0; }

 private:
  double after_ = 0, torque_ = 0;
};

}  // namespace user

CHITIN_REGISTER_CONTROLLER(user::NanTorque, "NanTorque")
