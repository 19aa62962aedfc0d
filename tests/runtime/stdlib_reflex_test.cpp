// StanceSwingReflex: transitions on the PEP threshold and on foot contact,
// goal angles, Cruse's rule 1 (a swing delays the posterior lift-off), rules
// 2 and 3 (earlier lift-off of the anterior leg), saved state.
#include <sstream>

#include <gtest/gtest.h>

#include "../../stdlib/controllers/stance_swing_reflex.h"
#include "controller_test_support.h"

namespace chitin::stdlib {
namespace {

using testing_support::Ports;
using testing_support::kPi;
using testing_support::writeTempFile;

const char* const kLegs[] = {"L1", "R1", "L2", "R2", "L3", "R3"};

// Every foot on the ground at mid-stroke.
void standing(Ports& p) {
  for (const char* leg : kLegs) {
    p[std::string(leg) + "_contact"] = 1;
    p[std::string(leg) + "_angle"] = 0;
  }
}

constexpr double dt = 0.01;

TEST(StdlibReflex, StateMachineOnThresholdAndContact) {
  StanceSwingReflex r;
  Ports p(r);
  standing(p);
  r.init();
  int k = 0;
  r.step(k * dt, dt), ++k;
  EXPECT_EQ(p["L1_swing"], 0);
  EXPECT_EQ(p["L1_coxa"], 0);
  r.step(k * dt, dt), ++k;
  EXPECT_NEAR(p["L1_coxa"], -0.5 * dt, 1e-12);  // stance: the goal moves back at stance_speed
  EXPECT_EQ(p["L1_femur"], 0);

  p["L1_angle"] = -0.19;  // not yet at the PEP (-0.2)
  r.step(k * dt, dt), ++k;
  EXPECT_EQ(p["L1_swing"], 0);
  p["L1_angle"] = -0.21;  // past the PEP: lift-off
  r.step(k * dt, dt), ++k;
  EXPECT_EQ(p["L1_swing"], 1);
  EXPECT_NEAR(p["L1_coxa"], -0.21, 1e-12);
  EXPECT_EQ(p["L1_femur"], 0.3);  // raised
  EXPECT_EQ(p["R1_swing"], 0);    // the other legs are untouched

  // The contact at lift-off is ignored for min_swing = 0.05 s.
  for (int m = 0; m < 4; ++m, ++k) {
    r.step(k * dt, dt);
    EXPECT_EQ(p["L1_swing"], 1) << m;
  }
  p["L1_contact"] = 0;
  r.step(k * dt, dt), ++k;
  EXPECT_EQ(p["L1_swing"], 1);
  EXPECT_NEAR(p["L1_coxa"], -0.21 + 5 * 3 * dt, 1e-12);  // swing: forward at swing_speed
  p["L1_angle"] = 0.16;                                  // within lower_margin of the AEP: lower the foot
  r.step(k * dt, dt), ++k;
  EXPECT_EQ(p["L1_femur"], 0);
  EXPECT_EQ(p["L1_swing"], 1);
  p["L1_contact"] = 0.7;  // touch-down
  p["L1_angle"] = 0.18;
  r.step(k * dt, dt), ++k;
  EXPECT_EQ(p["L1_swing"], 0);
  EXPECT_NEAR(p["L1_coxa"], 0.18, 1e-12);
  r.step(k * dt, dt), ++k;
  EXPECT_NEAR(p["L1_coxa"], 0.18 - 0.5 * dt, 1e-12);
}

TEST(StdlibReflex, SideSignMirrorsAnglesAndGoals) {
  StanceSwingReflex r;
  Ports p(r);
  standing(p);
  p["right_sign"] = -1;
  r.init();
  p["R2_angle"] = 0.25;  // q = -0.25: past the PEP on a mirrored leg
  r.step(0, dt);
  EXPECT_EQ(p["R2_swing"], 1);
  EXPECT_NEAR(p["R2_coxa"], 0.25, 1e-12);
  r.step(dt, dt);
  EXPECT_NEAR(p["R2_coxa"], 0.25 - 3 * dt, 1e-12);  // protraction = decreasing angle
}

// Returns the invocation at which L2 lifts off when L1 passes the PEP at
// invocation 1, L2 at invocation `l2_at`, and L1 touches down at invocation 20.
int l2LiftOff(double coordination, int l2_at) {
  StanceSwingReflex r;
  Ports p(r);
  standing(p);
  p["coordination"] = coordination;
  r.init();
  int lift = -1;
  for (int k = 0; k < 40; ++k) {
    if (k == 1) p["L1_angle"] = -0.3;
    if (k == l2_at) p["L2_angle"] = -0.3;
    if (k == 2) p["L1_contact"] = 0;
    if (k == 20) {
      p["L1_contact"] = 1;
      p["L1_angle"] = 0.2;
    }
    r.step(k * dt, dt);
    if (k == 19) {
      EXPECT_EQ(p["L1_swing"], 1);
    }
    if (k == 20) {
      EXPECT_EQ(p["L1_swing"], 0);
    }
    if (lift < 0 && p["L2_swing"] == 1) lift = k;
  }
  return lift;
}

TEST(StdlibReflex, CruseRule1DelaysThePosteriorSwing) {
  EXPECT_EQ(l2LiftOff(0, 3), 3);   // uncoordinated: L2 lifts off when it reaches its PEP
  EXPECT_EQ(l2LiftOff(1, 3), 20);  // rule 1: only once L1 is back in stance
  EXPECT_EQ(l2LiftOff(0, 1), 1);   // both at their PEP together: both lift off...
  EXPECT_EQ(l2LiftOff(1, 1), 20);  // ...unless rule 1 holds the posterior leg
}

TEST(StdlibReflex, CruseRule1DoesNotGateOtherLegs) {
  StanceSwingReflex r;
  Ports p(r);
  standing(p);
  p["coordination"] = 1;
  r.init();
  p["L2_angle"] = -0.3;  // L2 swings...
  r.step(0, dt);
  ASSERT_EQ(p["L2_swing"], 1);
  p["L3_angle"] = p["L1_angle"] = p["R3_angle"] = -0.3;
  r.step(dt, dt);
  EXPECT_EQ(p["L3_swing"], 0);  // ...which holds its posterior neighbour L3 in stance,
  EXPECT_EQ(p["L1_swing"], 1);  // but not its anterior neighbour
  EXPECT_EQ(p["R3_swing"], 1);  // nor the other side
  EXPECT_NEAR(p["L3_coxa"], -0.5 * dt, 1e-12);  // L3's stance goal keeps moving back
}

TEST(StdlibReflex, CruseRules2And3RaiseTheAnteriorPep) {
  StanceSwingReflex r;
  Ports p(r);
  standing(p);
  p["coordination"] = 1;
  p["rule3_gain"] = 0;  // rule 2 alone first
  r.init();
  int k = 0;
  // L2 swings, then touches down at k = 10.
  p["L2_angle"] = -0.3;
  r.step(k * dt, dt), ++k;
  p["L2_contact"] = 0;
  for (; k < 10; ++k) r.step(k * dt, dt);
  p["L2_contact"] = 1;
  p["L2_angle"] = 0.2;
  r.step(k * dt, dt), ++k;  // touch-down at t = 0.1
  ASSERT_EQ(p["L2_swing"], 0);
  r.step(k * dt, dt), ++k;
  EXPECT_NEAR(p["L1_pep"], -0.2 + 0.1, 1e-12);  // rule 2: L1 may lift off 0.1 rad earlier
  p["L1_angle"] = -0.15;                        // between pep and the raised pep
  r.step(k * dt, dt), ++k;
  EXPECT_EQ(p["L1_swing"], 1);
  for (; k < 25; ++k) r.step(k * dt, dt);
  EXPECT_NEAR(p["L1_pep"], -0.2, 1e-12);  // after rule2_duration the shift is gone

  // Rule 3 alone: L1's PEP rises with L2's progress through its stance.
  StanceSwingReflex r3;
  Ports p3(r3);
  standing(p3);
  p3["coordination"] = 1;
  p3["rule2_shift"] = 0;
  p3["rule3_gain"] = 0.2;
  r3.init();
  p3["L2_angle"] = 0.2;  // at the AEP: progress 0
  r3.step(0, dt);
  EXPECT_NEAR(p3["L1_pep"], -0.2, 1e-12);
  p3["L2_angle"] = 0.0;  // halfway
  r3.step(dt, dt);
  EXPECT_NEAR(p3["L1_pep"], -0.2 + 0.2 * 0.5, 1e-12);
  p3["L2_angle"] = -0.19;  // nearly at the PEP
  r3.step(2 * dt, dt);
  EXPECT_NEAR(p3["L1_pep"], -0.2 + 0.2 * 0.975, 1e-12);
  EXPECT_NEAR(p3["L3_pep"], -0.2, 1e-12);  // L3 has no posterior neighbour
  // Without coordination nothing moves the PEP.
  p3["coordination"] = 0;
  r3.step(3 * dt, dt);
  EXPECT_NEAR(p3["L1_pep"], -0.2, 1e-12);
}

TEST(StdlibReflex, SavedStateRoundTrip) {
  StanceSwingReflex a, b;
  Ports pa(a), pb(b);
  standing(pa);
  standing(pb);
  a.init();
  b.init();
  pa["L3_angle"] = -0.3;
  pa["L3_contact"] = pb["L3_contact"] = 0;  // L3 lifts off and keeps searching for the ground
  for (int k = 0; k < 5; ++k) a.step(k * dt, dt);
  std::stringstream state;
  a.saveState(state);
  b.loadState(state);
  pb["L3_angle"] = -0.3;
  for (int k = 5; k < 30; ++k) {
    a.step(k * dt, dt);
    b.step(k * dt, dt);
    for (const char* leg : kLegs) {
      ASSERT_EQ(pa[std::string(leg) + "_coxa"], pb[std::string(leg) + "_coxa"]);
      ASSERT_EQ(pa[std::string(leg) + "_swing"], pb[std::string(leg) + "_swing"]);
    }
  }
  EXPECT_EQ(pa["L3_swing"], 1);
  std::stringstream junk("StanceSwingReflex 1 1 0 0");
  EXPECT_THROW(b.loadState(junk), std::runtime_error);
}

}  // namespace
}  // namespace chitin::stdlib
