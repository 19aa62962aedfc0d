// The leg controllers with another number of legs or a gait pattern (shape
// parameters legs / pattern / phases): HopfCPG locks to the pattern's lags
// (measured from the oscillators' zero crossings), TripodGait swings the
// pattern's leg sets, StanceSwingReflex couples the neighbours of four legs,
// and shapes that do not fit are errors naming the parameter.
#include <cmath>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "../../stdlib/controllers/gait_patterns.h"
#include "../../stdlib/controllers/hopf_cpg.h"
#include "../../stdlib/controllers/stance_swing_reflex.h"
#include "../../stdlib/controllers/tripod_gait.h"
#include "controller_test_support.h"

namespace chitin::stdlib {
namespace {

using testing_support::Ports;

ShapeValue count(const std::string& name, int n) { return {name, ShapeKind::Count, double(n), {}, {}}; }
ShapeValue choice(const std::string& name, const std::string& text) { return {name, ShapeKind::Choice, 0, text, {}}; }
ShapeValue list(const std::string& name, std::vector<double> v) { return {name, ShapeKind::List, 0, {}, std::move(v)}; }

// Upward zero crossings of x_i (linear interpolation) after `settle` s, for
// `legs` oscillators stepped at dt until `until`.
std::vector<std::vector<double>> upCrossings(HopfCPG& cpg, Ports& p, int legs, double settle, double until,
                                             double dt) {
  std::vector<std::vector<double>> out(static_cast<std::size_t>(legs));
  std::vector<double> last(static_cast<std::size_t>(legs), 0);
  for (int k = 0; k * dt <= until + 1e-12; ++k) {
    cpg.step(k * dt, dt);  // the outputs written are the state at t = k dt
    for (int i = 0; i < legs; ++i) {
      const double x = p["x_" + std::to_string(i)];
      double& before = last[static_cast<std::size_t>(i)];
      if (k > 0 && k * dt > settle && before < 0 && x >= 0)
        out[static_cast<std::size_t>(i)].push_back((k - 1) * dt + dt * (-before) / (x - before));
      before = x;
    }
  }
  return out;
}

// The lag of leg i behind leg 0 in cycles, from the last crossings: the
// time from leg 0's crossing to leg i's next one, over the measured period.
double measuredLag(const std::vector<std::vector<double>>& crossings, int i) {
  const std::vector<double>& c0 = crossings[0];
  const std::vector<double>& ci = crossings[static_cast<std::size_t>(i)];
  const double t0 = c0[c0.size() - 3];
  const double period = (c0.back() - c0[c0.size() - 3]) / 2;
  for (double t : ci)
    if (t >= t0 - 1e-9) return std::fmod((t - t0) / period + 1e-9, 1.0) - 1e-9;
  return -1;
}

void expectLocksTo(const std::vector<ShapeValue>& shape, const std::vector<double>& lags) {
  HopfCPG cpg;
  Ports p(cpg, shape);
  const int legs = static_cast<int>(lags.size());
  p["frequency"] = 1.0;
  cpg.init();  // every oscillator starts at phase 0
  const auto crossings = upCrossings(cpg, p, legs, 20.0, 25.0, 1e-3);
  for (int i = 1; i < legs; ++i) {
    double d = measuredLag(crossings, i) - (lags[static_cast<std::size_t>(i)] - lags[0]);
    d -= std::round(d);  // a lag of 0.999 is a lag of 0
    EXPECT_NEAR(d, 0, 1e-3) << "leg " << legName(i) << " lags " << measuredLag(crossings, i) << " cycles";
  }
}

TEST(StdlibLegs, HopfQuadrupedTrotLocksDiagonalPairsInAntiphase) {
  // Hildebrand's trot: LF + RH together, RF + LH half a cycle later.
  expectLocksTo({count("legs", 4), choice("pattern", "trot")}, {0, 0.5, 0.5, 0});
}

TEST(StdlibLegs, HopfHexapodWaveLocksOneLegAfterTheOther) {
  // Wilson's wave gait: L3, L2, L1, then R3, R2, R1, a sixth of a cycle apart.
  expectLocksTo({choice("pattern", "wave")}, {1.0 / 3, 5.0 / 6, 1.0 / 6, 2.0 / 3, 0, 0.5});
}

TEST(StdlibLegs, HopfExplicitPhasesAndOtherQuadrupedPatterns) {
  expectLocksTo({count("legs", 4), list("phases", {0, 0.25, 0.5, 0.75})}, {0, 0.25, 0.5, 0.75});
  expectLocksTo({count("legs", 4), choice("pattern", "walk")}, {0, 0.5, 0.75, 0.25});
  expectLocksTo({count("legs", 4), choice("pattern", "bound")}, {0, 0, 0.5, 0.5});
}

TEST(StdlibLegs, HopfPatternNamesTheSameLagsAsTheNumericGait) {
  // pattern = tripod and the default gait = 1 run the same numbers.
  HopfCPG a, b;
  Ports pa(a), pb(b, {choice("pattern", "tripod")});
  EXPECT_EQ(pb.d.find("gait"), nullptr);  // a fixed pattern: no numeric gait, no psi_i
  EXPECT_EQ(pb.d.find("psi_0"), nullptr);
  a.init();
  b.init();
  for (int k = 0; k < 2000; ++k) a.step(k * 1e-3, 1e-3), b.step(k * 1e-3, 1e-3);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(pa["x_" + std::to_string(i)], pb["x_" + std::to_string(i)]) << i;
}

TEST(StdlibLegs, PortsFollowTheNumberOfLegs) {
  HopfCPG cpg;
  Ports p(cpg, {count("legs", 4), choice("pattern", "pace")});
  EXPECT_NE(p.d.find("x_3"), nullptr);
  EXPECT_EQ(p.d.find("x_4"), nullptr);
  EXPECT_NE(p.d.find("w_3_2"), nullptr);
  EXPECT_EQ(p.d.find("w_4_0"), nullptr);
  TripodGait gait;
  Ports g(gait, {count("legs", 4), choice("pattern", "trot")});
  EXPECT_NE(g.d.find("R2_coxa"), nullptr);
  EXPECT_EQ(g.d.find("L3_coxa"), nullptr);
  StanceSwingReflex reflex;
  Ports r(reflex, {count("legs", 8)});
  EXPECT_NE(r.d.find("R4_contact"), nullptr);
  EXPECT_EQ(r.d.find("L5_contact"), nullptr);
}

// The legs in swing at gait phase p (the clock), as a set of names.
std::set<std::string> swinging(TripodGait& gait, Ports& p, int legs, double phase, double period) {
  // Drive the clock through the external phase input.
  p.connected("phase_in") = true;
  p["phase_in"] = 2 * testing_support::kPi * phase;
  gait.step(0, period);
  std::set<std::string> out;
  for (int leg = 0; leg < legs; ++leg)
    if (p[legName(leg) + "_swing"] == 1) out.insert(legName(leg));
  return out;
}

TEST(StdlibLegs, TripodGaitWithQuadrupedPatternsSwingsThePatternsLegSets) {
  using Set = std::set<std::string>;
  struct Case {
    const char* pattern;
    Set early, late;  // in swing at p = 0.1 and at p = 0.6 (duty 0.5)
  };
  const Case cases[] = {
      {"trot", {"L1", "R2"}, {"R1", "L2"}},   // diagonal pairs
      {"pace", {"L1", "L2"}, {"R1", "R2"}},   // lateral pairs
      {"bound", {"L1", "R1"}, {"L2", "R2"}},  // fore pair, hind pair
  };
  for (const Case& c : cases) {
    TripodGait gait;
    Ports p(gait, {count("legs", 4), choice("pattern", c.pattern)});
    gait.init();
    EXPECT_EQ(swinging(gait, p, 4, 0.1, 1e-3), c.early) << c.pattern;
    EXPECT_EQ(swinging(gait, p, 4, 0.6, 1e-3), c.late) << c.pattern;
  }
  // The walk, duty 0.75: one leg in swing at a time, in the order LF, RH, RF, LH.
  TripodGait walk;
  Ports p(walk, {count("legs", 4), choice("pattern", "walk")});
  p["duty"] = 0.75;
  walk.init();
  EXPECT_EQ(swinging(walk, p, 4, 0.1, 1e-3), Set({"L1"}));
  EXPECT_EQ(swinging(walk, p, 4, 0.35, 1e-3), Set({"R2"}));
  EXPECT_EQ(swinging(walk, p, 4, 0.6, 1e-3), Set({"R1"}));
  EXPECT_EQ(swinging(walk, p, 4, 0.85, 1e-3), Set({"L2"}));
}

TEST(StdlibLegs, ReflexNeighboursOfFourLegs) {
  // Rule 1 with four legs: L1 in swing holds its posterior neighbour L2; L2 has none behind it.
  StanceSwingReflex r;
  Ports p(r, {count("legs", 4)});
  for (int leg = 0; leg < 4; ++leg) p[legName(leg) + "_contact"] = 1, p[legName(leg) + "_angle"] = 0;
  p["coordination"] = 1;
  r.init();
  p["L1_angle"] = -0.3;
  r.step(0, 0.01);
  ASSERT_EQ(p["L1_swing"], 1);
  p["L2_angle"] = p["R2_angle"] = -0.3;
  r.step(0.01, 0.01);
  EXPECT_EQ(p["L2_swing"], 0);
  EXPECT_EQ(p["R2_swing"], 1);
  EXPECT_NEAR(p["L2_pep"], -0.2, 1e-12);  // the hind legs have no posterior neighbour for rules 2 and 3
}

TEST(StdlibLegs, ShapesThatDoNotFitNameTheParameter) {
  auto fails = [](Controller& c, const std::vector<ShapeValue>& shape) -> std::string {
    Declarations d;
    try {
      declareShaped(c, shape, d);
    } catch (const ShapeError& e) {
      return e.parameter() + ": " + e.what();
    }
    return "";
  };
  HopfCPG h1, h2, h3, h4, h5;
  EXPECT_EQ(fails(h1, {count("legs", 4), choice("pattern", "tripod")}),
            "pattern: HopfCPG: pattern 'tripod' is for 6 legs, but legs = 4");
  EXPECT_EQ(fails(h2, {count("legs", 4)}),
            "legs: HopfCPG with legs = 4 needs a pattern or phases (the numeric gaits are for six legs)");
  EXPECT_EQ(fails(h3, {list("phases", {0, 0.5, 0.5})}),
            "phases: HopfCPG: phases gives 3 lags, but legs = 6 (one lag per leg, in cycles)");
  EXPECT_EQ(fails(h4, {count("legs", 4), list("phases", {0, 0.5, 1.5, 0})}),
            "phases: HopfCPG: every phase lag must be in [0, 1) cycles, got 1.500000");
  EXPECT_EQ(fails(h5, {choice("pattern", "gallop")}), "pattern: unknown pattern 'gallop' (known: trot, pace, "
                                                      "bound, walk, tripod, tetrapod, wave)");
  TripodGait t1, t2;
  EXPECT_EQ(fails(t1, {count("legs", 5)}), "legs: TripodGait: legs must be even (left and right legs), got 5");
  EXPECT_EQ(fails(t2, {count("legs", 14)}), "legs: 'legs' must be a whole number from 2 to 12");
}

TEST(StdlibLegs, QuadrupedSavedStateRoundTrip) {
  HopfCPG a, b;
  Ports pa(a, {count("legs", 4), choice("pattern", "trot")}), pb(b, {count("legs", 4), choice("pattern", "trot")});
  a.init();
  b.init();
  for (int k = 0; k < 500; ++k) a.step(k * 1e-3, 1e-3);
  std::stringstream s;
  a.saveState(s);
  b.loadState(s);
  for (int k = 500; k < 600; ++k) a.step(k * 1e-3, 1e-3), b.step(k * 1e-3, 1e-3);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(pa["x_" + std::to_string(i)], pb["x_" + std::to_string(i)]);
}

}  // namespace
}  // namespace chitin::stdlib
