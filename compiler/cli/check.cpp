// chitin check FILE...: runs the whole front end on each file and prints its
// diagnostics. Exit status 0 when no file has errors, 1 otherwise.
#include <cstdio>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include "cli/command.h"
#include "cli/describe.h"

namespace chitin::cli {
namespace {

class CheckCommand : public Command {
public:
  std::string name() const override { return "check"; }
  std::string description() const override { return "check description files and report every error"; }

  void configure(CLI::App& app) override {
    app.add_option("FILE", files_, "description files (.chitin)")->required();
    app.add_flag("--summary", summary_, "print what each file declares");
    app.add_flag("--time-passes", time_passes_, "print the wall time of each front-end pass (to stderr)");
  }

  int run(const GlobalOptions& global) override {
    int status = 0;
    for (const std::string& file : files_) {
      SourceManager sources;
      DiagnosticEngine diags(sources);
      std::vector<std::pair<std::string, double>> pass_times;
      FrontEndOptions options = global.frontEnd();
      if (time_passes_) options.pass_times = &pass_times;
      auto result = runFrontEnd(file, options, sources, diags);
      printDiagnostics(diags);
      if (time_passes_) printPassTimes(file, pass_times);
      if (diags.hasErrors()) {
        status = 1;
        continue;
      }
      if (summary_ && result) printSummary(std::cout, file, *result);
    }
    return status;
  }

private:
  std::vector<std::string> files_;
  bool summary_ = false;
  bool time_passes_ = false;

  static void printPassTimes(const std::string& file, const std::vector<std::pair<std::string, double>>& times) {
    double total = 0;
    std::cerr << file << ": pass times\n";
    for (const auto& [pass, seconds] : times) {
      std::fprintf(stderr, "  %-22s %8.3f s\n", pass.c_str(), seconds);
      total += seconds;
    }
    std::fprintf(stderr, "  %-22s %8.3f s\n", "total", total);
  }
};

}  // namespace
}  // namespace chitin::cli

using chitin::cli::CheckCommand;
CHITIN_REGISTER_COMMAND(CheckCommand)
