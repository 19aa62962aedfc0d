// SineGenerator (amplitude, frequency, phase continuity, saved state) and
// TrajectoryPlayer (linear interpolation, hold, loop, CSV errors).
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "../../stdlib/controllers/sine_generator.h"
#include "controller_test_support.h"

namespace chitin::stdlib {
namespace {

using testing_support::Ports;
using testing_support::kPi;
using testing_support::writeTempFile;

TEST(StdlibSine, AmplitudeFrequencyPhaseOffset) {
  SineGenerator sine;
  Ports p(sine);
  p["amplitude"] = 0.5;
  p["frequency"] = 2.0;
  p["phase"] = 0.3;
  p["offset"] = 0.1;
  sine.init();
  const double period = 1e-3;
  double max_y = -1e9, min_y = 1e9;
  for (int k = 0; k <= 2000; ++k) {
    const double t = k * period;
    sine.step(t, period);
    EXPECT_NEAR(p["y"], 0.1 + 0.5 * std::sin(2 * kPi * 2.0 * t + 0.3), 1e-9) << "t = " << t;
    EXPECT_NEAR(p["dy"], 0.5 * 2 * kPi * 2.0 * std::cos(2 * kPi * 2.0 * t + 0.3), 1e-7);
    max_y = std::max(max_y, p["y"]);
    min_y = std::min(min_y, p["y"]);
  }
  EXPECT_NEAR(max_y, 0.6, 1e-4);
  EXPECT_NEAR(min_y, -0.4, 1e-4);
}

TEST(StdlibSine, FrequencyChangeKeepsTheSignalContinuous) {
  SineGenerator sine;
  Ports p(sine);
  sine.init();
  const double period = 1e-3;
  double last = 0;
  for (int k = 0; k <= 3000; ++k) {
    if (k == 1234) p["frequency"] = 3.0;
    sine.step(k * period, period);
    if (k > 0) {
      EXPECT_LT(std::abs(p["y"] - last), 2 * kPi * 3.0 * period * 1.01) << "k = " << k;
    }
    last = p["y"];
  }
}

TEST(StdlibSine, SavedStateContinuesTheWave) {
  SineGenerator a, b;
  Ports pa(a), pb(b);
  pa["frequency"] = pb["frequency"] = 1.7;
  a.init();
  b.init();
  const double period = 1e-2;
  for (int k = 0; k < 37; ++k) a.step(k * period, period);
  std::stringstream state;
  a.saveState(state);
  b.loadState(state);
  for (int k = 37; k < 60; ++k) {
    a.step(k * period, period);
    b.step(k * period, period);
    EXPECT_DOUBLE_EQ(pa["y"], pb["y"]);
  }
  std::stringstream junk("Hopf 1 0");
  EXPECT_THROW(b.loadState(junk), std::runtime_error);
}

TEST(StdlibTrajectory, InterpolatesLinearlyAndHolds) {
  const std::string path = writeTempFile("traj.csv",
                                     "# a test trajectory\n"
                                     "time,knee,hip\n"
                                     "0, 0, 10\n"
                                     "1, 2, 20\n"
                                     "\n"
                                     "3, -2, 30\n");
  TrajectoryPlayer traj;
  Ports p(traj);
  traj.setFile(path);
  traj.init();
  traj.step(0.5, 0.01);
  EXPECT_DOUBLE_EQ(p["y"], 1.0);
  EXPECT_DOUBLE_EQ(p["dy"], 2.0);
  traj.step(2.0, 0.01);
  EXPECT_DOUBLE_EQ(p["y"], 0.0);
  EXPECT_DOUBLE_EQ(p["dy"], -2.0);
  traj.step(1.0, 0.01);  // exactly on a sample
  EXPECT_DOUBLE_EQ(p["y"], 2.0);
  traj.step(7.0, 0.01);  // after the end: hold the last value
  EXPECT_DOUBLE_EQ(p["y"], -2.0);
  EXPECT_DOUBLE_EQ(p["dy"], 0.0);

  // Second value column, scaled, offset in time, looping.
  p["column"] = 2;
  p["scale"] = 0.5;
  p["offset"] = 1;
  p["time_offset"] = 1;
  p["loop"] = 1;
  traj.init();
  traj.step(0.5, 0.01);  // tau = -0.5: before the start, hold the first value
  EXPECT_DOUBLE_EQ(p["y"], 1 + 0.5 * 10);
  traj.step(3.0, 0.01);  // tau = 2
  EXPECT_DOUBLE_EQ(p["y"], 1 + 0.5 * 25);
  traj.step(6.0, 0.01);  // tau = 5 -> 2 after one loop of 3 s
  EXPECT_NEAR(p["y"], 1 + 0.5 * 25, 1e-12);
  std::remove(path.c_str());
}

std::string initError(const std::string& text, double column = 1) {
  const std::string path = writeTempFile("bad.csv", text);
  TrajectoryPlayer traj;
  Ports p(traj);
  p["column"] = column;
  traj.setFile(path);
  try {
    traj.init();
  } catch (const std::exception& e) {
    std::remove(path.c_str());
    return std::string(e.what()).replace(0, path.size(), "FILE");
  }
  std::remove(path.c_str());
  return "no error";
}

TEST(StdlibTrajectory, BadFilesNameTheFileAndLine) {
  EXPECT_EQ(initError("0,1\n1,x\n"), "FILE:2: field 2 ('x') is not a number");
  EXPECT_EQ(initError("t,v\n0,1\n# c\n1,2,3\n"), "FILE:4: 3 columns, but line 2 has 2");
  EXPECT_EQ(initError("0,1\n2,1\n1,5\n").substr(0, 22), "FILE:3: time 1.000000 ");
  EXPECT_EQ(initError("0,1\n"), "FILE: a trajectory needs at least 2 rows, found 1");
  EXPECT_EQ(initError("0\n1\n"), "FILE:1: expected at least 2 columns, found 1");
  EXPECT_EQ(initError("0,1\n1,2\n", 2), "FILE:1: no value column 2 (the file has 1)");
  TrajectoryPlayer traj;
  Ports p(traj);
  traj.setFile("/nonexistent/dir/walk.csv");
  try {
    traj.init();
    FAIL() << "no error for a missing file";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "cannot open trajectory file '/nonexistent/dir/walk.csv'");
  }
}

}  // namespace
}  // namespace chitin::stdlib
