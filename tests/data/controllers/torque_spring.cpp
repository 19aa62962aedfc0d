// A `source =` controller with parameters in units (tests/diagnostics): a
// torsion spring, torque = -stiffness (angle - rest). Its parameters' units
// are checked like a standard-library class's, in the file and through --set.
#include "chitin/controller.h"

namespace user {

class TorqueSpring : public chitin::Controller {
 public:
  void declare(chitin::Declarations& d) override {
    d.parameter("stiffness", stiffness_, 1.0, "N m/rad", "torque per radian away from rest");
    d.parameter("rest", rest_, 0.0, "rad", "angle of no torque");
    d.input("angle", angle_, "rad");
    d.output("torque", torque_, "N m");
  }
  void step(double, double) override { torque_ = -stiffness_ * (angle_ - rest_); }

 private:
  double stiffness_ = 0, rest_ = 0, angle_ = 0, torque_ = 0;
};

}  // namespace user

CHITIN_REGISTER_CONTROLLER(user::TorqueSpring, "TorqueSpring")
