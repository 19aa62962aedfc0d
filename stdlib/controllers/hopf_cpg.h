// HopfCPG: a central pattern generator of coupled Hopf oscillators, one per
// leg: six for a hexapod by default, any number from 1 to 12 with `legs`.
//
// Each oscillator i has the state z_i = x_i + i y_i (radius r_i = |z_i|,
// phase phi_i = atan2(y_i, x_i)):
//
//   dx_i/dt = alpha (mu_i - r_i^2) x_i - omega_i y_i + k sum_j w_j_i ((cos th_ij x_j - sin th_ij y_j) - x_i)
//   dy_i/dt = alpha (mu_i - r_i^2) y_i + omega_i x_i + k sum_j w_j_i ((sin th_ij x_j + cos th_ij y_j) - y_i)
//
//   mu_i    = (amplitude amplitude_scale_i)^2     (limit-cycle radius sqrt(mu_i))
//   omega_i = 2 pi frequency frequency_scale_i
//   th_ij   = psi_i - psi_j                        (phase bias: wanted phi_i - phi_j)
//
// The coupling pulls z_i towards z_j rotated by th_ij and vanishes once the
// oscillators are phase-locked with the wanted biases (and equal radii), so a
// locked network keeps each oscillator's radius sqrt(mu) and frequency. With
// unequal amplitudes the coupling trades a little radius between neighbours.
//
// Leg order (index i): L1, R1, L2, R2, ... (front to hind, left then right;
// gait_patterns.h). psi_i = -2 pi d_i, where d_i is the lag of leg i in cycles.
// Shape parameters (set in the stub, fixed for the run):
//   legs = 6        number of oscillators, 1..12
//   pattern = name  the lags of a named pattern (gait_patterns.h: trot, pace,
//                   bound, walk for 4 legs; tripod, tetrapod, wave for 6)
//   phases = (...)  the lags d_i themselves, in cycles, one per leg
// With a pattern or phases the lags are fixed and the class declares neither
// `gait` nor `psi_i`. Without either (six legs only) the numeric parameter
// `gait` chooses, and may change while running:
//   gait = 1 tripod, 2 tetrapod, 3 wave (the patterns of the same names),
//   gait = 0 custom: psi_i = the parameter psi_i [rad].
// A leg whose phase is behind (smaller psi) reaches a given phase later.
//
// Integration: the state is advanced by `period` after the outputs are written
// (outputs at time t are the state at t), with classical RK4 in
// ceil(period / max_dt) equal substeps; the inputs of the step are held.
// Initial state (init): every oscillator at (init_radius, 0), i.e. all in
// phase; the coupling then spreads them to the gait's biases.
//
// Parameters: amplitude [1] = 1, frequency [Hz] = 1, alpha [1/s] = 10,
//   coupling k [1/s] = 2, gait [1] = 1, init_radius [1] = 0.1, max_dt [s] = 1e-3,
//   amplitude_scale_i [1] = 1, frequency_scale_i [1] = 1, psi_i [rad] = 0,
//   w_j_i [1] = 1 for j != i (connection from oscillator j to i).
// Outputs: x_i [1], y_i [1], phase_i [rad] in [0, 2 pi), i < legs. Saved state: x_i, y_i.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "chitin/controller.h"

namespace chitin::stdlib {

class HopfCPG : public Controller {
 public:
  static constexpr int kOscillators = 6;  // the default number of legs
  static constexpr int kMaxLegs = 12;
  enum Gait { kCustom = 0, kTripod = 1, kTetrapod = 2, kWave = 3 };
  /// Delays d_i (cycles) of a six-leg preset; throws std::invalid_argument for an unknown gait.
  static std::array<double, kOscillators> presetDelays(int gait);

  void declareShape(ShapeDeclarations& s) override;
  void declare(Declarations& d) override;
  void init() override;
  void step(double t, double period) override;
  void saveState(std::ostream& out) const override;
  void loadState(std::istream& in) override;

 private:
  using State = std::array<double, 2 * kMaxLegs>;  // x_0, y_0, x_1, y_1, ...
  void derivative(const State& s, State& ds) const;
  void updateBiases();
  void writeOutputs();

  // Shape.
  int legs_ = kOscillators;
  std::string pattern_;
  std::vector<double> phases_;
  std::vector<double> lags_;  // fixed lags from pattern or phases; empty: `gait` decides

  double amplitude_ = 1, frequency_ = 1, alpha_ = 10, coupling_ = 2, gait_ = 1, init_radius_ = 0.1, max_dt_ = 1e-3;
  std::array<double, kMaxLegs> amplitude_scale_{}, frequency_scale_{}, phase_{};
  std::array<std::array<double, kMaxLegs>, kMaxLegs> w_{};  // w_[j][i]: from j to i
  std::array<double, kMaxLegs> x_out_{}, y_out_{}, phase_out_{};

  State state_{};
  // Per step: effective mu, omega and the rotation of each bias.
  std::array<double, kMaxLegs> mu_{}, omega_{};
  std::array<std::array<double, kMaxLegs>, kMaxLegs> cos_{}, sin_{};  // [i][j] of th_ij
};

}  // namespace chitin::stdlib
