#include "simple_pd.h"

#include <istream>
#include <limits>
#include <ostream>

namespace chitin::stdlib {

void SimplePD::declare(Declarations& d) {
  d.parameter("kp", kp_, 1.0, "N m/rad", "proportional gain");
  d.parameter("kd", kd_, 0.1, "N m s/rad", "derivative gain");
  d.input("angle", angle_, "rad", "measured joint angle");
  d.input("goal", goal_, "rad", "goal angle");
  d.optionalInput("velocity", velocity_, has_velocity_, "rad/s", "measured joint velocity; if unwired, estimated");
  d.output("torque", torque_, "N m", "joint torque command");
}

void SimplePD::init() {
  has_previous_ = false;
  previous_angle_ = 0;
  torque_ = 0;
}

void SimplePD::step(double /*t*/, double period) {
  double rate = 0;
  if (has_velocity_)
    rate = velocity_;
  else if (has_previous_ && period > 0)
    rate = (angle_ - previous_angle_) / period;
  previous_angle_ = angle_;
  has_previous_ = true;
  torque_ = kp_ * (goal_ - angle_) - kd_ * rate;
}

void SimplePD::saveState(std::ostream& out) const {
  out.precision(std::numeric_limits<double>::max_digits10);
  out << "SimplePD 1 " << (has_previous_ ? 1 : 0) << ' ' << previous_angle_ << '\n';
}

void SimplePD::loadState(std::istream& in) {
  std::string tag;
  int version = 0, has = 0;
  double previous = 0;
  if (!(in >> tag >> version >> has >> previous) || tag != "SimplePD" || version != 1)
    throw std::runtime_error("SimplePD: unreadable saved state");
  has_previous_ = has != 0;
  previous_angle_ = previous;
}

}  // namespace chitin::stdlib
