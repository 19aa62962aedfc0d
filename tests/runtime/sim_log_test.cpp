// Logs: sampling interval and count, CSV header and values, MAT files read
// back through matio, and the refusal to overwrite existing files.
#include <matio.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "chitin/model_builder.h"
#include "chitin/sim/simulation.h"

namespace chitin::sim {
namespace {

// A fresh path in the test temp directory (removed first, so reruns start clean).
std::string freshPath(const std::string& name) {
  const std::string path = ::testing::TempDir() + "chitin_sim_" + std::to_string(::getpid()) + "_" + name;
  std::remove(path.c_str());
  return path;
}

std::vector<std::string> readLines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<double> parseRow(const std::string& line) {
  std::vector<double> values;
  std::stringstream stream(line);
  for (std::string cell; std::getline(stream, cell, ',');) values.push_back(std::stod(cell));
  return values;
}

// Fixed-base one-link arm under a position servo (gravity along the joint axis).
struct ArmSetup {
  Model model;
  SimulationSpec spec;
  LogSpec log;
};

ArmSetup armWithLog(const std::string& file, LogFormat format, int interval) {
  ModelBuilder builder;
  RobotSpec robot;
  robot.name = "arm";
  robot.base = BaseType::Fixed;
  const int base = builder.addRobot(robot);
  LinkSpec link;
  link.name = "link";
  link.parent = base;
  link.inertial.com = Vec3(0.2, 0, 0);
  builder.addLink(link);
  ArmSetup setup{builder.build(), {}, {}};
  setup.spec.actuators.push_back({"servo", "PositionServo", 1, {2.0, 0.4, 5.0}});
  setup.log.file = file;
  setup.log.format = format;
  setup.log.interval = interval;
  auto joint = [&](const char* name) { return *resolveModelFeature(setup.model, ObjectKind::Body, 1, name); };
  setup.log.signals.push_back({joint("Joint_Angle"), "arm.link.Joint_Angle", "rad"});
  setup.log.signals.push_back({joint("Body_Position"), "arm.link.Body_Position", "m"});
  setup.log.signals.push_back({joint("Body_Orientation"), "arm.link.Body_Orientation", "1"});
  setup.log.signals.push_back({*resolveInstanceFeature(setup.spec, ClassRegistry::builtin(), ObjectKind::Actuator, 0,
                                                       "torque"),
                               "arm.servo.torque", "N m"});
  setup.spec.logs.push_back(setup.log);
  return setup;
}

constexpr double kGoal = 0.8;

void setGoal(Simulation& sim) {
  sim.write(*resolveModelFeature(sim.model(), ObjectKind::Joint, 1, "Joint_GoalAngle"), &kGoal);
}

TEST(SimLog, SamplesEveryIntervalTicksIncludingTimeZero) {
  const std::string path = freshPath("interval.csv");
  ArmSetup setup = armWithLog(path, LogFormat::Csv, 5);
  {
    Simulation sim(setup.model, setup.spec);
    setGoal(sim);
    const RunSummary summary = sim.run(0.1);  // 100 ticks of 1 ms
    EXPECT_EQ(summary.steps, 100);
    EXPECT_EQ(sim.log(0).rowCount(), 21u);
  }
  const std::vector<std::string> lines = readLines(path);
  ASSERT_EQ(lines.size(), 22u);  // header + samples at ticks 0, 5, ..., 100
  for (std::size_t r = 1; r < lines.size(); ++r)
    EXPECT_NEAR(parseRow(lines[r])[0], 0.005 * static_cast<double>(r - 1), 1e-12) << lines[r];
  std::remove(path.c_str());
}

TEST(SimLog, CsvHasUnitsInTheHeaderAndTheFeatureValues) {
  const std::string path = freshPath("values.csv");
  ArmSetup setup = armWithLog(path, LogFormat::Csv, 1);
  std::vector<double> last(12);
  {
    Simulation sim(setup.model, setup.spec);
    setGoal(sim);
    sim.run(0.5);
    last[0] = sim.data().time;
    int column = 1;
    for (const LogSignal& s : setup.log.signals) {
      sim.read(s.feature, last.data() + column);
      column += s.feature.width();
    }
  }
  const std::vector<std::string> lines = readLines(path);
  ASSERT_EQ(lines.size(), 502u);
  EXPECT_EQ(lines[0],
            "time [s],arm.link.Joint_Angle [rad],arm.link.Body_Position.x [m],arm.link.Body_Position.y [m],"
            "arm.link.Body_Position.z [m],arm.link.Body_Orientation.w [1],arm.link.Body_Orientation.x [1],"
            "arm.link.Body_Orientation.y [1],arm.link.Body_Orientation.z [1],arm.servo.torque [N m]");
  const std::vector<double> first = parseRow(lines[1]);
  ASSERT_EQ(first.size(), 10u);
  EXPECT_EQ(first[0], 0.0);
  EXPECT_EQ(first[1], 0.0);   // starts at rest at q = 0
  EXPECT_EQ(first[5], 1.0);   // identity orientation
  const std::vector<double> final_row = parseRow(lines.back());
  ASSERT_EQ(final_row.size(), 10u);
  for (int c = 0; c < 10; ++c) EXPECT_EQ(final_row[c], last[c]) << "column " << c;  // exact round trip
  EXPECT_GT(final_row[1], 0.5 * kGoal);  // the servo moved the arm
  // Orientation is a rotation about z by the joint angle.
  EXPECT_NEAR(final_row[8], std::sin(final_row[1] / 2), 1e-12);
}

// Reads a cell array of strings written by the MAT writer.
std::vector<std::string> readStringCell(mat_t* file, const char* name) {
  std::vector<std::string> out;
  matvar_t* var = Mat_VarRead(file, name);
  if (!var) return out;
  EXPECT_EQ(var->class_type, MAT_C_CELL);
  const std::size_t n = var->dims[0] * var->dims[1];
  for (std::size_t i = 0; i < n; ++i) {
    matvar_t* cell = Mat_VarGetCell(var, static_cast<int>(i));
    out.emplace_back(static_cast<const char*>(cell->data), cell->dims[1]);
  }
  Mat_VarFree(var);
  return out;
}

TEST(SimLog, MatFileReadsBackThroughMatio) {
  const std::string mat_path = freshPath("values.mat");
  const std::string csv_path = freshPath("values_ref.csv");
  ArmSetup setup = armWithLog(mat_path, LogFormat::Mat, 4);
  LogSpec csv = setup.log;  // the same signals as CSV, to compare against
  csv.file = csv_path;
  csv.format = LogFormat::Csv;
  setup.spec.logs.push_back(csv);
  {
    Simulation sim(setup.model, setup.spec);
    setGoal(sim);
    sim.run(0.2);
    sim.finish();
  }
  mat_t* file = Mat_Open(mat_path.c_str(), MAT_ACC_RDONLY);
  ASSERT_NE(file, nullptr);
  matvar_t* data = Mat_VarRead(file, "data");
  ASSERT_NE(data, nullptr);
  EXPECT_EQ(data->class_type, MAT_C_DOUBLE);
  ASSERT_EQ(data->rank, 2);
  const std::size_t rows = data->dims[0], cols = data->dims[1];
  EXPECT_EQ(rows, 51u);  // ticks 0, 4, ..., 200
  EXPECT_EQ(cols, 10u);
  const std::vector<std::string> lines = readLines(csv_path);
  ASSERT_EQ(lines.size(), rows + 1);
  const double* values = static_cast<const double*>(data->data);
  for (std::size_t r = 0; r < rows; ++r) {
    const std::vector<double> expected = parseRow(lines[r + 1]);
    for (std::size_t c = 0; c < cols; ++c) EXPECT_EQ(values[c * rows + r], expected[c]) << r << "," << c;
  }
  EXPECT_NEAR(values[rows - 1], 0.2, 1e-12);  // last time stamp (column 0, column-major)
  Mat_VarFree(data);
  const std::vector<std::string> names = readStringCell(file, "columns");
  const std::vector<std::string> units = readStringCell(file, "units");
  Mat_Close(file);
  ASSERT_EQ(names.size(), 10u);
  ASSERT_EQ(units.size(), 10u);
  EXPECT_EQ(names[0], "time");
  EXPECT_EQ(units[0], "s");
  EXPECT_EQ(names[1], "arm.link.Joint_Angle");
  EXPECT_EQ(units[1], "rad");
  EXPECT_EQ(names[4], "arm.link.Body_Position.z");
  EXPECT_EQ(names[5], "arm.link.Body_Orientation.w");
  EXPECT_EQ(units[9], "N m");
  std::remove(mat_path.c_str());
  std::remove(csv_path.c_str());
}

TEST(SimLog, ExistingFilesAreNotOverwrittenWithoutForce) {
  for (LogFormat format : {LogFormat::Csv, LogFormat::Mat}) {
    const std::string path = freshPath(format == LogFormat::Csv ? "keep.csv" : "keep.mat");
    {
      std::ofstream out(path);
      out << "precious\n";
    }
    ArmSetup setup = armWithLog(path, format, 1);
    try {
      Simulation sim(setup.model, setup.spec);
      FAIL() << "overwrote " << path;
    } catch (const LogError& e) {
      EXPECT_NE(std::string(e.what()).find("already exists"), std::string::npos) << e.what();
    }
    ASSERT_EQ(readLines(path), std::vector<std::string>{"precious"});
    setup.spec.logs[0].force = true;
    {
      Simulation sim(setup.model, setup.spec);
      sim.run(0.01);
    }
    EXPECT_NE(readLines(path), std::vector<std::string>{"precious"});
    std::remove(path.c_str());
  }
}

TEST(SimLog, AnInvalidSpecCreatesNoFile) {
  const std::string good = freshPath("good.csv");
  ArmSetup setup = armWithLog(good, LogFormat::Csv, 1);
  LogSpec bad = setup.log;
  bad.file = freshPath("bad.csv");
  bad.interval = 0;
  setup.spec.logs.push_back(bad);
  EXPECT_THROW(Simulation(setup.model, setup.spec), SimulationError);
  EXPECT_FALSE(std::ifstream(good).good());
  EXPECT_FALSE(std::ifstream(bad.file).good());
}

}  // namespace
}  // namespace chitin::sim
