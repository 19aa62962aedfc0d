// Memory and build-time benchmark of the two code-generating backends, run
// as a user runs them (separate processes, measured from outside):
//
//   backend_memory_bench --chitin build/chitin --file examples/hexapod/hexapod.chitin
//                        [--duration 60] [--workdir DIR]
//
//   1. `chitin build FILE -o EXE`: wall time.
//   2. EXE --duration T: peak RSS (wait4's ru_maxrss) and the RSS after the
//      first 10 % of the run against the RSS at the end (growth).
//   3. `chitin run --backend=jit FILE --duration T`: the same.
// VmRSS is sampled from /proc/PID/status every 50 ms. Targets (issue 6):
// executable peak <= 20 MB, chitin run with the JIT <= 250 MB, and no growth
// (end RSS within 1 MB of the early sample).
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace {

struct ProcessResult {
  int exit_status = -1;
  double wall_seconds = 0;
  long peak_rss_kb = 0;   // ru_maxrss
  long early_rss_kb = 0;  // sampled once 10 % of the expected wall time passed
  long late_rss_kb = 0;   // last sample before exit
};

long readVmRssKb(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmRSS:", 0) == 0) return std::strtol(line.c_str() + 6, nullptr, 10);
  return 0;
}

// Runs argv without a shell, sampling its resident set until it exits.
ProcessResult runMeasured(const std::vector<std::string>& args, double expected_wall_seconds) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  ProcessResult result;
  const auto start = std::chrono::steady_clock::now();
  pid_t pid = 0;
  if (posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0) {
    std::fprintf(stderr, "cannot start %s: %s\n", argv[0], std::strerror(errno));
    return result;
  }
  bool early_taken = false;
  for (;;) {
    int status = 0;
    rusage usage{};
    const pid_t done = wait4(pid, &status, WNOHANG, &usage);
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (done == pid) {
      result.exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      result.wall_seconds = elapsed;
      result.peak_rss_kb = usage.ru_maxrss;
      return result;
    }
    const long rss = readVmRssKb(pid);
    if (rss > 0) result.late_rss_kb = rss;
    if (!early_taken && elapsed >= 0.1 * expected_wall_seconds && rss > 0) {
      result.early_rss_kb = rss;
      early_taken = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

const char* verdict(bool ok) { return ok ? "yes" : "NO"; }

}  // namespace

int main(int argc, char** argv) {
  std::string chitin = "build/chitin";
  std::string file = "examples/hexapod/hexapod.chitin";
  std::string duration = "60";
  std::filesystem::path workdir = std::filesystem::temp_directory_path() / "chitin-memory-bench";
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i];
    if (key == "--chitin") chitin = argv[i + 1];
    else if (key == "--file") file = argv[i + 1];
    else if (key == "--duration") duration = argv[i + 1];
    else if (key == "--workdir") workdir = argv[i + 1];
    else {
      std::fprintf(stderr, "usage: backend_memory_bench [--chitin PATH] [--file F] [--duration S] [--workdir DIR]\n");
      return 2;
    }
  }
  chitin = std::filesystem::absolute(chitin).string();
  std::error_code ec;
  std::filesystem::remove_all(workdir, ec);
  std::filesystem::create_directories(workdir / "exe-logs");
  std::filesystem::create_directories(workdir / "jit-logs");
  const std::string exe = (workdir / "experiment").string();

  const ProcessResult build = runMeasured({chitin, "build", file, "-o", exe}, 10);
  if (build.exit_status != 0) {
    std::fprintf(stderr, "chitin build failed (exit %d)\n", build.exit_status);
    return 1;
  }
  // Expected wall time only positions the early RSS sample; a rough guess is enough.
  const double expected = std::strtod(duration.c_str(), nullptr) / 5;
  const ProcessResult exe_run = runMeasured(
      {exe, "--duration", duration, "--out", (workdir / "exe-logs").string(), "--force", "--quiet"}, expected);
  const ProcessResult jit_run =
      runMeasured({chitin, "run", file, "--backend=jit", "--duration", duration, "--out",
                   (workdir / "jit-logs").string(), "--force", "--quiet"},
                  expected);
  if (exe_run.exit_status != 0 || jit_run.exit_status != 0) {
    std::fprintf(stderr, "a run failed (executable exit %d, chitin run exit %d)\n", exe_run.exit_status,
                 jit_run.exit_status);
    return 1;
  }

  auto mb = [](long kb) { return kb / 1024.0; };
  std::printf("backend_memory_bench: %s, %s s simulated\n\n", file.c_str(), duration.c_str());
  std::printf("| measurement | value | target | met |\n|---|---:|---:|:-:|\n");
  std::printf("| `chitin build` wall time | %.2f s | - | - |\n", build.wall_seconds);
  std::printf("| built executable: peak RSS | %.1f MB | 20 MB | %s |\n", mb(exe_run.peak_rss_kb),
              verdict(mb(exe_run.peak_rss_kb) <= 20));
  std::printf("| built executable: RSS early / at end | %.1f / %.1f MB | no growth | %s |\n",
              mb(exe_run.early_rss_kb), mb(exe_run.late_rss_kb),
              verdict(exe_run.late_rss_kb - exe_run.early_rss_kb <= 1024));
  std::printf("| built executable: wall time | %.2f s | - | - |\n", exe_run.wall_seconds);
  std::printf("| `chitin run --backend=jit`: peak RSS | %.1f MB | 250 MB | %s |\n", mb(jit_run.peak_rss_kb),
              verdict(mb(jit_run.peak_rss_kb) <= 250));
  std::printf("| `chitin run --backend=jit`: RSS early / at end | %.1f / %.1f MB | no growth | %s |\n",
              mb(jit_run.early_rss_kb), mb(jit_run.late_rss_kb),
              verdict(jit_run.late_rss_kb - jit_run.early_rss_kb <= 1024));
  std::printf("| `chitin run --backend=jit`: wall time | %.2f s | - | - |\n", jit_run.wall_seconds);
  return 0;
}
