// `chitin run` and `chitin dump --features` through the built binary.
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>

#include "model_test_support.h"

namespace chitin::model::test {
namespace {

struct Result {
  int status = -1;
  std::string output;  // stdout and stderr
};

Result sh(const std::string& command) {
  Result r;
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return r;
  char buffer[4096];
  std::size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) r.output.append(buffer, n);
  const int raw = ::pclose(pipe);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return r;
}

std::string chitin() { return std::string(CHITIN_BINARY_DIR) + "/chitin"; }
std::string pendulum() { return std::string(CHITIN_EXAMPLES_DIR) + "/pendulum/pendulum.chitin"; }

bool binaryExists() { return std::filesystem::exists(chitin()); }

// compiler/allocator/process_allocator.cpp: the command runs on mimalloc with
// huge pages preferred, and a user's MIMALLOC_LARGE_OS_PAGES still decides.
TEST(ChitinCommand, RunsOnMimallocWithHugePagesUnlessTheUserSaysNo) {
  if (!binaryExists()) GTEST_SKIP() << "chitin not built";
  if (std::string(CHITIN_PROCESS_ALLOCATOR) != "mimalloc") GTEST_SKIP() << "built without mimalloc";
  Result preferred = sh("MIMALLOC_VERBOSE=1 " + chitin() + " --version");
  ASSERT_EQ(preferred.status, 0) << preferred.output;
  EXPECT_NE(preferred.output.find("mimalloc: option 'large_os_pages': 1"), std::string::npos) << preferred.output;
  EXPECT_NE(preferred.output.find("chitin "), std::string::npos) << preferred.output;
  Result refused = sh("MIMALLOC_VERBOSE=1 MIMALLOC_LARGE_OS_PAGES=0 " + chitin() + " --version");
  ASSERT_EQ(refused.status, 0) << refused.output;
  EXPECT_NE(refused.output.find("mimalloc: option 'large_os_pages': 0"), std::string::npos) << refused.output;
}

TEST(ChitinCheck, TimePassesNamesEveryPassInOrder) {
  if (!binaryExists()) GTEST_SKIP() << "chitin not built";
  Result r = sh(chitin() + " check --time-passes " + pendulum());
  ASSERT_EQ(r.status, 0) << r.output;
  std::size_t at = r.output.find("pass times");
  ASSERT_NE(at, std::string::npos) << r.output;
  for (const char* pass : {"parse", "expand_includes", "evaluate_constants", "instantiate_templates", "bind_names",
                           "check_schema", "resolve_references", "model compiler", "total"}) {
    at = r.output.find(std::string("  ") + pass + " ", at);
    ASSERT_NE(at, std::string::npos) << pass << " missing or out of order:\n" << r.output;
  }
  // Without the flag, a clean file prints nothing.
  Result quiet = sh(chitin() + " check " + pendulum());
  EXPECT_EQ(quiet.status, 0);
  EXPECT_EQ(quiet.output, "");
}

// check has no side effects on the output folder: no log file, no folder, even
// where run would write; an existing log is a warning (run may be given --force).
TEST(ChitinCheck, WritesNothingAndWarnsOfAnExistingLog) {
  if (!binaryExists()) GTEST_SKIP() << "chitin not built";
  const std::string dir = freshDir("cli_check_writes_nothing");
  Result r = sh("cd " + dir + " && " + chitin() + " check " + pendulum() + " && " + chitin() + " check --out sub/logs " +
                pendulum());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output, "");
  EXPECT_TRUE(std::filesystem::is_empty(dir));

  std::ofstream(dir + "/pendulum.csv") << "t\n";
  r = sh("cd " + dir + " && " + chitin() + " check " + pendulum());
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("warning: log file 'pendulum.csv' exists: `chitin run` will not overwrite it"),
            std::string::npos)
      << r.output;
  r = sh("cd " + dir + " && " + chitin() + " check --force " + pendulum());
  EXPECT_EQ(r.output, "");
  r = sh("cd " + dir + " && " + chitin() + " run --backend=interp --duration 0.01 " + pendulum());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("error: log file 'pendulum.csv' exists"), std::string::npos) << r.output;
}

// check takes run's options: a --set that run rejects, check rejects.
TEST(ChitinCheck, TakesTheRunOptions) {
  if (!binaryExists()) GTEST_SKIP() << "chitin not built";
  Result r = sh(chitin() + " check " + pendulum() + " --set pendulum.arm.rod.mas=2kg");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("did you mean 'mass'?"), std::string::npos) << r.output;
  r = sh(chitin() + " check " + pendulum() + " --experiment nosuch");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("no EXPERIMENT named 'nosuch'"), std::string::npos) << r.output;
  r = sh(chitin() + " check " + pendulum() + " --duration 0.5 --seed 3 --set pendulum.arm.rod.mass=2kg");
  EXPECT_EQ(r.status, 0) << r.output;
  // An --out folder that cannot be made: the same message from both.
  for (const char* command : {" check", " run --backend=interp"}) {
    r = sh(chitin() + command + " " + pendulum() + " --out /dev/null/logs");
    EXPECT_EQ(r.status, 1) << command;
    EXPECT_NE(r.output.find("chitin: error: cannot use the output folder '/dev/null/logs': '/dev/null' is not a folder"),
              std::string::npos)
        << command << ": " << r.output;
  }
}

TEST(ChitinRun, RunsWritesLogsAndRefusesToOverwrite) {
  if (!binaryExists()) GTEST_SKIP() << "chitin not built";
  const std::string out = freshDir("cli_run");
  Result r = sh(chitin() + " run " + pendulum() + " --duration 0.5 --out " + out);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("simulated  0.5 s in 500 steps"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("real-time factor"), std::string::npos) << r.output;
  const Table t = readCsv(out + "/pendulum.csv");
  EXPECT_EQ(t.rows.size(), 501u);  // a row per ms, and t = 0
  EXPECT_NEAR(t.rows.back()[0], 0.5, 1e-9);

  r = sh(chitin() + " run " + pendulum() + " --duration 0.5 --out " + out);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("pendulum.csv' exists"), std::string::npos) << r.output;
  r = sh(chitin() + " run " + pendulum() + " --duration 0.5 --quiet --force --out " + out);
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output, "");
}

TEST(ChitinRun, SetTakesUnitsAndChangesThePhysics) {
  if (!binaryExists()) GTEST_SKIP() << "chitin not built";
  const std::string out = freshDir("cli_set");
  // Start at 20 deg instead of 5 deg.
  Result r = sh(chitin() + " run " + pendulum() + " --duration 0.01 --quiet --out " + out +
                " --set pendulum.arm.rod.initial=20deg");
  ASSERT_EQ(r.status, 0) << r.output;
  const Table t = readCsv(out + "/pendulum.csv");
  EXPECT_NEAR(t.rows.front()[1], 20 * M_PI / 180, 1e-12);
}

TEST(ChitinRun, SetRejectsBadPathsUnitsAndReadOnlyFeatures) {
  if (!binaryExists()) GTEST_SKIP() << "chitin not built";
  const std::string base = chitin() + " run " + pendulum() + " --duration 0.01 --quiet --out " + freshDir("cli_bad");
  Result r = sh(base + " --set pendulum.arm.rod.Joint_Angle=1");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("is read-only state"), std::string::npos) << r.output;
  r = sh(base + " --set pendulum.arm.rod.mass=2m");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("unit mismatch"), std::string::npos) << r.output;
  r = sh(base + " --set pendulum.arm.rod.mas=2kg");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("did you mean 'mass'?"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("<command line>:1:1"), std::string::npos) << r.output;
  r = sh(base + " --set nonsense");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("PATH=VALUE"), std::string::npos) << r.output;
}

TEST(ChitinRun, TerminationSignalEndsTheRunWithTheLogFlushed) {
  if (!binaryExists()) GTEST_SKIP() << "chitin not built";
  const std::string out = freshDir("cli_signal");
  // A long run, stopped half a second after its log appeared (the interpreter:
  // a cold JIT compile could take longer than that before the first step).
  const std::string cmd = "( " + chitin() + " run --backend=interp " + pendulum() + " --duration 1e5 --out " + out +
                          " & pid=$!; for i in $(seq 100); do [ -s " + out +
                          "/pendulum.csv ] && break; sleep 0.1; done; sleep 0.5; kill -TERM $pid; wait $pid )";
  Result r = sh(cmd);
  EXPECT_EQ(r.status, 143) << r.output;  // 128 + SIGTERM: not a complete run
  EXPECT_NE(r.output.find("interrupted"), std::string::npos) << r.output;
  const Table t = readCsv(out + "/pendulum.csv");
  ASSERT_GT(t.rows.size(), 10u);
  EXPECT_LT(t.rows.back()[0], 1e5);
}

TEST(ChitinDump, FeaturesListPathsWithTypeUnitAndAccess) {
  if (!binaryExists()) GTEST_SKIP() << "chitin not built";
  Result r = sh(chitin() + " dump --features " + pendulum());
  ASSERT_EQ(r.status, 0) << r.output;
  auto has = [&](const std::string& path, const std::string& rest) {
    for (std::size_t at = r.output.find(path + " "); at != std::string::npos; at = r.output.find(path + " ", at + 1)) {
      const std::size_t eol = r.output.find('\n', at);
      std::string line = r.output.substr(at, eol - at);
      std::string squeezed;
      for (char ch : line)
        if (!(ch == ' ' && !squeezed.empty() && squeezed.back() == ' ')) squeezed += ch;
      if (squeezed == path + " " + rest) return true;
    }
    return false;
  };
  EXPECT_TRUE(has("pendulum.arm.rod.Joint_Angle", "scalar rad read-only")) << r.output;
  EXPECT_TRUE(has("pendulum.arm.rod.Joint_GoalAngle", "scalar rad input")) << r.output;
  EXPECT_TRUE(has("pendulum.arm.rod.mass", "scalar kg parameter")) << r.output;
  EXPECT_TRUE(has("pendulum.pivot.Body_Orientation", "quaternion 1 read-only")) << r.output;
  EXPECT_TRUE(has("swing.timestep", "scalar s parameter")) << r.output;
}

}  // namespace
}  // namespace chitin::model::test
