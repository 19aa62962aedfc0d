#include "ctrnn.h"

#include <cmath>
#include <istream>
#include <limits>
#include <ostream>
#include <stdexcept>

#include "sine_generator.h"  // readCsvTable

namespace chitin::stdlib {

namespace {
constexpr int M = CTRNN::kMaxNeurons;

double sigma(double u) { return 1.0 / (1.0 + std::exp(-u)); }

int substepCount(double period, double max_dt) {
  if (!(max_dt > 0) || !(period > max_dt)) return 1;
  return static_cast<int>(std::ceil(period / max_dt - 1e-9));
}
}  // namespace

void CTRNN::declare(Declarations& d) {
  d.fileParameter("file", file_, "CSV weights table, one row per neuron (optional; read at init)");
  d.parameter("n", n_, 2.0, "1", "number of neurons in use (1..16)");
  d.parameter("integrator", integrator_, 1.0, "1", "0 forward Euler, 1 RK4");
  d.parameter("max_dt", max_dt_, 1e-3, "s", "longest integration substep");
  for (int i = 0; i < M; ++i) {
    const std::string s = std::to_string(i);
    d.parameter("tau_" + s, tau_[i], 1.0, "s", "time constant of neuron " + s);
    d.parameter("bias_" + s, bias_[i], 0.0, "1", "bias theta of neuron " + s);
    d.parameter("gain_" + s, gain_[i], 1.0, "1", "gain of neuron " + s);
    d.parameter("init_" + s, init_[i], 0.0, "1", "state of neuron " + s + " at init()");
  }
  for (int j = 0; j < M; ++j)
    for (int i = 0; i < M; ++i)
      d.parameter("w_" + std::to_string(j) + "_" + std::to_string(i), w_[j][i], 0.0, "1",
                  "weight from neuron " + std::to_string(j) + " to neuron " + std::to_string(i));
  for (int i = 0; i < M; ++i) {
    const std::string s = std::to_string(i);
    d.optionalInput("I_" + s, input_[i], input_connected_[i], "1", "external input to neuron " + s);
  }
  for (int i = 0; i < M; ++i) {
    const std::string s = std::to_string(i);
    d.output("y_" + s, y_out_[i], "1", "state of neuron " + s);
    d.output("o_" + s, o_out_[i], "1", "firing rate sigma(g (y + theta)) of neuron " + s);
  }
}

void CTRNN::loadFile() {
  const CsvTable table = readCsvTable(file_, 4, "CTRNN");
  const int n = static_cast<int>(table.rows.size());
  if (n < 1 || n > M)
    throw std::runtime_error(file_ + ": a CTRNN file needs 1 to " + std::to_string(M) + " rows (one per neuron), found " +
                             std::to_string(n));
  for (int i = 0; i < n; ++i) {
    const std::vector<double>& row = table.rows[static_cast<std::size_t>(i)];
    const std::string where = file_ + ":" + std::to_string(table.lines[static_cast<std::size_t>(i)]) + ": ";
    if (static_cast<int>(row.size()) != 3 + n)
      throw std::runtime_error(where + "expected " + std::to_string(3 + n) + " columns (tau, bias, gain and " +
                               std::to_string(n) + " weights), found " + std::to_string(row.size()));
    if (!(row[0] > 0)) throw std::runtime_error(where + "tau must be > 0");
    tau_[i] = row[0];
    bias_[i] = row[1];
    gain_[i] = row[2];
    for (int j = 0; j < n; ++j) w_[j][i] = row[static_cast<std::size_t>(3 + j)];
  }
  n_ = n;
}

int CTRNN::activeNeurons() const {
  const double n = std::round(n_);
  return n < 1 ? 1 : n > M ? M : static_cast<int>(n);
}

void CTRNN::init() {
  if (!file_.empty()) loadFile();
  if (std::round(n_) != n_ || n_ < 1 || n_ > M)
    throw std::invalid_argument("CTRNN: n must be a whole number from 1 to " + std::to_string(M));
  if (integrator_ != 0 && integrator_ != 1) throw std::invalid_argument("CTRNN: integrator must be 0 (Euler) or 1 (RK4)");
  const int n = activeNeurons();
  for (int i = 0; i < n; ++i)
    if (!(tau_[i] > 0)) throw std::invalid_argument("CTRNN: tau_" + std::to_string(i) + " must be > 0");
  state_.fill(0);
  for (int i = 0; i < n; ++i) state_[i] = init_[i];
  y_out_.fill(0);
  o_out_.fill(0);
}

void CTRNN::derivative(const Vector& y, Vector& dy, int n) const {
  Vector rate;
  for (int j = 0; j < n; ++j) rate[j] = sigma(gain_[j] * (y[j] + bias_[j]));
  for (int i = 0; i < n; ++i) {
    double sum = input_connected_[i] ? input_[i] : 0.0;
    for (int j = 0; j < n; ++j) sum += w_[j][i] * rate[j];
    dy[i] = (sum - y[i]) / tau_[i];
  }
}

void CTRNN::step(double /*t*/, double period) {
  const int n = activeNeurons();
  for (int i = 0; i < n; ++i) {
    y_out_[i] = state_[i];
    o_out_[i] = sigma(gain_[i] * (state_[i] + bias_[i]));
  }
  const int steps = substepCount(period, max_dt_);
  const double h = period / steps;
  Vector k1, k2, k3, k4, tmp;
  for (int s = 0; s < steps; ++s) {
    derivative(state_, k1, n);
    if (integrator_ == 0) {
      for (int i = 0; i < n; ++i) state_[i] += h * k1[i];
      continue;
    }
    for (int i = 0; i < n; ++i) tmp[i] = state_[i] + 0.5 * h * k1[i];
    derivative(tmp, k2, n);
    for (int i = 0; i < n; ++i) tmp[i] = state_[i] + 0.5 * h * k2[i];
    derivative(tmp, k3, n);
    for (int i = 0; i < n; ++i) tmp[i] = state_[i] + h * k3[i];
    derivative(tmp, k4, n);
    for (int i = 0; i < n; ++i) state_[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  }
}

void CTRNN::saveState(std::ostream& out) const {
  out.precision(std::numeric_limits<double>::max_digits10);
  const int n = activeNeurons();
  out << "CTRNN 1 " << n;
  for (int i = 0; i < n; ++i) out << ' ' << state_[i];
  out << '\n';
}

void CTRNN::loadState(std::istream& in) {
  std::string tag;
  int version = 0, n = 0;
  if (!(in >> tag >> version >> n) || tag != "CTRNN" || version != 1 || n < 1 || n > M)
    throw std::runtime_error("CTRNN: unreadable saved state");
  if (n != activeNeurons())
    throw std::runtime_error("CTRNN: saved state has " + std::to_string(n) + " neurons, the network has " +
                             std::to_string(activeNeurons()));
  Vector s{};
  for (int i = 0; i < n; ++i)
    if (!(in >> s[i])) throw std::runtime_error("CTRNN: saved state is truncated");
  state_ = s;
}

}  // namespace chitin::stdlib
