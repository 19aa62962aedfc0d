#include "chitin/time_steps.h"

#include <algorithm>
#include <cmath>

namespace chitin {

StepCount countSteps(double duration, double timestep, std::int64_t limit) {
  StepCount out;
  if (!(timestep > 0) || !std::isfinite(timestep) || !(duration >= 0)) return out;  // NaN fails every comparison
  out.ratio = duration / timestep;
  // Compared as doubles before any conversion: +inf and anything past the
  // limit stay out of the integer range.
  if (!(out.ratio < static_cast<double>(limit) + 0.5)) {
    out.status = StepCount::Status::TooMany;
    return out;
  }
  const double n = std::round(out.ratio);
  out.steps = static_cast<std::int64_t>(n);
  out.whole = std::fabs(out.ratio - n) <= 1e-9 * std::max(1.0, n);
  out.status = StepCount::Status::Ok;
  return out;
}

}  // namespace chitin
