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
                           "check_schema", "resolve_references", "total"}) {
    at = r.output.find(std::string("  ") + pass + " ", at);
    ASSERT_NE(at, std::string::npos) << pass << " missing or out of order:\n" << r.output;
  }
  // Without the flag, a clean file prints nothing.
  Result quiet = sh(chitin() + " check " + pendulum());
  EXPECT_EQ(quiet.status, 0);
  EXPECT_EQ(quiet.output, "");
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
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("interrupted"), std::string::npos) << r.output;
  const Table t = readCsv(out + "/pendulum.csv");
  ASSERT_GT(t.rows.size(), 10u);
  EXPECT_LT(t.rows.back()[0], 1e5);
}

// Issue 11: command-line times take units as the language does.
TEST(ChitinRun, DurationTakesUnitsAsTheLanguageDoes) {
  if (!binaryExists()) GTEST_SKIP() << "chitin not built";
  const std::string base = chitin() + " run --backend=interp " + pendulum() + " --force --out " + freshDir("cli_units");
  for (const char* duration : {"0.5s", "'0.5 s'", "500ms", "0.5", "500000us"}) {
    Result r = sh(base + " --duration " + duration);
    ASSERT_EQ(r.status, 0) << duration << "\n" << r.output;
    EXPECT_NE(r.output.find("simulated  0.5 s in 500 steps"), std::string::npos) << duration << "\n" << r.output;
  }
  Result r = sh(base + " --duration 2m");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("'2m' is not a time (its unit is m)"), std::string::npos) << r.output;
  r = sh(base + " --duration 2parsec");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("'2parsec' is not a time"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("Could not convert"), std::string::npos) << r.output;
}

// The README's own commands with --duration 2s.
TEST(ChitinRun, TheReadmeCommandsWithUnitsRun) {
  if (!binaryExists()) GTEST_SKIP() << "chitin not built";
  const std::string out = freshDir("cli_readme");
  const std::string hexapod = std::string(CHITIN_EXAMPLES_DIR) + "/hexapod/hexapod.chitin";
  Result r = sh(chitin() + " run " + hexapod + " --duration 2s --set simplebot.base.mass=1.2kg --seed 7 --out " + out);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("simulated  2 s in 8000 steps"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("seed 7"), std::string::npos) << r.output;
}

// Issue 17: --duration inf runs until interrupted; durations that do not fit are errors.
TEST(ChitinRun, InfiniteDurationRunsUntilInterrupted) {
  if (!binaryExists()) GTEST_SKIP() << "chitin not built";
  const std::string out = freshDir("cli_inf");
  const std::string cmd = "( " + chitin() + " run --backend=interp " + pendulum() + " --duration inf --out " + out +
                          " & pid=$!; for i in $(seq 100); do [ -s " + out +
                          "/pendulum.csv ] && break; sleep 0.1; done; sleep 0.3; kill -INT $pid; wait $pid )";
  Result r = sh(cmd);
  EXPECT_NE(r.output.find(", until interrupted"), std::string::npos) << r.output;
  const Table t = readCsv(out + "/pendulum.csv");
  EXPECT_GT(t.rows.size(), 10u);

  const std::string base = chitin() + " run --backend=interp " + pendulum() + " --quiet --out " + out;
  r = sh(base + " --duration 1e300");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("--duration: the duration (1e+300 s) is more than 9007199254740992 time steps"),
            std::string::npos)
      << r.output;
  r = sh(base + " --duration 0.1ms");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("is shorter than one time step (0.001 s)"), std::string::npos) << r.output;
}

TEST(ChitinRun, SeedIsAWholeNumberUpTo2To64) {
  if (!binaryExists()) GTEST_SKIP() << "chitin not built";
  const std::string base = chitin() + " run --backend=interp " + pendulum() + " --duration 0.01 --force --out " +
                           freshDir("cli_seed");
  Result r = sh(base + " --seed 18446744073709551615");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("seed 18446744073709551615"), std::string::npos) << r.output;
  for (const char* bad : {"-1", "0.5", "1e19", "18446744073709551616"}) {
    r = sh(base + " --seed " + bad);
    EXPECT_NE(r.status, 0) << bad;
    EXPECT_NE(r.output.find(std::string("'") + bad + "' is not a seed: a whole number from 0 to 18446744073709551615"),
              std::string::npos)
        << bad << "\n"
        << r.output;
  }
}

// Issue 17: the main file must be a regular file, checked before reading.
TEST(ChitinCheck, MainFileMustBeARegularFile) {
  if (!binaryExists()) GTEST_SKIP() << "chitin not built";
  const std::string dir = freshDir("cli_special");
  Result r = sh("timeout 20 " + chitin() + " check /dev/zero");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("'/dev/zero' is a character device, not a description file"), std::string::npos)
      << r.output;
  r = sh("timeout 20 " + chitin() + " check " + dir);
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("is a directory, not a description file"), std::string::npos) << r.output;
  ASSERT_EQ(sh("mkfifo " + dir + "/pipe.chitin").status, 0);
  r = sh("timeout 20 " + chitin() + " check " + dir + "/pipe.chitin");  // 124 if it blocked
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("is a FIFO (named pipe), not a description file"), std::string::npos) << r.output;
  // A symlink to a regular file is read.
  ASSERT_EQ(sh("ln -s " + pendulum() + " " + dir + "/link.chitin").status, 0);
  r = sh(chitin() + " check " + dir + "/link.chitin");
  EXPECT_EQ(r.status, 0) << r.output;
}

// Issue 17: a value that overflows in what is derived from it (m c^2 of a
// 1e308 m rod) is the same user error in both backends, at the link, not an
// internal error of the JIT and a "not finite" stop of the interpreter.
TEST(ChitinRun, AnOverflowingValueIsTheSameErrorInEveryBackend) {
  if (!binaryExists()) GTEST_SKIP() << "chitin not built";
  const std::string dir = freshDir("cli_overflow");
  std::ifstream in(pendulum());
  std::stringstream text;
  text << in.rdbuf();
  std::string source = text.str();
  const std::string length = "const L = 50 cm;";
  ASSERT_NE(source.find(length), std::string::npos);
  source.replace(source.find(length), length.size(), "const L = 1e308;");
  std::ofstream(dir + "/big.chitin") << source;
  std::string first;
  for (const char* backend : {"interp", "jit"}) {
    Result r = sh(chitin() + " run --backend=" + backend + " " + dir + "/big.chitin --duration 0.01 --out " + dir);
    EXPECT_EQ(r.status, 1) << backend << "\n" << r.output;
    EXPECT_NE(r.output.find("error: a number of LINK 'pendulum.arm.rod' is too large to simulate: its"), std::string::npos)
        << backend << "\n"
        << r.output;
    EXPECT_EQ(r.output.find("internal compiler error"), std::string::npos) << backend << "\n" << r.output;
    if (first.empty()) first = r.output;
    else EXPECT_EQ(r.output, first) << "the backends report it differently";
  }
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
