#include "chitin/sim/perturbation.h"

#include <algorithm>

namespace chitin::sim {

double pulseCoverage(const PerturbationSpec& pulse, double t, double h) {
  if (!(h > 0)) return 0;
  const double overlap = std::min(t + h, pulse.start + pulse.duration) - std::max(t, pulse.start);
  // An edge within rounding of a tick boundary is on it: 0.1 s + 0.05 s ends
  // 2.8e-17 s after the tick boundary 600 x 0.25 ms, which must not make the
  // next tick a covered one (Perturb_Active reads coverage > 0).
  const double rounding = kPulseEdgeTolerance * h;
  if (overlap <= rounding) return 0;
  if (overlap >= h - rounding) return 1;
  return overlap / h;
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
