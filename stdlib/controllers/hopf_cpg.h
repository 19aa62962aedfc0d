// HopfCPG: a central pattern generator of six coupled Hopf oscillators, one
// per leg of a hexapod.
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
// Leg order (index i): 0 L1, 1 R1, 2 L2, 3 R2, 4 L3, 5 R3 (front to hind, left
// then right). psi_i = -2 pi d_i, where d_i is the delay of leg i in cycles:
//   gait = 1 tripod:   L1 0,   R1 1/2, L2 1/2, R2 0,   L3 0,   R3 1/2
//                      (tripods {L1, R2, L3} and {R1, L2, R3} in antiphase)
//   gait = 2 tetrapod: L1 2/3, R1 0,   L2 1/3, R2 2/3, L3 0,   R3 1/3
//                      (pairs {L3, R1}, {L2, R3}, {L1, R2} one third apart)
//   gait = 3 wave:     L1 1/3, R1 5/6, L2 1/6, R2 2/3, L3 0,   R3 1/2
//                      (one leg at a time: L3, L2, L1, R3, R2, R1)
//   gait = 0 custom:   psi_i = the parameter psi_i [rad]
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
// Outputs: x_i [1], y_i [1], phase_i [rad] in [0, 2 pi). Saved state: x_i, y_i.
#pragma once

#include <array>

#include "chitin/controller.h"

namespace chitin::stdlib {

class HopfCPG : public Controller {
 public:
  static constexpr int kOscillators = 6;
  enum Gait { kCustom = 0, kTripod = 1, kTetrapod = 2, kWave = 3 };
  /// Delays d_i (cycles) of a preset; throws std::invalid_argument for an unknown gait.
  static std::array<double, kOscillators> presetDelays(int gait);

  void declare(Declarations& d) override;
  void init() override;
  void step(double t, double period) override;
  void saveState(std::ostream& out) const override;
  void loadState(std::istream& in) override;

 private:
  using State = std::array<double, 2 * kOscillators>;  // x_0, y_0, x_1, y_1, ...
  void derivative(const State& s, State& ds) const;
  void updateBiases();
  void writeOutputs();

  double amplitude_ = 1, frequency_ = 1, alpha_ = 10, coupling_ = 2, gait_ = 1, init_radius_ = 0.1, max_dt_ = 1e-3;
  std::array<double, kOscillators> amplitude_scale_{}, frequency_scale_{}, phase_{};
  std::array<std::array<double, kOscillators>, kOscillators> w_{};  // w_[j][i]: from j to i
  std::array<double, kOscillators> x_out_{}, y_out_{}, phase_out_{};

  State state_{};
  // Per step: effective mu, omega and the rotation of each bias.
  std::array<double, kOscillators> mu_{}, omega_{};
  std::array<std::array<double, kOscillators>, kOscillators> cos_{}, sin_{};  // [i][j] of th_ij
};

}  // namespace chitin::stdlib
