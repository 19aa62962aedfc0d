// CTRNN: exponential decay with the time constant (RK4 and Euler), external
// input, Beer's two-neuron oscillator, the weights file, saved state.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "../../stdlib/controllers/ctrnn.h"
#include "controller_test_support.h"

namespace chitin::stdlib {
namespace {

using testing_support::Ports;
using testing_support::kPi;
using testing_support::writeTempFile;

TEST(StdlibCTRNN, SingleNeuronDecaysWithItsTimeConstant) {
  for (double integrator : {1.0, 0.0}) {
    CTRNN net;
    Ports p(net);
    p["n"] = 1;
    p["integrator"] = integrator;
    p["tau_0"] = 0.5;
    p["init_0"] = 1.0;
    p["gain_0"] = 3;  // irrelevant with w_0_0 = 0
    net.init();
    const double dt = 1e-3;
    for (int k = 0; k <= 1000; ++k) {
      net.step(k * dt, dt);
      // Outputs at t are the state at t.
      EXPECT_NEAR(p["y_0"], std::exp(-k * dt / 0.5), integrator == 1 ? 1e-9 : 1e-3) << "t = " << k * dt;
    }
    EXPECT_DOUBLE_EQ(p["o_0"], 1 / (1 + std::exp(-3 * p["y_0"])));
  }
}

TEST(StdlibCTRNN, ExternalInputAndSubsteps) {
  CTRNN net;
  Ports p(net);
  p["n"] = 1;
  p["tau_0"] = 0.1;
  p["integrator"] = 0;  // Euler, but 10 substeps of 1 ms in a 10 ms period: stable and accurate
  net.init();
  p["I_0"] = 0.3;
  p.connected("I_0") = true;
  for (int k = 0; k <= 200; ++k) net.step(k * 0.01, 0.01);
  EXPECT_NEAR(p["y_0"], 0.3, 1e-6);
  EXPECT_EQ(p["y_5"], 0.0);  // neurons >= n stay 0
}

void setBeerOscillator(Ports& p) {
  // Beer (1995): w11 = 4.5, w12 = -1, w21 = 1, w22 = 4.5, theta = (-2.75, -1.75), tau = 1.
  p["n"] = 2;
  p["w_0_0"] = 4.5;
  p["w_0_1"] = -1;
  p["w_1_0"] = 1;
  p["w_1_1"] = 4.5;
  p["bias_0"] = -2.75;
  p["bias_1"] = -1.75;
}

std::vector<double> trace(CTRNN& net, Ports& p, double duration, double dt) {
  std::vector<double> y;
  for (int k = 0; k * dt <= duration; ++k) {
    net.step(k * dt, dt);
    y.push_back(p["y_0"]);
  }
  return y;
}

TEST(StdlibCTRNN, TwoNeuronOscillatorOscillates) {
  CTRNN net;
  Ports p(net);
  setBeerOscillator(p);
  net.init();
  const double dt = 0.05;
  const std::vector<double> y = trace(net, p, 300, dt);
  // After 30 s: a sustained oscillation of y_0 between ~1.3 and ~4.2, with a
  // period of about 27 s (tau = 1 s).
  double lo = 1e9, hi = -1e9;
  std::vector<double> up;  // upward crossings of 2.75
  for (std::size_t k = 600; k < y.size(); ++k) {
    lo = std::min(lo, y[k]);
    hi = std::max(hi, y[k]);
    if (y[k - 1] < 2.75 && y[k] >= 2.75) up.push_back(k * dt);
  }
  EXPECT_GT(hi - lo, 2.0);
  ASSERT_GE(up.size(), 5u);
  const double period = (up.back() - up.front()) / (up.size() - 1);
  EXPECT_GT(period, 20.0);
  EXPECT_LT(period, 35.0);
  for (std::size_t m = 1; m + 1 < up.size(); ++m) EXPECT_NEAR(up[m + 1] - up[m], period, 0.5);  // regular
  // Without the cross connections the network settles: no oscillation.
  CTRNN still;
  Ports q(still);
  setBeerOscillator(q);
  q["w_0_1"] = q["w_1_0"] = 0;
  still.init();
  const std::vector<double> z = trace(still, q, 100, dt);
  EXPECT_NEAR(z[z.size() - 1], z[z.size() - 101], 1e-6);
}

TEST(StdlibCTRNN, WeightsFromFile) {
  const std::string path = writeTempFile("net.csv",
                                     "tau,bias,gain,w_from_0,w_from_1\n"
                                     "1, -2.75, 1, 4.5, 1\n"
                                     "# neuron 1\n"
                                     "1, -1.75, 1, -1, 4.5\n");
  CTRNN a, b;
  Ports pa(a), pb(b);
  setBeerOscillator(pa);
  a.init();
  pb["n"] = 5;
  b.setFile(path);
  b.init();
  EXPECT_EQ(pb["n"], 2);
  EXPECT_EQ(pb["w_0_1"], -1);
  EXPECT_EQ(pb["bias_1"], -1.75);
  EXPECT_EQ(trace(a, pa, 5, 0.01), trace(b, pb, 5, 0.01));

  const std::string bad = writeTempFile("badnet.csv", "1,0,1,0,0\n1,0,1,0\n");
  CTRNN c;
  Ports pc(c);
  c.setFile(bad);
  try {
    c.init();
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), bad + ":2: 4 columns, but line 1 has 5");
  }
  const std::string bad2 = writeTempFile("badnet2.csv", "1,0,1,0,0,0\n1,0,1,0,0,0\n");
  c.setFile(bad2);
  try {
    c.init();
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), bad2 + ":1: expected 5 columns (tau, bias, gain and 2 weights), found 6");
  }
  std::remove(path.c_str());
  std::remove(bad.c_str());
  std::remove(bad2.c_str());
}

TEST(StdlibCTRNN, SavedStateRoundTrip) {
  CTRNN a, b;
  Ports pa(a), pb(b);
  setBeerOscillator(pa);
  setBeerOscillator(pb);
  a.init();
  b.init();
  for (int k = 0; k < 321; ++k) a.step(k * 0.01, 0.01);
  std::stringstream state;
  a.saveState(state);
  b.loadState(state);
  for (int k = 321; k < 400; ++k) {
    a.step(k * 0.01, 0.01);
    b.step(k * 0.01, 0.01);
    ASSERT_EQ(pa["y_0"], pb["y_0"]);
    ASSERT_EQ(pa["y_1"], pb["y_1"]);
  }
  pb["n"] = 3;
  std::stringstream again;
  a.saveState(again);
  EXPECT_THROW(b.loadState(again), std::runtime_error);
}

TEST(StdlibCTRNN, RejectsBadParameters) {
  CTRNN net;
  Ports p(net);
  p["n"] = 17;
  EXPECT_THROW(net.init(), std::invalid_argument);
  p["n"] = 2;
  p["tau_1"] = 0;
  EXPECT_THROW(net.init(), std::invalid_argument);
}

}  // namespace
}  // namespace chitin::stdlib
