// Converting a time to a whole number of time steps: the one place where a
// duration in seconds becomes a tick count (run length, LOG intervals, channel
// sample periods and delays, controller periods). The ratio is checked before
// it is rounded, so a huge or infinite time never wraps into a small count.
#pragma once

#include <cstdint>
#include <limits>

namespace chitin {

/// Largest step count of one run: 2^53, the largest whole number a double
/// counts without gaps (Data::time is a double), and far more than any run
/// takes (2^53 steps of 1 us are 285 years).
constexpr std::int64_t kMaxRunSteps = std::int64_t{1} << 53;
/// Past this many steps a run is probably a mistake (a time step typed too
/// small): the model compiler warns. 10^9 steps take hours even for a pendulum.
constexpr std::int64_t kManyRunSteps = 1000000000;
/// Largest tick count of a period (LOG interval, sample period, controller
/// period): the tick counters of the scheduler and the logs are int.
constexpr std::int64_t kMaxPeriodTicks = std::numeric_limits<int>::max();

/// duration / timestep as a whole number of steps.
struct StepCount {
  enum class Status {
    Ok,         // steps holds round(duration / timestep)
    BadInput,   // the time step is not > 0 and finite, or the duration is NaN or negative
    TooMany,    // more than the limit (an infinite duration too)
  };
  Status status = Status::BadInput;
  std::int64_t steps = 0;
  bool whole = false;  // duration / timestep within 1e-9 (relative) of steps
  double ratio = 0;    // duration / timestep before rounding
  bool ok() const { return status == Status::Ok; }
};

/// Rounds duration / timestep to the nearest whole number when it is at most
/// `limit` (0 <= limit <= 2^62); never overflows.
StepCount countSteps(double duration, double timestep, std::int64_t limit);

}  // namespace chitin
