#include "hopf_cpg.h"

#include "gait_patterns.h"

#include <cmath>
#include <istream>
#include <limits>
#include <ostream>
#include <stdexcept>
#include <string>

namespace chitin::stdlib {

namespace {
constexpr double kTwoPi = 6.283185307179586476925286766559;

int substepCount(double period, double max_dt) {
  if (!(max_dt > 0) || !(period > max_dt)) return 1;
  return static_cast<int>(std::ceil(period / max_dt - 1e-9));
}
}  // namespace

std::array<double, HopfCPG::kOscillators> HopfCPG::presetDelays(int gait) {
  const char* name = gait == kTripod ? "tripod" : gait == kTetrapod ? "tetrapod" : gait == kWave ? "wave" : nullptr;
  if (name == nullptr)
    throw std::invalid_argument("HopfCPG: unknown gait " + std::to_string(gait) +
                                " (0 custom, 1 tripod, 2 tetrapod, 3 wave)");
  const std::vector<double>& lags = findGaitPattern(name)->lags;
  std::array<double, kOscillators> out{};
  for (int i = 0; i < kOscillators; ++i) out[i] = lags[static_cast<std::size_t>(i)];
  return out;
}

void HopfCPG::declareShape(ShapeDeclarations& s) {
  s.count("legs", legs_, kOscillators, 1, kMaxLegs, "number of oscillators (legs)");
  s.choice("pattern", pattern_, gaitPatternNames(), "named gait pattern: the lag of every leg");
  s.list("phases", phases_, "cycle", "lag of every leg, in cycles (instead of a pattern)");
}

void HopfCPG::declare(Declarations& d) {
  lags_ = shapeLags("HopfCPG", legs_, pattern_, phases_);
  if (lags_.empty() && legs_ != kOscillators)
    throw ShapeError("legs", "HopfCPG with legs = " + std::to_string(legs_) +
                                 " needs a pattern or phases (the numeric gaits are for six legs)");
  const int N = legs_;
  d.parameter("amplitude", amplitude_, 1.0, "1", "limit-cycle radius sqrt(mu) of every oscillator");
  d.parameter("frequency", frequency_, 1.0, "Hz", "oscillation frequency of every oscillator");
  d.parameter("alpha", alpha_, 10.0, "1/s", "rate of convergence to the limit cycle");
  d.parameter("coupling", coupling_, 2.0, "1/s", "coupling strength k");
  if (lags_.empty())
    d.parameter("gait", gait_, 1.0, "1", "phase biases: 0 custom (phase_i), 1 tripod, 2 tetrapod, 3 wave");
  d.parameter("init_radius", init_radius_, 0.1, "1", "initial radius; all oscillators start at phase 0");
  d.parameter("max_dt", max_dt_, 1e-3, "s", "longest RK4 substep");
  for (int i = 0; i < N; ++i) {
    const std::string s = std::to_string(i);
    d.parameter("amplitude_scale_" + s, amplitude_scale_[i], 1.0, "1", "factor on amplitude for oscillator " + s);
    d.parameter("frequency_scale_" + s, frequency_scale_[i], 1.0, "1", "factor on frequency for oscillator " + s);
    if (lags_.empty())
      d.parameter("psi_" + s, phase_[i], 0.0, "rad", "wanted phase offset of oscillator " + s + " (gait = 0)");
  }
  for (int j = 0; j < N; ++j)
    for (int i = 0; i < N; ++i) {
      if (i == j) continue;
      d.parameter("w_" + std::to_string(j) + "_" + std::to_string(i), w_[j][i], 1.0, "1",
                  "coupling weight from oscillator " + std::to_string(j) + " to " + std::to_string(i));
    }
  for (int i = 0; i < N; ++i) {
    const std::string s = std::to_string(i);
    d.output("x_" + s, x_out_[i], "1", "oscillator " + s + ": x = r cos(phase)");
    d.output("y_" + s, y_out_[i], "1", "oscillator " + s + ": y = r sin(phase)");
    d.output("phase_" + s, phase_out_[i], "rad", "oscillator " + s + ": phase in [0, 2 pi)");
  }
}

void HopfCPG::init() {
  const double g = std::round(gait_);
  if (lags_.empty() && (g != gait_ || g < 0 || g > 3))
    throw std::invalid_argument("HopfCPG: gait must be 0 (custom), 1 (tripod), 2 (tetrapod) or 3 (wave)");
  for (int i = 0; i < legs_; ++i) {
    state_[2 * i] = init_radius_;
    state_[2 * i + 1] = 0;
  }
  updateBiases();
  writeOutputs();
}

void HopfCPG::updateBiases() {
  const int N = legs_;
  std::array<double, kMaxLegs> psi = phase_;
  const int g = static_cast<int>(std::round(gait_));
  if (!lags_.empty()) {
    for (int i = 0; i < N; ++i) psi[i] = -kTwoPi * lags_[static_cast<std::size_t>(i)];
  } else if (g >= kTripod && g <= kWave) {
    const std::array<double, kOscillators> delays = presetDelays(g);
    for (int i = 0; i < N; ++i) psi[i] = -kTwoPi * delays[i];
  }
  for (int i = 0; i < N; ++i) {
    mu_[i] = amplitude_ * amplitude_scale_[i] * amplitude_ * amplitude_scale_[i];
    omega_[i] = kTwoPi * frequency_ * frequency_scale_[i];
    for (int j = 0; j < N; ++j) {
      cos_[i][j] = std::cos(psi[i] - psi[j]);
      sin_[i][j] = std::sin(psi[i] - psi[j]);
    }
  }
}

void HopfCPG::derivative(const State& s, State& ds) const {
  const int N = legs_;
  for (int i = 0; i < N; ++i) {
    const double x = s[2 * i], y = s[2 * i + 1];
    const double radial = alpha_ * (mu_[i] - (x * x + y * y));
    double cx = 0, cy = 0;
    for (int j = 0; j < N; ++j) {
      if (j == i || w_[j][i] == 0) continue;
      const double xj = s[2 * j], yj = s[2 * j + 1];
      cx += w_[j][i] * (cos_[i][j] * xj - sin_[i][j] * yj - x);
      cy += w_[j][i] * (sin_[i][j] * xj + cos_[i][j] * yj - y);
    }
    ds[2 * i] = radial * x - omega_[i] * y + coupling_ * cx;
    ds[2 * i + 1] = radial * y + omega_[i] * x + coupling_ * cy;
  }
}

void HopfCPG::writeOutputs() {
  for (int i = 0; i < legs_; ++i) {
    x_out_[i] = state_[2 * i];
    y_out_[i] = state_[2 * i + 1];
    double phi = std::atan2(y_out_[i], x_out_[i]);
    if (phi < 0) phi += kTwoPi;
    phase_out_[i] = phi;
  }
}

void HopfCPG::step(double /*t*/, double period) {
  writeOutputs();
  updateBiases();  // parameters may have changed since the last step
  const int N = legs_;
  const int n = substepCount(period, max_dt_);
  const double h = period / n;
  State k1, k2, k3, k4, tmp;
  for (int s = 0; s < n; ++s) {
    derivative(state_, k1);
    for (int i = 0; i < 2 * N; ++i) tmp[i] = state_[i] + 0.5 * h * k1[i];
    derivative(tmp, k2);
    for (int i = 0; i < 2 * N; ++i) tmp[i] = state_[i] + 0.5 * h * k2[i];
    derivative(tmp, k3);
    for (int i = 0; i < 2 * N; ++i) tmp[i] = state_[i] + h * k3[i];
    derivative(tmp, k4);
    for (int i = 0; i < 2 * N; ++i) state_[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  }
}

void HopfCPG::saveState(std::ostream& out) const {
  out.precision(std::numeric_limits<double>::max_digits10);
  out << "HopfCPG 1";
  for (int i = 0; i < 2 * legs_; ++i) out << ' ' << state_[i];
  out << '\n';
}

void HopfCPG::loadState(std::istream& in) {
  std::string tag;
  int version = 0;
  State s{};
  if (!(in >> tag >> version) || tag != "HopfCPG" || version != 1)
    throw std::runtime_error("HopfCPG: unreadable saved state");
  for (int i = 0; i < 2 * legs_; ++i)
    if (!(in >> s[i])) throw std::runtime_error("HopfCPG: saved state is truncated");
  state_ = s;
  writeOutputs();
}

}  // namespace chitin::stdlib
