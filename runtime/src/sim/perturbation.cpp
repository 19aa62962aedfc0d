#include "chitin/sim/perturbation.h"

#include <algorithm>

namespace chitin::sim {

double pulseCoverage(const PerturbationSpec& pulse, double t, double h) {
  if (!(h > 0)) return 0;
  const double overlap = std::min(t + h, pulse.start + pulse.duration) - std::max(t, pulse.start);
  return std::clamp(overlap / h, 0.0, 1.0);
}

void applyPerturbations(const Model& /*model*/, Data& data, const std::vector<PerturbationSpec>& pulses, double h) {
  for (const PerturbationSpec& pulse : pulses) {
    const double coverage = pulseCoverage(pulse, data.time, h);
    if (coverage <= 0) continue;
    const Vec3 arm = data.body_pose_world[pulse.body].rotation * pulse.point;
    Vec6& wrench = data.body_applied_wrench[pulse.body];
    wrench.head<3>() += coverage * (pulse.torque + arm.cross(pulse.force));
    wrench.tail<3>() += coverage * pulse.force;
  }
}

}  // namespace chitin::sim
