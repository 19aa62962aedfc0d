// Matsuoka oscillator: period against Matsuoka's (2011) estimate, time scaling,
// amplitude proportional to the tonic input, no oscillation when the
// inhibition wins, saved state.
#include <cmath>
#include <sstream>

#include <gtest/gtest.h>

#include "../../stdlib/controllers/matsuoka.h"
#include "controller_test_support.h"

namespace chitin::stdlib {
namespace {

using testing_support::Ports;
using testing_support::kPi;
using testing_support::writeTempFile;

struct Measured {
  double period = 0;     // mean time between upward zero crossings of y, s (0: none)
  double amplitude = 0;  // max |y|
  int cycles = 0;
};

// Runs for `duration` s at dt and measures y after a 10 s transient.
Measured measure(double tau_r, double tau_a, double beta, double a, double s, double duration = 40) {
  Matsuoka osc;
  Ports p(osc);
  p["tau_r"] = tau_r;
  p["tau_a"] = tau_a;
  p["beta"] = beta;
  p["inhibition"] = a;
  p["tonic"] = s;
  osc.init();
  const double dt = 1e-3;
  double last = 0, first = -1, latest = -1;
  Measured m;
  for (int k = 0; k * dt <= duration; ++k) {
    osc.step(k * dt, dt);
    const double y = p["y"];
    EXPECT_DOUBLE_EQ(y, p["y1"] - p["y2"]);
    if (k * dt > 10) {
      m.amplitude = std::max(m.amplitude, std::abs(y));
      if (last < 0 && y >= 0) {
        const double tc = (k - 1) * dt + dt * (-last) / (y - last);
        if (first < 0) first = tc;
        latest = tc;
        ++m.cycles;
      }
    }
    last = y;
  }
  if (m.cycles > 1) m.period = (latest - first) / (m.cycles - 1);
  return m;
}

double estimate(double tau_r, double tau_a, double beta, double a) {
  const double omega = std::sqrt(((tau_r + tau_a) * beta - tau_r * a) / (tau_r * a)) / tau_a;
  return 2 * 3.14159265358979323846 / omega;
}

TEST(StdlibMatsuoka, PeriodMatchesTheTimeConstants) {
  const Measured defaults = measure(0.1, 0.2, 2.5, 2.0, 1.0);
  ASSERT_GT(defaults.cycles, 20);
  EXPECT_NEAR(defaults.period, estimate(0.1, 0.2, 2.5, 2.0), 0.05 * defaults.period);
  EXPECT_GT(defaults.period, 0.6);
  EXPECT_LT(defaults.period, 0.9);
  const Measured slow = measure(0.25, 0.5, 2.5, 2.5, 1.0, 60);
  EXPECT_NEAR(slow.period, estimate(0.25, 0.5, 2.5, 2.5), 0.05 * slow.period);
  // Doubling both time constants doubles the period.
  const Measured doubled = measure(0.2, 0.4, 2.5, 2.0, 1.0, 70);
  EXPECT_NEAR(doubled.period, 2 * defaults.period, 2e-3);
}

TEST(StdlibMatsuoka, AmplitudeScalesWithTonicInput) {
  const Measured one = measure(0.1, 0.2, 2.5, 2.0, 1.0);
  const Measured two = measure(0.1, 0.2, 2.5, 2.0, 2.0);
  EXPECT_GT(one.amplitude, 0.1);
  EXPECT_NEAR(two.amplitude, 2 * one.amplitude, 0.01 * one.amplitude);
  EXPECT_NEAR(two.period, one.period, 1e-3);
}

TEST(StdlibMatsuoka, StrongInhibitionStopsTheOscillation) {
  const Measured m = measure(0.1, 0.2, 2.5, 3.6, 1.0);  // a > 1 + beta: one neuron wins
  EXPECT_LE(m.cycles, 1);
}

TEST(StdlibMatsuoka, SavedStateRoundTrip) {
  Matsuoka a, b;
  Ports pa(a), pb(b);
  a.init();
  b.init();
  for (int k = 0; k < 777; ++k) a.step(k * 1e-3, 1e-3);
  std::stringstream state;
  a.saveState(state);
  b.loadState(state);
  for (int k = 777; k < 1500; ++k) {
    a.step(k * 1e-3, 1e-3);
    b.step(k * 1e-3, 1e-3);
    ASSERT_EQ(pa["y"], pb["y"]);
  }
  std::stringstream junk("Matsuoka 2 0 0 0 0");
  EXPECT_THROW(b.loadState(junk), std::runtime_error);
}

}  // namespace
}  // namespace chitin::stdlib
