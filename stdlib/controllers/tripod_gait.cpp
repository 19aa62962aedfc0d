#include "tripod_gait.h"

#include "gait_patterns.h"

#include <cmath>
#include <istream>
#include <limits>
#include <ostream>
#include <stdexcept>
#include <string>

namespace chitin::stdlib {

namespace {
constexpr double kPi = 3.14159265358979323846;

double wrap01(double p) {
  p -= std::floor(p);
  return p >= 1 ? 0 : p;
}
}  // namespace

const char* const TripodGait::kLegNames[kLegs] = {"L1", "R1", "L2", "R2", "L3", "R3"};

void TripodGait::declareShape(ShapeDeclarations& s) {
  s.count("legs", legs_, kLegs, 2, kMaxLegs, "number of legs (even)");
  s.choice("pattern", pattern_, gaitPatternNames(), "named gait pattern (default tripod for six legs)");
  s.list("phases", phases_, "cycle", "lag of every leg, in cycles (instead of a pattern)");
}

void TripodGait::declare(Declarations& d) {
  if (legs_ % 2 != 0) throw ShapeError("legs", "TripodGait: legs must be even (left and right legs), got " +
                                                   std::to_string(legs_));
  std::vector<double> lags = shapeLags("TripodGait", legs_, pattern_, phases_);
  if (lags.empty() && legs_ != kLegs)
    throw ShapeError("legs", "TripodGait with legs = " + std::to_string(legs_) + " needs a pattern or phases");
  if (lags.empty()) lags = findGaitPattern("tripod")->lags;
  for (int leg = 0; leg < legs_; ++leg) {
    const double lag = lags[static_cast<std::size_t>(leg)];
    advance_[leg] = lag == 0 ? 0.0 : 1 - lag;
  }
  d.parameter("period", period_, 1.0, "s", "duration of one gait cycle");
  d.parameter("stride", stride_, 0.4, "rad", "coxa excursion, peak to peak");
  d.parameter("lift", lift_, 0.3, "rad", "femur excursion at mid-swing");
  d.parameter("duty", duty_, 0.5, "1", "fraction of the cycle in stance");
  d.parameter("coxa_offset", coxa_offset_, 0.0, "rad", "coxa angle at mid-stroke");
  d.parameter("femur_offset", femur_offset_, 0.0, "rad", "femur angle in stance");
  d.parameter("tibia_offset", tibia_offset_, 0.0, "rad", "tibia angle in stance");
  d.parameter("tibia_lift", tibia_lift_, 0.0, "rad", "tibia excursion at mid-swing");
  d.parameter("left_sign", left_sign_, 1.0, "1", "sign of protraction on the left coxa joints");
  d.parameter("right_sign", right_sign_, 1.0, "1", "sign of protraction on the right coxa joints");
  d.optionalInput("phase_in", phase_in_, phase_in_connected_, "rad", "external gait phase (replaces the clock)");
  for (int leg = 0; leg < legs_; ++leg) {
    const std::string name = legName(leg);
    d.output(name + "_coxa", coxa_[leg], "rad", "coxa goal angle of leg " + name);
    d.output(name + "_femur", femur_[leg], "rad", "femur goal angle of leg " + name);
    d.output(name + "_tibia", tibia_[leg], "rad", "tibia goal angle of leg " + name);
    d.output(name + "_swing", swing_[leg], "1", "1 while leg " + name + " swings, 0 in stance");
  }
  d.output("phase", phase_out_, "rad", "gait phase of leg L1, [0, 2 pi)");
}

void TripodGait::init() {
  if (!(period_ > 0)) throw std::invalid_argument("TripodGait: period must be > 0");
  if (!(duty_ > 0 && duty_ < 1)) throw std::invalid_argument("TripodGait: duty must be between 0 and 1 (exclusive)");
  p_ = 0;
  writeOutputs(p_);
}

void TripodGait::writeOutputs(double p) {
  // Guard against parameters changed to nonsense while running (no throw in step()).
  const double duty = duty_ > 0.01 ? (duty_ < 0.99 ? duty_ : 0.99) : 0.01;
  const double swing_part = 1 - duty;
  for (int leg = 0; leg < legs_; ++leg) {
    const double pl = wrap01(p + advance_[leg]);
    const double side = leg % 2 == 0 ? left_sign_ : right_sign_;
    if (pl < swing_part) {
      const double s = pl / swing_part;
      const double bump = std::sin(kPi * s);
      coxa_[leg] = coxa_offset_ - side * 0.5 * stride_ * std::cos(kPi * s);
      femur_[leg] = femur_offset_ + lift_ * bump;
      tibia_[leg] = tibia_offset_ + tibia_lift_ * bump;
      swing_[leg] = 1;
    } else {
      const double s = (pl - swing_part) / duty;
      coxa_[leg] = coxa_offset_ + side * stride_ * (0.5 - s);
      femur_[leg] = femur_offset_;
      tibia_[leg] = tibia_offset_;
      swing_[leg] = 0;
    }
  }
  phase_out_ = 2 * kPi * p;
}

void TripodGait::step(double /*t*/, double period) {
  if (phase_in_connected_) p_ = wrap01(phase_in_ / (2 * kPi));
  writeOutputs(p_);
  if (period_ > 0) p_ = wrap01(p_ + period / period_);
}

void TripodGait::saveState(std::ostream& out) const {
  out.precision(std::numeric_limits<double>::max_digits10);
  out << "TripodGait 1 " << p_ << '\n';
}

void TripodGait::loadState(std::istream& in) {
  std::string tag;
  int version = 0;
  double p = 0;
  if (!(in >> tag >> version >> p) || tag != "TripodGait" || version != 1 || !(p >= 0 && p < 1))
    throw std::runtime_error("TripodGait: unreadable saved state");
  p_ = p;
}

}  // namespace chitin::stdlib
