// Memory and build-time benchmark of the two code-generating backends, run
// as a user runs them (separate processes, measured from outside):
//
//   backend_memory_bench --chitin build/chitin --file examples/hexapod/hexapod.chitin
//                        [--duration 60] [--workdir DIR]
//
//   1. `chitin build FILE -o EXE`: wall time.
//   2. EXE --duration T: peak RSS (wait4's ru_maxrss); growth is that peak
//      against the peak of a run ten times shorter.
//   3. `chitin run --backend=jit FILE --duration T`: the same, with the JIT
//      cache warm; and the peak of the first (cold-cache) run.
// Targets (issue 6): executable peak <= 20 MB, chitin run with the JIT
// <= 250 MB, and no growth (the long run's peak within 1 MB of the short one's:
// a leak or a log kept in memory would show as a difference).
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

extern char** environ;

namespace {

struct ProcessResult {
  int exit_status = -1;
  double wall_seconds = 0;
  long peak_rss_kb = 0;  // ru_maxrss
};

// Runs argv without a shell and waits for it.
ProcessResult runMeasured(const std::vector<std::string>& args) {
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
  int status = 0;
  rusage usage{};
  if (wait4(pid, &status, 0, &usage) != pid) return result;
  result.exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.peak_rss_kb = usage.ru_maxrss;
  return result;
}

const char* verdict(bool ok) { return ok ? "yes" : "NO"; }

double megabytes(long kb) { return kb / 1024.0; }

// Peak RSS against its target, growth (long run's peak within 1 MB of the short run's), wall time.
void printRows(const char* what, const ProcessResult& shorter, const ProcessResult& r, double target_mb) {
  std::printf("| %s: peak RSS | %.1f MB | %.0f MB | %s |\n", what, megabytes(r.peak_rss_kb), target_mb,
              verdict(megabytes(r.peak_rss_kb) <= target_mb));
  std::printf("| %s: peak RSS of a 10x shorter run / this run | %.1f / %.1f MB | no growth | %s |\n", what,
              megabytes(shorter.peak_rss_kb), megabytes(r.peak_rss_kb),
              verdict(r.peak_rss_kb - shorter.peak_rss_kb <= 1024));
  std::printf("| %s: wall time | %.2f s | - | - |\n", what, r.wall_seconds);
}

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

  setenv("CHITIN_CACHE_DIR", (workdir / "jit-cache").string().c_str(), 1);  // starts empty
  const ProcessResult build = runMeasured({chitin, "build", file, "-o", exe});
  if (build.exit_status != 0) {
    std::fprintf(stderr, "chitin build failed (exit %d)\n", build.exit_status);
    return 1;
  }
  const std::string short_duration = std::to_string(std::strtod(duration.c_str(), nullptr) / 10);
  auto runBoth = [&](const std::string& d, ProcessResult& exe_run, ProcessResult& jit_run) {
    exe_run = runMeasured({exe, "--duration", d, "--out", (workdir / "exe-logs").string(), "--force", "--quiet"});
    jit_run = runMeasured({chitin, "run", file, "--backend=jit", "--duration", d, "--out",
                           (workdir / "jit-logs").string(), "--force", "--quiet"});
    return exe_run.exit_status == 0 && jit_run.exit_status == 0;
  };
  // The first JIT run fills the bench's own (empty) cache: its peak is the cold one.
  ProcessResult exe_cold, jit_cold, exe_short, jit_short, exe_run, jit_run;
  if (!runBoth(short_duration, exe_cold, jit_cold) || !runBoth(short_duration, exe_short, jit_short) ||
      !runBoth(duration, exe_run, jit_run)) {
    std::fprintf(stderr, "a run failed (executable exit %d, chitin run exit %d)\n", exe_run.exit_status,
                 jit_run.exit_status);
    return 1;
  }

  std::printf("backend_memory_bench: %s, %s s simulated\n\n", file.c_str(), duration.c_str());
  std::printf("| measurement | value | target | met |\n|---|---:|---:|:-:|\n");
  std::printf("| `chitin build` wall time | %.2f s | - | - |\n", build.wall_seconds);
  printRows("built executable", exe_short, exe_run, 20);
  printRows("`chitin run --backend=jit`", jit_short, jit_run, 250);
  std::printf("| `chitin run --backend=jit`, cold JIT cache: peak RSS | %.1f MB | 250 MB | %s |\n",
              megabytes(jit_cold.peak_rss_kb), verdict(megabytes(jit_cold.peak_rss_kb) <= 250));
  return 0;
}
