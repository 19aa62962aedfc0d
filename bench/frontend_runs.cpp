// The front end on the benchmark's generated description, run several times
// in one process, each run timed on its own: the first run pays for every
// page the AST touches for the first time, later runs reuse freed memory.
// Google Benchmark averages its iterations, so it cannot show the two apart.
//
//   frontend_runs [runs=3] [lines=100000] [parse]
//
// Prints, per run, the wall time, the CPU time of the calling thread and the
// CPU time of the whole process (the parser's helper thread included), then
// the peak RSS and the minor page faults of the process.
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>

#include "diagnostics/diagnostics.h"
#include "diagnostics/source_manager.h"
#include "frontend_text.h"
#include "parse/parse.h"
#include "passes/pipeline.h"

namespace {

double cpuSeconds(clockid_t clock) {
  timespec t{};
  clock_gettime(clock, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::atoi(argv[1]) : 3;
  const int target = argc > 2 ? std::atoi(argv[2]) : 100000;
  const bool parse_only = argc > 3 && std::strcmp(argv[3], "parse") == 0;
  int lines = 0;
  const std::string text = chitin_bench::generate(target, &lines);
  std::printf("%d lines, %zu bytes, %s\n", lines, text.size(), parse_only ? "parseFile" : "runFrontEnd");
  for (int run = 1; run <= runs; ++run) {
    const auto wall0 = std::chrono::steady_clock::now();
    const double thread0 = cpuSeconds(CLOCK_THREAD_CPUTIME_ID), process0 = cpuSeconds(CLOCK_PROCESS_CPUTIME_ID);
    bool ok = false;
    {
      chitin::SourceManager sources;
      chitin::DiagnosticEngine diags(sources);
      chitin::FileId file = sources.add("bench.chitin", text);
      if (parse_only) {
        ok = chitin::parseFile(file, sources, diags).has_value() && !diags.hasErrors();
      } else {
        auto result = chitin::runFrontEnd(file, chitin::FrontEndOptions{}, sources, diags);
        ok = result != nullptr && !diags.hasErrors();
      }
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    if (!ok) {
      std::fprintf(stderr, "the generated description has errors\n");
      return 1;
    }
    std::printf("run %d: wall %.3f s, cpu %.3f s (this thread), %.3f s (process)\n", run, wall,
                cpuSeconds(CLOCK_THREAD_CPUTIME_ID) - thread0, cpuSeconds(CLOCK_PROCESS_CPUTIME_ID) - process0);
  }
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  std::printf("peak RSS %ld MB, minor page faults %ld\n", usage.ru_maxrss / 1024, usage.ru_minflt);
  return 0;
}
