// SimplePD: the seed paper's proportional-derivative joint controller.
//
//   torque = kp (goal - angle) - kd rate
//
//   rate = velocity                                 if the optional input `velocity` is wired
//   rate = (angle_n - angle_{n-1}) / period         otherwise (backward difference of
//                                                   successive inputs; 0 at the first invocation)
//
// With a sampled, delayed or noisy angle channel the difference sees the
// channel's output: a held sample gives rate 0, then a jump when the next
// sample arrives; noise of amplitude a adds up to 2 a / period. Wire
// `velocity` (e.g. to Joint_Velocity, through its own channel) for a cleaner rate.
//
// Parameters: kp [N m/rad] = 1, kd [N m s/rad] = 0.1.
// Inputs: angle [rad], goal [rad], velocity [rad/s] (optional). Output: torque [N m].
// State saved by saveState: the previous angle (and whether there is one).
#pragma once

#include "chitin/controller.h"

namespace chitin::stdlib {

class SimplePD : public Controller {
 public:
  void declare(Declarations& d) override;
  void init() override;
  void step(double t, double period) override;
  void saveState(std::ostream& out) const override;
  void loadState(std::istream& in) override;

 private:
  double kp_ = 1, kd_ = 0.1;
  double angle_ = 0, goal_ = 0, velocity_ = 0;
  bool has_velocity_ = false;
  double torque_ = 0;
  double previous_angle_ = 0;
  bool has_previous_ = false;
};

}  // namespace chitin::stdlib
