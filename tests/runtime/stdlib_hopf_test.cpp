// HopfCPG: limit-cycle radius and frequency, per-oscillator amplitude and
// frequency, the tripod / tetrapod / wave presets, custom biases, saved state.
#include <cmath>
#include <sstream>

#include <gtest/gtest.h>

#include "../../stdlib/controllers/hopf_cpg.h"
#include "controller_test_support.h"

namespace chitin::stdlib {
namespace {

using testing_support::Ports;
using testing_support::kPi;
using testing_support::writeTempFile;

std::string idx(const char* prefix, int i) { return prefix + std::to_string(i); }

// phi_a - phi_b wrapped to (-pi, pi].
double phaseDiff(double a, double b) {
  double d = std::fmod(a - b, 2 * kPi);
  if (d <= -kPi) d += 2 * kPi;
  if (d > kPi) d -= 2 * kPi;
  return d;
}

// Runs from the current step count to time `until` at period dt.
void run(HopfCPG& cpg, int& k, double until, double dt) {
  for (; k * dt <= until + 1e-12; ++k) cpg.step(k * dt, dt);
}

TEST(StdlibHopf, ConvergesToRadiusSqrtMuAndFrequency) {
  HopfCPG cpg;
  Ports p(cpg);
  p["coupling"] = 0;  // independent oscillators
  p["amplitude"] = 2.0;
  p["frequency"] = 1.5;
  p["amplitude_scale_2"] = 0.5;
  p["frequency_scale_3"] = 2.0;
  cpg.init();
  const double dt = 1e-3;
  int k = 0;
  run(cpg, k, 5.0, dt);
  for (int i = 0; i < 6; ++i) {
    const double r = std::hypot(p[idx("x_", i)], p[idx("y_", i)]);
    EXPECT_NEAR(r, i == 2 ? 1.0 : 2.0, 1e-6) << "oscillator " << i;
  }
  // Frequency from upward zero crossings of x_0 and x_3 over 10 s.
  double last0 = p["x_0"], last3 = p["x_3"];
  int crossings0 = 0, crossings3 = 0;
  double first0 = -1, last_cross0 = -1;
  for (; k * dt <= 15.0; ++k) {
    cpg.step(k * dt, dt);
    const double x0 = p["x_0"], x3 = p["x_3"];
    if (last0 < 0 && x0 >= 0) {
      const double tc = (k - 1) * dt + dt * (-last0) / (x0 - last0);
      if (first0 < 0) first0 = tc;
      last_cross0 = tc;
      ++crossings0;
    }
    if (last3 < 0 && x3 >= 0) ++crossings3;
    last0 = x0;
    last3 = x3;
  }
  ASSERT_GT(crossings0, 10);
  EXPECT_NEAR((last_cross0 - first0) / (crossings0 - 1), 1 / 1.5, 1e-5);
  EXPECT_NEAR(crossings3, 30, 1);  // 3 Hz for 10 s
}

void expectLocked(Ports& p, const std::array<double, 6>& delays, double tol) {
  for (int i = 1; i < 6; ++i) {
    const double want = -2 * kPi * (delays[i] - delays[0]);
    EXPECT_NEAR(phaseDiff(phaseDiff(p[idx("phase_", i)], p["phase_0"]), want), 0, tol) << "leg " << i;
  }
}

TEST(StdlibHopf, TripodPresetLocksTwoTripodsInAntiphase) {
  HopfCPG cpg;
  Ports p(cpg);
  p["gait"] = HopfCPG::kTripod;
  cpg.init();  // all oscillators start in phase
  const double dt = 1e-3;
  int k = 0;
  run(cpg, k, 20.0, dt);
  // Legs numbered 1..6 = L1, R1, L2, R2, L3, R3 (outputs _0.._5):
  // legs 1, 4, 5 in phase, legs 2, 3, 6 in phase, the two groups in antiphase.
  const int a[3] = {0, 3, 4}, b[3] = {1, 2, 5};
  for (int m = 0; m < 3; ++m) {
    EXPECT_NEAR(phaseDiff(p[idx("phase_", a[m])], p["phase_0"]), 0, 1e-3) << "leg " << a[m] + 1;
    EXPECT_NEAR(phaseDiff(p[idx("phase_", b[m])], p["phase_1"]), 0, 1e-3) << "leg " << b[m] + 1;
  }
  EXPECT_NEAR(std::abs(phaseDiff(p["phase_0"], p["phase_1"])), kPi, 1e-3);
  // Locked: the coupling vanishes, radius sqrt(mu) = 1.
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(std::hypot(p[idx("x_", i)], p[idx("y_", i)]), 1.0, 1e-4);
}

TEST(StdlibHopf, TetrapodAndWavePresets) {
  for (int gait : {HopfCPG::kTetrapod, HopfCPG::kWave}) {
    HopfCPG cpg;
    Ports p(cpg);
    p["gait"] = gait;
    cpg.init();
    int k = 0;
    run(cpg, k, 20.0, 1e-3);
    expectLocked(p, HopfCPG::presetDelays(gait), 1e-3);
  }
  // The wave gait: L3 leads L2 by a sixth of a cycle.
  EXPECT_NEAR(HopfCPG::presetDelays(HopfCPG::kWave)[2] - HopfCPG::presetDelays(HopfCPG::kWave)[4], 1.0 / 6, 1e-12);
}

TEST(StdlibHopf, CustomBiasesAndBadGait) {
  HopfCPG cpg;
  Ports p(cpg);
  p["gait"] = HopfCPG::kCustom;
  for (int i = 0; i < 6; ++i) p[idx("psi_", i)] = 0.5 * i;
  cpg.init();
  int k = 0;
  run(cpg, k, 20.0, 1e-3);
  for (int i = 1; i < 6; ++i) EXPECT_NEAR(phaseDiff(p[idx("phase_", i)], p["phase_0"]), 0.5 * i, 1e-3) << i;
  p["gait"] = 7;
  EXPECT_THROW(cpg.init(), std::invalid_argument);
}

TEST(StdlibHopf, SavedStateRoundTrip) {
  HopfCPG a, b;
  Ports pa(a), pb(b);
  a.init();
  b.init();
  int k = 0;
  run(a, k, 1.234, 1e-3);
  std::stringstream state;
  a.saveState(state);
  b.loadState(state);
  for (int m = 0; m < 100; ++m, ++k) {
    a.step(k * 1e-3, 1e-3);
    b.step(k * 1e-3, 1e-3);
    for (int i = 0; i < 6; ++i) ASSERT_EQ(pa[idx("x_", i)], pb[idx("x_", i)]);
  }
  std::stringstream truncated("HopfCPG 1 0.5 0.25");
  EXPECT_THROW(b.loadState(truncated), std::runtime_error);
}

}  // namespace
}  // namespace chitin::stdlib
