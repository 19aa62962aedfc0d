// TripodGait: tripod phase offsets, swing and stance angles, duty factor,
// side signs, an external phase, saved state.
#include <cmath>
#include <sstream>

#include <gtest/gtest.h>

#include "../../stdlib/controllers/tripod_gait.h"
#include "controller_test_support.h"

namespace chitin::stdlib {
namespace {

using testing_support::Ports;
using testing_support::kPi;
using testing_support::writeTempFile;

const char* const kJoints[] = {"_coxa", "_femur", "_tibia", "_swing"};

struct Sample {
  double v[6][4];
};

// Steps the gait through `steps` invocations of `dt` and records every output.
std::vector<Sample> record(TripodGait& gait, Ports& p, int steps, double dt) {
  std::vector<Sample> out;
  for (int k = 0; k < steps; ++k) {
    gait.step(k * dt, dt);
    Sample s;
    for (int leg = 0; leg < 6; ++leg)
      for (int j = 0; j < 4; ++j) s.v[leg][j] = p[std::string(TripodGait::kLegNames[leg]) + kJoints[j]];
    out.push_back(s);
  }
  return out;
}

TEST(StdlibTripodGait, TwoTripodsHalfACycleApart) {
  TripodGait gait;
  Ports p(gait);
  p["period"] = 0.8;
  gait.init();
  const double dt = 0.01;  // 80 steps per cycle
  const std::vector<Sample> s = record(gait, p, 200, dt);
  const int A[3] = {0, 3, 4}, B[3] = {1, 2, 5};  // {L1, R2, L3}, {R1, L2, R3}
  for (std::size_t k = 0; k + 40 < s.size(); ++k)
    for (int j = 0; j < 4; ++j) {
      for (int m = 1; m < 3; ++m) {
        EXPECT_NEAR(s[k].v[A[m]][j], s[k].v[A[0]][j], 1e-12);
        EXPECT_NEAR(s[k].v[B[m]][j], s[k].v[B[0]][j], 1e-12);
      }
      // Half a cycle later (the swing flag is skipped on the swing/stance
      // boundaries, where the accumulated phase may round either way).
      if (j < 3 || k % 40 != 0) {
        EXPECT_NEAR(s[k + 40].v[B[0]][j], s[k].v[A[0]][j], 1e-9) << "k = " << k << " joint " << j;
      }
    }
  // Exactly one tripod swings at any time (duty 0.5).
  for (const Sample& x : s) EXPECT_EQ(x.v[0][3] + x.v[1][3], 1.0);
  EXPECT_NEAR(p["phase"], 2 * kPi * std::fmod(199 * dt / 0.8, 1.0), 1e-9);
}

TEST(StdlibTripodGait, SwingAndStanceAngles) {
  TripodGait gait;
  Ports p(gait);
  p["period"] = 1.0;
  p["stride"] = 0.5;
  p["lift"] = 0.3;
  p["duty"] = 0.75;
  p["coxa_offset"] = 0.1;
  p["femur_offset"] = -0.2;
  p["tibia_offset"] = 1.0;
  p["tibia_lift"] = -0.4;
  gait.init();
  const std::vector<Sample> s = record(gait, p, 101, 0.01);  // p = k / 100
  const int L1 = 0, R1 = 1;
  // L1: swing for p in [0, 0.25): starts at the rear, mid-swing lifted, ends at the front.
  EXPECT_NEAR(s[0].v[L1][0], 0.1 - 0.25, 1e-12);
  EXPECT_EQ(s[0].v[L1][3], 1);
  EXPECT_NEAR(s[12].v[L1][0], 0.1 - 0.25 * std::cos(kPi * 0.48), 1e-12);
  EXPECT_NEAR(s[12].v[L1][1], -0.2 + 0.3 * std::sin(kPi * 0.48), 1e-12);
  EXPECT_NEAR(s[12].v[L1][2], 1.0 - 0.4 * std::sin(kPi * 0.48), 1e-12);
  // Stance from p = 0.25: front to rear at constant speed, femur and tibia at their offsets.
  EXPECT_EQ(s[25].v[L1][3], 0);
  EXPECT_NEAR(s[25].v[L1][0], 0.1 + 0.25, 1e-12);
  EXPECT_NEAR(s[50].v[L1][0] - s[49].v[L1][0], -0.5 / 75, 1e-12);
  EXPECT_NEAR(s[55].v[L1][0], 0.1 + 0.5 * (0.5 - 0.4), 1e-9);  // 40 % through stance
  EXPECT_EQ(s[62].v[L1][1], -0.2);
  EXPECT_EQ(s[62].v[L1][2], 1.0);
  // R1 (tripod B, half a cycle later) swings for p in [0.5, 0.75).
  for (int k = 0; k <= 100; ++k) EXPECT_EQ(s[k].v[R1][3], (k >= 50 && k < 75) ? 1 : 0) << k;
  // Coxa range: stride peak to peak around the offset; femur above its offset only in swing.
  double lo = 1e9, hi = -1e9;
  for (const Sample& x : s) {
    lo = std::min(lo, x.v[L1][0]);
    hi = std::max(hi, x.v[L1][0]);
    if (x.v[L1][3] == 0) {
      EXPECT_EQ(x.v[L1][1], -0.2);
    }
  }
  EXPECT_NEAR(lo, 0.1 - 0.25, 1e-9);
  EXPECT_NEAR(hi, 0.1 + 0.25, 1e-9);
}

TEST(StdlibTripodGait, SideSignMirrorsTheCoxa) {
  TripodGait gait;
  Ports p(gait);
  p["left_sign"] = -1;
  gait.init();
  const std::vector<Sample> s = record(gait, p, 100, 0.01);
  for (const Sample& x : s) EXPECT_NEAR(x.v[0][0], -x.v[3][0], 1e-12);  // L1 against R2 (same tripod)
}

TEST(StdlibTripodGait, ExternalPhaseAndSavedState) {
  TripodGait gait;
  Ports p(gait);
  gait.init();
  p.connected("phase_in") = true;
  p["phase_in"] = 2 * kPi * 0.75 + 4 * kPi;  // p = 0.75: L1 in stance, R1 in swing
  gait.step(0, 0.01);
  EXPECT_EQ(p["L1_swing"], 0);
  EXPECT_EQ(p["R1_swing"], 1);
  EXPECT_NEAR(p["phase"], 2 * kPi * 0.75, 1e-9);

  TripodGait a, b;
  Ports pa(a), pb(b);
  pa["period"] = pb["period"] = 0.7;
  a.init();
  b.init();
  for (int k = 0; k < 33; ++k) a.step(k * 0.01, 0.01);
  std::stringstream state;
  a.saveState(state);
  b.loadState(state);
  for (int k = 33; k < 120; ++k) {
    a.step(k * 0.01, 0.01);
    b.step(k * 0.01, 0.01);
    ASSERT_EQ(pa["L2_coxa"], pb["L2_coxa"]);
  }
  p["duty"] = 1.0;
  EXPECT_THROW(gait.init(), std::invalid_argument);
}

}  // namespace
}  // namespace chitin::stdlib
