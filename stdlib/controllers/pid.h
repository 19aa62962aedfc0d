// PID: proportional-integral-derivative controller with output saturation and
// anti-windup by conditional integration (clamping). Port names match SimplePD
// so a stub can switch `class` between the two.
//
// At each invocation n (period T):
//   e_n   = goal - angle
//   D_n   = -kd velocity                           if `velocity` is wired
//         = -kd (angle_n - angle_{n-1}) / T        otherwise (0 at the first invocation);
//                                                  derivative on the measurement: no kick on goal steps
//   I'    = I_{n-1} + e_n T                        (candidate integral, rectangle rule)
//   u'    = kp e_n + ki I' + D_n
//   clamping: with limit > 0, if |u'| > limit and e_n has the sign of u'
//             (integrating would push further into saturation), I_n = I_{n-1};
//             otherwise I_n = I'
//   torque = sat(kp e_n + ki I_n + D_n, limit)     sat(u, L) = min(max(u, -L), L); limit <= 0: none
//
// Parameters: kp [N m/rad] = 1, ki [N m/(rad s)] = 0, kd [N m s/rad] = 0, limit [N m] = 0 (none).
// Inputs: angle [rad], goal [rad], velocity [rad/s] (optional). Output: torque [N m].
// State saved by saveState: the integral and the previous angle.
#pragma once

#include "chitin/controller.h"

namespace chitin::stdlib {

class PID : public Controller {
 public:
  void declare(Declarations& d) override;
  void init() override;
  void step(double t, double period) override;
  void saveState(std::ostream& out) const override;
  void loadState(std::istream& in) override;

 private:
  double kp_ = 1, ki_ = 0, kd_ = 0, limit_ = 0;
  double angle_ = 0, goal_ = 0, velocity_ = 0;
  bool has_velocity_ = false;
  double torque_ = 0;
  double integral_ = 0;
  double previous_angle_ = 0;
  bool has_previous_ = false;
};

}  // namespace chitin::stdlib
