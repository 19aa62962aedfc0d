// Matsuoka: the two-neuron oscillator of Matsuoka (1985): two mutually
// inhibiting neurons with self-adaptation (fatigue).
//
//   tau_r dx_1/dt = -x_1 - beta v_1 - a y_2 + s + f
//   tau_r dx_2/dt = -x_2 - beta v_2 - a y_1 + s - f
//   tau_a dv_i/dt = -v_i + y_i
//   y_i = max(0, x_i),   output y = y_1 - y_2
//
// x_i membrane state, v_i adaptation state, s the tonic input, a the mutual
// inhibition weight, beta the adaptation gain, f the optional input
// `feedback` (0 while unwired; pushes neuron 1 up and neuron 2 down, as for
// sensory entrainment). The pair oscillates for 1 + tau_r/tau_a < a < 1 + beta
// (roughly); Matsuoka (2011) approximates the angular frequency by
//   omega ~ (1/tau_a) sqrt(((tau_r + tau_a) beta - tau_r a) / (tau_r a)),
// i.e. 0.76 s for the defaults. Scaling both time constants scales the period;
// the amplitude is proportional to s.
//
// Integration: outputs at t are the state at t; the state is then advanced by
// `period` in ceil(period / max_dt) RK4 substeps with the inputs held.
// Initial state (init): x_1 = 0.1 s, x_2 = v_1 = v_2 = 0 (the asymmetry starts
// the oscillation).
//
// Parameters: tau_r [s] = 0.1, tau_a [s] = 0.2, beta [1] = 2.5, inhibition (a)
//   [1] = 2, tonic (s) [1] = 1, max_dt [s] = 1e-3.
// Inputs: feedback [1] (optional). Outputs: y [1], y1 [1], y2 [1].
// Saved state: x_1, x_2, v_1, v_2.
#pragma once

#include <array>

#include "chitin/controller.h"

namespace chitin::stdlib {

class Matsuoka : public Controller {
 public:
  void declare(Declarations& d) override;
  void init() override;
  void step(double t, double period) override;
  void saveState(std::ostream& out) const override;
  void loadState(std::istream& in) override;

 private:
  using State = std::array<double, 4>;  // x1, x2, v1, v2
  void derivative(const State& s, State& ds) const;

  double tau_r_ = 0.1, tau_a_ = 0.2, beta_ = 2.5, inhibition_ = 2, tonic_ = 1, max_dt_ = 1e-3;
  double feedback_ = 0;
  bool feedback_connected_ = false;
  double y_ = 0, y1_ = 0, y2_ = 0;
  State state_{};
};

}  // namespace chitin::stdlib
