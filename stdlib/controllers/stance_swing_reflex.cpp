#include "stance_swing_reflex.h"

#include "gait_patterns.h"

#include <algorithm>
#include <istream>
#include <limits>
#include <ostream>
#include <stdexcept>
#include <string>

namespace chitin::stdlib {

namespace {
constexpr double kLongAgo = 1e9;  // "time since touch-down" before any touch-down, s
}

// Index = 2 * segment + side (segment 0 front; side 0 left, 1 right).
int StanceSwingReflex::anterior(int leg) { return leg >= 2 ? leg - 2 : -1; }
int StanceSwingReflex::posterior(int leg) const { return leg < legs_ - 2 ? leg + 2 : -1; }

void StanceSwingReflex::declareShape(ShapeDeclarations& s) {
  s.count("legs", legs_, kLegs, 2, kMaxLegs, "number of legs (even)");
}

void StanceSwingReflex::declare(Declarations& d) {
  if (legs_ % 2 != 0)
    throw ShapeError("legs", "StanceSwingReflex: legs must be even (left and right legs), got " + std::to_string(legs_));
  d.parameter("aep", aep_, 0.2, "rad", "anterior extreme position (protraction coordinate)");
  d.parameter("pep", pep_, -0.2, "rad", "posterior extreme position: stance ends here");
  d.parameter("stance_speed", stance_speed_, 0.5, "rad/s", "retraction speed of the coxa goal in stance");
  d.parameter("swing_speed", swing_speed_, 3.0, "rad/s", "protraction speed of the coxa goal in swing");
  d.parameter("lift", lift_, 0.3, "rad", "femur goal offset while the foot is raised");
  d.parameter("femur_offset", femur_offset_, 0.0, "rad", "femur goal in stance");
  d.parameter("tibia_offset", tibia_offset_, 0.0, "rad", "tibia goal in stance");
  d.parameter("tibia_lift", tibia_lift_, 0.0, "rad", "tibia goal offset while the foot is raised");
  d.parameter("lower_margin", lower_margin_, 0.05, "rad", "the foot is lowered from aep - lower_margin on");
  d.parameter("contact_threshold", contact_threshold_, 0.5, "1", "contact input above this: foot on the ground");
  d.parameter("min_swing", min_swing_, 0.05, "s", "contact is ignored for this long after lift-off");
  d.parameter("min_coxa", min_coxa_, -0.5, "rad", "lowest coxa goal in stance (protraction coordinate)");
  d.parameter("left_sign", left_sign_, 1.0, "1", "sign of protraction on the left coxa joints");
  d.parameter("right_sign", right_sign_, 1.0, "1", "sign of protraction on the right coxa joints");
  d.parameter("coordination", coordination_, 0.0, "1", "1: apply Cruse's rules 1-3 between neighbours");
  d.parameter("rule1", rule1_, 1.0, "1", "rule 1 on (1) or off (0): swing inhibits the posterior lift-off");
  d.parameter("rule2_shift", rule2_shift_, 0.1, "rad", "rule 2: PEP shift of the anterior leg after a touch-down");
  d.parameter("rule2_duration", rule2_duration_, 0.1, "s", "rule 2: how long the shift lasts");
  d.parameter("rule3_gain", rule3_gain_, 0.1, "rad", "rule 3: PEP shift at the end of the posterior stance");
  for (int leg = 0; leg < legs_; ++leg) {
    const std::string n = legName(leg);
    d.input(n + "_contact", contact_[leg], "1", "foot contact of leg " + n + " (flag or force)");
    d.input(n + "_angle", angle_[leg], "rad", "measured coxa angle of leg " + n);
  }
  for (int leg = 0; leg < legs_; ++leg) {
    const std::string n = legName(leg);
    d.output(n + "_coxa", coxa_[leg], "rad", "coxa goal angle of leg " + n);
    d.output(n + "_femur", femur_[leg], "rad", "femur goal angle of leg " + n);
    d.output(n + "_tibia", tibia_[leg], "rad", "tibia goal angle of leg " + n);
    d.output(n + "_swing", swing_out_[leg], "1", "1 while leg " + n + " swings");
    d.output(n + "_pep", pep_out_[leg], "rad", "effective PEP of leg " + n + " (protraction coordinate)");
  }
}

void StanceSwingReflex::init() {
  if (!(aep_ > pep_)) throw std::invalid_argument("StanceSwingReflex: aep must be greater than pep");
  started_ = false;
  swing_.fill(false);
  swing_time_.fill(0);
  since_touchdown_.fill(kLongAgo);
  goal_.fill(0);
  for (int leg = 0; leg < legs_; ++leg) {
    coxa_[leg] = femur_[leg] = tibia_[leg] = swing_out_[leg] = 0;
    pep_out_[leg] = pep_;
  }
}

void StanceSwingReflex::step(double /*t*/, double period) {
  std::array<double, kMaxLegs> q;
  for (int leg = 0; leg < legs_; ++leg) q[leg] = side(leg) * angle_[leg];
  if (!started_) {
    for (int leg = 0; leg < legs_; ++leg) goal_[leg] = q[leg];
    started_ = true;
  }
  const bool coordinate = coordination_ != 0;
  const std::array<bool, kMaxLegs> was_swing = swing_;
  const double range = aep_ - pep_;

  for (int leg = 0; leg < legs_; ++leg) {
    double pep_eff = pep_;
    const int post = posterior(leg), ant = anterior(leg);
    if (coordinate && post >= 0) {
      if (since_touchdown_[post] < rule2_duration_) pep_eff += rule2_shift_;  // rule 2
      if (!was_swing[post] && range > 0) {                                  // rule 3
        const double progress = std::clamp((aep_ - q[post]) / range, 0.0, 1.0);
        pep_eff += rule3_gain_ * progress;
      }
    }
    pep_out_[leg] = pep_eff;
    if (!was_swing[leg]) {
      // Rule 1 looks at the anterior leg after its own transition in this
      // invocation (legs go front to back), so neighbours never lift off together.
      const bool inhibited = coordinate && rule1_ != 0 && ant >= 0 && swing_[ant];
      if (q[leg] <= pep_eff && !inhibited) {
        swing_[leg] = true;
        swing_time_[leg] = 0;
        goal_[leg] = q[leg];
      }
    } else if (swing_time_[leg] >= min_swing_ && contact_[leg] > contact_threshold_) {
      swing_[leg] = false;
      since_touchdown_[leg] = 0;
      goal_[leg] = q[leg];
    }
  }

  for (int leg = 0; leg < legs_; ++leg) {
    const double s = side(leg);
    if (swing_[leg]) {
      const bool raised = q[leg] < aep_ - lower_margin_;
      coxa_[leg] = s * goal_[leg];
      femur_[leg] = femur_offset_ + (raised ? lift_ : 0.0);
      tibia_[leg] = tibia_offset_ + (raised ? tibia_lift_ : 0.0);
      swing_out_[leg] = 1;
      goal_[leg] = std::min(aep_, goal_[leg] + swing_speed_ * period);
      swing_time_[leg] += period;
    } else {
      coxa_[leg] = s * goal_[leg];
      femur_[leg] = femur_offset_;
      tibia_[leg] = tibia_offset_;
      swing_out_[leg] = 0;
      goal_[leg] = std::max(min_coxa_, goal_[leg] - stance_speed_ * period);
    }
    since_touchdown_[leg] = std::min(kLongAgo, since_touchdown_[leg] + period);
  }
}

void StanceSwingReflex::saveState(std::ostream& out) const {
  out.precision(std::numeric_limits<double>::max_digits10);
  out << "StanceSwingReflex 1 " << (started_ ? 1 : 0);
  for (int leg = 0; leg < legs_; ++leg)
    out << ' ' << (swing_[leg] ? 1 : 0) << ' ' << swing_time_[leg] << ' ' << since_touchdown_[leg] << ' '
        << goal_[leg];
  out << '\n';
}

void StanceSwingReflex::loadState(std::istream& in) {
  std::string tag;
  int version = 0, started = 0;
  if (!(in >> tag >> version >> started) || tag != "StanceSwingReflex" || version != 1)
    throw std::runtime_error("StanceSwingReflex: unreadable saved state");
  std::array<bool, kMaxLegs> swing{};
  std::array<double, kMaxLegs> swing_time{}, since{}, goal{};
  for (int leg = 0; leg < legs_; ++leg) {
    int s = 0;
    if (!(in >> s >> swing_time[leg] >> since[leg] >> goal[leg]))
      throw std::runtime_error("StanceSwingReflex: saved state is truncated");
    swing[leg] = s != 0;
  }
  started_ = started != 0;
  swing_ = swing;
  swing_time_ = swing_time;
  since_touchdown_ = since;
  goal_ = goal;
}

}  // namespace chitin::stdlib
