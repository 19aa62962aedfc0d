// Logs are never lost or corrupted, and the exit status says how a run
// ended: the real `chitin` binary (and a built executable) killed with
// SIGKILL, stopped by SIGINT/SIGTERM (also while a controller is stuck in its
// step()), run under a file-size limit; and where LOG files may go.
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>

#include <chrono>
#include <thread>

#include "../runtime/mat_log_test_support.h"
#include "backend_test_support.h"

namespace chitin::backend::test {
namespace {

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// A child process running argv, its output (stdout and stderr) in a file.
struct Child {
  pid_t pid = -1;
  std::string output_path;
  std::string output() const { return readAll(output_path); }
};

/// Starts argv; `file_size_limit` > 0 caps the size of every file it writes.
Child start(const std::vector<std::string>& argv, const std::string& output_path, rlim_t file_size_limit = 0) {
  Child child;
  child.output_path = output_path;
  std::vector<std::string> copy = argv;
  std::vector<char*> args;
  for (std::string& a : copy) args.push_back(a.data());
  args.push_back(nullptr);
  child.pid = ::fork();
  if (child.pid == 0) {
    const int fd = ::open(output_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, STDOUT_FILENO);
    ::dup2(fd, STDERR_FILENO);
    if (file_size_limit > 0) {
      const rlimit limit{file_size_limit, file_size_limit};
      ::setrlimit(RLIMIT_FSIZE, &limit);
    }
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  return child;
}

/// Waits for the child's end, at most `seconds` (then kills it and fails).
/// Returns the exit status, or 128 + the signal that ended it.
int finish(Child& child, double seconds = 120) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  int raw = 0;
  while (::waitpid(child.pid, &raw, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(child.pid, SIGKILL);
      ::waitpid(child.pid, &raw, 0);
      ADD_FAILURE() << "the process did not end within " << seconds << " s:\n" << child.output();
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
}

/// Waits until `path` has more than `bytes` bytes (at most 120 s).
bool waitForSize(const std::string& path, std::uintmax_t bytes) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < deadline) {
    std::error_code ec;
    if (fs::file_size(path, ec) > bytes && !ec) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ADD_FAILURE() << path << " did not grow past " << bytes << " bytes";
  return false;
}

std::string pendulum() { return examplesDir() + "/pendulum/pendulum.chitin"; }

/// The pendulum example with its LOG (time, angle, velocity every 1 ms)
/// written to `file`, run long enough to be stopped.
std::vector<std::string> longRun(const std::string& out, const std::string& file, const std::string& duration = "1e6") {
  return {chitinBinary(), "run", pendulum(), "--backend=interp", "--out", out, "--duration", duration, "--quiet",
          "--set", "swing.angle.file=\"" + file + "\""};
}

/// Rows of a CSV log; fails unless the file ends with a newline and every row
/// has `columns` numbers with times 1 ms apart from 0.
std::vector<std::vector<double>> wholeCsvRows(const std::string& path, std::size_t columns) {
  const std::string text = readAll(path);
  std::vector<std::vector<double>> rows;
  if (text.empty() || text.back() != '\n') {
    ADD_FAILURE() << path << " does not end with a whole row";
    return rows;
  }
  std::istringstream lines(text);
  std::string line;
  std::getline(lines, line);  // header
  while (std::getline(lines, line)) {
    std::vector<double> row;
    std::istringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) row.push_back(std::stod(cell));
    if (row.size() != columns) {
      ADD_FAILURE() << path << " row " << rows.size() << " is torn: '" << line << "'";
      return rows;
    }
    EXPECT_NEAR(row[0], 1e-3 * static_cast<double>(rows.size()), 1e-9) << path << " row " << rows.size();
    rows.push_back(row);
  }
  return rows;
}

/// Rows of a MAT log's `samples` read by matio, with the same checks.
std::vector<std::vector<double>> wholeMatRows(const std::string& path, std::size_t columns) {
  std::vector<std::vector<double>> rows = chitin::test::readMatRows(path, columns);
  for (std::size_t r = 0; r < rows.size(); ++r)
    EXPECT_NEAR(rows[r][0], 1e-3 * static_cast<double>(r), 1e-9) << path << " row " << r;
  return rows;
}

std::vector<std::vector<double>> wholeRows(const std::string& path, std::size_t columns) {
  return fs::path(path).extension() == ".mat" ? wholeMatRows(path, columns) : wholeCsvRows(path, columns);
}

/// The row count the summary line of `path` reports.
std::size_t summaryRows(const std::string& output, const std::string& path) {
  const std::string key = "log        " + path + " (";
  const std::size_t at = output.find(key);
  if (at == std::string::npos) {
    ADD_FAILURE() << "no summary line for " << path << " in:\n" << output;
    return 0;
  }
  return std::stoul(output.substr(at + key.size()));
}

TEST(LogSafety, KillNineLeavesWholeReadableRows) {
  for (const char* name : {"kill.csv", "kill.mat"}) {
    const std::string out = freshDir("kill");
    const std::string path = out + "/" + name;
    Child child = start(longRun(out, name), out + "/output.txt");
    // Past several write-outs of the 64 KiB row buffer.
    ASSERT_TRUE(waitForSize(path, 300000));
    ::kill(child.pid, SIGKILL);
    EXPECT_EQ(finish(child), 128 + SIGKILL);
    EXPECT_GT(wholeRows(path, 3).size(), 3000u) << name;
  }
}

TEST(LogSafety, AFileSizeLimitIsAnErrorWithTheFileTheReasonAndTheRowsKept) {
  // Without --quiet: the summary is printed too.
  for (const char* name : {"limit.csv", "limit.mat"}) {
    const std::string out = freshDir("limit");
    const std::string path = out + "/" + name;
    std::vector<std::string> argv = longRun(out, name, "100");
    argv.erase(std::find(argv.begin(), argv.end(), "--quiet"));
    Child child = start(argv, out + "/../limit-output.txt", 100000);
    EXPECT_EQ(finish(child), 1) << child.output();
    const std::string output = child.output();
    EXPECT_TRUE(contains(output, "chitin: error: cannot write log file '" + path + "': File too large (")) << output;
    EXPECT_TRUE(contains(output, "rows written before it); the run stopped at t = ")) << output;
    EXPECT_FALSE(contains(output, "internal")) << output;
    EXPECT_TRUE(contains(output, "  error      cannot write log file '" + path + "'")) << output;
    EXPECT_FALSE(contains(output, "warnings   none")) << output;
    const std::vector<std::vector<double>> rows = wholeRows(path, 3);
    EXPECT_GT(rows.size(), 1000u) << name;
    EXPECT_EQ(summaryRows(output, path), rows.size()) << output;
    EXPECT_TRUE(contains(output, "(" + std::to_string(rows.size()) + " rows written before it)")) << output;
    EXPECT_LE(fs::file_size(path), 100000u);
  }
}

TEST(LogSafety, SigintAndSigtermExit130And143WithEveryRowKept) {
  for (const auto& [sig, name] : {std::pair{SIGINT, "int.csv"}, std::pair{SIGTERM, "term.mat"}}) {
    const std::string out = freshDir("signal");
    const std::string path = out + "/" + name;
    std::vector<std::string> argv = longRun(out, name);
    argv.erase(std::find(argv.begin(), argv.end(), "--quiet"));
    Child child = start(argv, out + "/../signal-output.txt");
    ASSERT_TRUE(waitForSize(path, 100000));
    ::kill(child.pid, sig);
    EXPECT_EQ(finish(child), 128 + sig) << child.output();
    const std::string output = child.output();
    EXPECT_TRUE(contains(output, ", interrupted")) << output;
    const std::vector<std::vector<double>> rows = wholeRows(path, 3);
    EXPECT_EQ(summaryRows(output, path), rows.size()) << output;
    // Every step taken was logged: the summary's steps + the sample at t = 0.
    const std::size_t at = output.find(" in ", output.find("simulated  "));
    ASSERT_NE(at, std::string::npos) << output;
    EXPECT_EQ(std::stoul(output.substr(at + 4)) + 1, rows.size()) << output;
  }
}

TEST(LogSafety, ASecondSignalStopsAStuckControllerWithTheCompleteRows) {
  const std::string out = freshDir("stuck");
  std::ofstream(out + "/stuck.cpp") << R"(#include <fstream>

#include "chitin/controller.h"
// Follows its input until t = 50.5 ms, then says so in a file and never
// returns from step().
class Stuck : public chitin::Controller {
 public:
  void declare(chitin::Declarations& d) override {
    d.input("in", in_, "1");
    d.output("out", out_, "1");
  }
  void step(double t, double) override {
    if (t > 0.0505) {
      std::ofstream(STUCK_FLAG) << "stuck\n";
      for (volatile bool spin = true; spin;) {
      }
    }
    out_ = in_;
  }
 private:
  double in_ = 0, out_ = 0;
};
CHITIN_REGISTER_CONTROLLER(Stuck, "Stuck")
)";
  std::ifstream in(dataDir() + "/source_controller.chitin");
  std::stringstream text;
  text << in.rdbuf();
  std::string description = text.str();
  auto replace = [&](const std::string& from, const std::string& to) {
    ASSERT_NE(description.find(from), std::string::npos) << from;
    description.replace(description.find(from), from.size(), to);
  };
  const std::string flag = out + "/stuck.flag";
  std::string source = readAll(out + "/stuck.cpp");
  source.replace(source.find("STUCK_FLAG"), 10, "\"" + flag + "\"");
  std::ofstream(out + "/stuck.cpp") << source;
  replace("class = \"SourceScaleAndCount\"; source = \"controllers/scale_and_count.cpp\"; gain = 3;",
          "class = \"Stuck\"; source = \"stuck.cpp\"; samplerate = 1 ms;");
  replace("duration = 0.2 s;", "duration = 100 s;");
  std::ofstream(out + "/stuck.chitin") << description;

  for (int second : {SIGINT, SIGTERM}) {
    const std::string log = out + "/arm.csv";
    fs::remove(log);
    fs::remove(flag);
    Child child = start({chitinBinary(), "run", out + "/stuck.chitin", "--out", out}, out + "/output.txt");
    ASSERT_TRUE(waitForSize(flag, 0));  // the controller is stuck
    ::kill(child.pid, SIGINT);
    std::this_thread::sleep_for(std::chrono::milliseconds(1300));
    EXPECT_EQ(::waitpid(child.pid, nullptr, WNOHANG), 0) << "the first signal cannot stop a stuck step()";
    ::kill(child.pid, second);
    EXPECT_EQ(finish(child, 5), 128 + second) << child.output();
    const std::string output = child.output();
    EXPECT_TRUE(contains(output, "send the signal again (Ctrl-C) to stop at once")) << output;
    EXPECT_TRUE(contains(output, "chitin: stopped at once by a second signal; the logs keep every complete row"))
        << output;
    // Ticks at t = 0 ... 50 ms completed (51 rows after the one at t = 0); the
    // one at 51 ms is stuck in the controller.
    EXPECT_EQ(wholeCsvRows(log, 3).size(), 52u);
  }
}

TEST(LogSafety, ABuiltExecutableExits143OnSigterm) {
  const std::string dir = freshDir("built_signal");
  Result built = chitin({"build", pendulum(), "-o", dir + "/pendulum"});
  ASSERT_EQ(built.status, 0) << built.output;
  Child child = start({dir + "/pendulum", "--out", dir, "--duration", "1e6"}, dir + "/output.txt");
  ASSERT_TRUE(waitForSize(dir + "/pendulum.csv", 100000));
  ::kill(child.pid, SIGTERM);
  EXPECT_EQ(finish(child), 143) << child.output();
  EXPECT_EQ(summaryRows(child.output(), dir + "/pendulum.csv"), wholeCsvRows(dir + "/pendulum.csv", 3).size());
}

/// `chitin run` of the pendulum with its LOG's file written as `file`.
Result runWithLogFile(const std::string& dir, const std::string& file, std::vector<std::string> extra = {}) {
  std::string text = readAll(pendulum());
  text.replace(text.find("\"pendulum.csv\""), 14, "\"" + file + "\"");
  std::ofstream(dir + "/p.chitin") << text;
  std::vector<std::string> args = {"run", dir + "/p.chitin", "--backend=interp", "--duration", "0.01",
                                   "--out", dir + "/out"};
  args.insert(args.end(), extra.begin(), extra.end());
  return chitin(args);
}

TEST(LogSafety, LogFilesStayInsideTheOutputFolder) {
  const std::string dir = freshDir("outside");
  const std::string position = "p.chitin:27:22: error: ";
  Result r = runWithLogFile(dir, "../../escaped.csv");
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.output, position + "log file '../../escaped.csv' climbs out of the output folder '" + dir +
                                     "/out'"))
      << r.output;
  EXPECT_TRUE(contains(r.output, "or pass --allow-outside-out")) << r.output;
  EXPECT_FALSE(fs::exists(dir + "/../escaped.csv"));
  r = runWithLogFile(dir, dir + "/absolute.csv");
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.output, position + "log file '" + dir + "/absolute.csv' is an absolute path, outside the output folder '" +
                                     dir + "/out'")) << r.output;
  EXPECT_FALSE(fs::exists(dir + "/absolute.csv"));
  // Inside is fine, also through "..".
  r = runWithLogFile(dir, "sub/../inside.csv");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir + "/out/inside.csv"));
  // The user says so: --allow-outside-out, or the path given on the command line.
  r = runWithLogFile(dir, dir + "/absolute.csv", {"--allow-outside-out"});
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir + "/absolute.csv"));
  r = runWithLogFile(dir, "x.csv", {"--set", "swing.angle.file=\"" + dir + "/from_set.csv\""});
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir + "/from_set.csv"));
}

TEST(LogSafety, OverlongLogNamesArePositionedErrors) {
  const std::string dir = freshDir("long_name");
  Result r = runWithLogFile(dir, std::string(300, 'n') + ".csv");
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.output, "p.chitin:27:22: error: the file of LOG 'swing.angle' has a name part of 304 bytes; "
                                 "file systems allow at most 255 (NAME_MAX) between slashes"))
      << r.output;
  std::string deep;
  for (int i = 0; i < 20; ++i) deep += std::string(250, 'd') + "/";
  r = runWithLogFile(dir, deep + "x.csv");
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.output, "p.chitin:27:22: error: the path of LOG 'swing.angle' is ")) << r.output;
  EXPECT_TRUE(contains(r.output, "file systems allow at most 4095 (PATH_MAX)")) << r.output;
  EXPECT_FALSE(contains(r.output, "internal")) << r.output;
}

TEST(LogSafety, LogsReplaceOnlyRegularFilesEvenWithForce) {
  const std::string dir = freshDir("not_regular");
  fs::create_directories(dir + "/out");
  std::ofstream(dir + "/notes.txt") << "mine\n";
  fs::create_symlink(dir + "/notes.txt", dir + "/out/link.mat");
  Result r = runWithLogFile(dir, "link.mat", {"--force"});
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.output, "p.chitin:27:22: error: log file '" + dir +
                                     "/out/link.mat' is a symbolic link; logs are written to regular files only"))
      << r.output;
  EXPECT_TRUE(fs::is_symlink(dir + "/out/link.mat"));
  EXPECT_EQ(readAll(dir + "/notes.txt"), "mine\n");
  r = runWithLogFile(dir, "/dev/null", {"--force", "--allow-outside-out"});
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.output, "log file '/dev/null' is not a regular file; logs are written to regular files only"))
      << r.output;
  struct stat st {};
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
}

}  // namespace
}  // namespace chitin::backend::test
