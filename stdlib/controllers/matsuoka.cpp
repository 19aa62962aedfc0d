#include "matsuoka.h"

#include <algorithm>
#include <cmath>
#include <istream>
#include <limits>
#include <ostream>
#include <stdexcept>
#include <string>

namespace chitin::stdlib {

void Matsuoka::declare(Declarations& d) {
  d.parameter("tau_r", tau_r_, 0.1, "s", "rise time constant of the membrane state x");
  d.parameter("tau_a", tau_a_, 0.2, "s", "time constant of the adaptation v");
  d.parameter("beta", beta_, 2.5, "1", "adaptation gain");
  d.parameter("inhibition", inhibition_, 2.0, "1", "mutual inhibition weight a");
  d.parameter("tonic", tonic_, 1.0, "1", "tonic input s");
  d.parameter("max_dt", max_dt_, 1e-3, "s", "longest RK4 substep");
  d.optionalInput("feedback", feedback_, feedback_connected_, "1", "added to neuron 1, subtracted from neuron 2");
  d.output("y", y_, "1", "y1 - y2");
  d.output("y1", y1_, "1", "output max(0, x1) of neuron 1");
  d.output("y2", y2_, "1", "output max(0, x2) of neuron 2");
}

void Matsuoka::init() {
  if (!(tau_r_ > 0) || !(tau_a_ > 0)) throw std::invalid_argument("Matsuoka: tau_r and tau_a must be > 0");
  state_ = {0.1 * tonic_, 0, 0, 0};
  y1_ = std::max(0.0, state_[0]);
  y2_ = 0;
  y_ = y1_ - y2_;
}

void Matsuoka::derivative(const State& s, State& ds) const {
  const double f = feedback_connected_ ? feedback_ : 0.0;
  const double y1 = std::max(0.0, s[0]), y2 = std::max(0.0, s[1]);
  ds[0] = (-s[0] - beta_ * s[2] - inhibition_ * y2 + tonic_ + f) / tau_r_;
  ds[1] = (-s[1] - beta_ * s[3] - inhibition_ * y1 + tonic_ - f) / tau_r_;
  ds[2] = (-s[2] + y1) / tau_a_;
  ds[3] = (-s[3] + y2) / tau_a_;
}

void Matsuoka::step(double /*t*/, double period) {
  y1_ = std::max(0.0, state_[0]);
  y2_ = std::max(0.0, state_[1]);
  y_ = y1_ - y2_;
  const int steps = (max_dt_ > 0 && period > max_dt_) ? static_cast<int>(std::ceil(period / max_dt_ - 1e-9)) : 1;
  const double h = period / steps;
  State k1, k2, k3, k4, tmp;
  for (int n = 0; n < steps; ++n) {
    derivative(state_, k1);
    for (int i = 0; i < 4; ++i) tmp[i] = state_[i] + 0.5 * h * k1[i];
    derivative(tmp, k2);
    for (int i = 0; i < 4; ++i) tmp[i] = state_[i] + 0.5 * h * k2[i];
    derivative(tmp, k3);
    for (int i = 0; i < 4; ++i) tmp[i] = state_[i] + h * k3[i];
    derivative(tmp, k4);
    for (int i = 0; i < 4; ++i) state_[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  }
}

void Matsuoka::saveState(std::ostream& out) const {
  out.precision(std::numeric_limits<double>::max_digits10);
  out << "Matsuoka 1";
  for (double v : state_) out << ' ' << v;
  out << '\n';
}

void Matsuoka::loadState(std::istream& in) {
  std::string tag;
  int version = 0;
  State s{};
  if (!(in >> tag >> version) || tag != "Matsuoka" || version != 1)
    throw std::runtime_error("Matsuoka: unreadable saved state");
  for (double& v : s)
    if (!(in >> v)) throw std::runtime_error("Matsuoka: saved state is truncated");
  state_ = s;
}

}  // namespace chitin::stdlib
