#include "pid.h"

#include <istream>
#include <limits>
#include <ostream>

namespace chitin::stdlib {

void PID::declare(Declarations& d) {
  d.parameter("kp", kp_, 1.0, "N m/rad", "proportional gain");
  d.parameter("ki", ki_, 0.0, "N m/(rad s)", "integral gain");
  d.parameter("kd", kd_, 0.0, "N m s/rad", "derivative gain (on the measurement)");
  d.parameter("limit", limit_, 0.0, "N m", "output saturation |torque| <= limit; <= 0: none");
  d.input("angle", angle_, "rad", "measured value");
  d.input("goal", goal_, "rad", "set-point");
  d.optionalInput("velocity", velocity_, has_velocity_, "rad/s", "measured rate; if unwired, estimated");
  d.output("torque", torque_, "N m", "command");
}

void PID::init() {
  integral_ = 0;
  previous_angle_ = 0;
  has_previous_ = false;
  torque_ = 0;
}

void PID::step(double /*t*/, double period) {
  const double e = goal_ - angle_;
  double rate = 0;
  if (has_velocity_)
    rate = velocity_;
  else if (has_previous_ && period > 0)
    rate = (angle_ - previous_angle_) / period;
  previous_angle_ = angle_;
  has_previous_ = true;
  const double derivative = -kd_ * rate;
  const double candidate = integral_ + e * period;
  const double u_candidate = kp_ * e + ki_ * candidate + derivative;
  const bool saturating = limit_ > 0 && (u_candidate > limit_ || u_candidate < -limit_);
  const bool winding_up = saturating && ((u_candidate > 0 && e > 0) || (u_candidate < 0 && e < 0));
  if (!winding_up) integral_ = candidate;
  double u = kp_ * e + ki_ * integral_ + derivative;
  if (limit_ > 0) u = u > limit_ ? limit_ : (u < -limit_ ? -limit_ : u);
  torque_ = u;
}

void PID::saveState(std::ostream& out) const {
  out.precision(std::numeric_limits<double>::max_digits10);
  out << "PID 1 " << integral_ << ' ' << (has_previous_ ? 1 : 0) << ' ' << previous_angle_ << '\n';
}

void PID::loadState(std::istream& in) {
  std::string tag;
  int version = 0, has = 0;
  double integral = 0, previous = 0;
  if (!(in >> tag >> version >> integral >> has >> previous) || tag != "PID" || version != 1)
    throw std::runtime_error("PID: unreadable saved state");
  integral_ = integral;
  has_previous_ = has != 0;
  previous_angle_ = previous;
}

}  // namespace chitin::stdlib
