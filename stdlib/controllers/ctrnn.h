// CTRNN: Beer's continuous-time recurrent neural network, up to 16 neurons.
//
//   tau_i dy_i/dt = -y_i + sum_j w_j_i sigma(g_j (y_j + theta_j)) + I_i,   i, j < n
//   sigma(u) = 1 / (1 + exp(-u))
//
// y_i is the neuron's state, o_i = sigma(g_i (y_i + theta_i)) its firing rate,
// w_j_i the weight of the connection from neuron j to neuron i, theta_i the
// bias, g_i the gain, tau_i the time constant and I_i the external input (the
// optional input I_i, 0 while unwired).
//
// Size: the class always declares the ports of kMaxNeurons = 16 neurons (ports
// exist before parameters are set); the parameter n (1..16) says how many take
// part. Neurons >= n are not integrated and their outputs stay 0.
//
// Integration: outputs at time t are the state at t; the state is then
// advanced by `period` with the inputs held, in ceil(period / max_dt) equal
// substeps of forward Euler (integrator = 0) or classical RK4 (integrator = 1).
// For the usual "one Euler step per controller period" set max_dt >= period.
//
// Weights file (the stub's `file = "net.csv";` or setFile(); read by init(),
// never by step()): a CSV table of n
// rows (1 <= n <= 16), one per neuron i, each "tau_i, theta_i, g_i, w_0_i, ...,
// w_{n-1}_i" (its incoming weights); '#' comments, blank lines and one header
// line are skipped. init() writes the file's values into the parameters (so
// features, logs and --set see them) and sets n to the number of rows.
//
// Parameters: n [1] = 2, integrator [1] = 1, max_dt [s] = 1e-3, tau_i [s] = 1,
//   bias_i [1] = 0 (theta_i), gain_i [1] = 1, init_i [1] = 0 (y_i at init()),
//   w_j_i [1] = 0.
// Inputs: I_i [1] (optional). Outputs: y_i [1], o_i [1]. Saved state: y_0..y_{n-1}.
#pragma once

#include <array>
#include <string>

#include "chitin/controller.h"

namespace chitin::stdlib {

class CTRNN : public Controller {
 public:
  static constexpr int kMaxNeurons = 16;

  /// A CSV file with the network (read by the next init()); empty: none.
  void setFile(std::string path) { file_ = std::move(path); }
  const std::string& file() const { return file_; }

  void declare(Declarations& d) override;
  void init() override;
  void step(double t, double period) override;
  void saveState(std::ostream& out) const override;
  void loadState(std::istream& in) override;

 private:
  using Vector = std::array<double, kMaxNeurons>;
  void derivative(const Vector& y, Vector& dy, int n) const;
  void loadFile();
  int activeNeurons() const;

  std::string file_;
  double n_ = 2, integrator_ = 1, max_dt_ = 1e-3;
  Vector tau_{}, bias_{}, gain_{}, init_{}, input_{};
  std::array<bool, kMaxNeurons> input_connected_{};
  std::array<Vector, kMaxNeurons> w_{};  // w_[j][i]: from j to i
  Vector y_out_{}, o_out_{};
  Vector state_{};
};

}  // namespace chitin::stdlib
