// chitin check [RUN OPTIONS] FILE...: everything `chitin run` does but the
// simulation. Each file goes through the whole front end and the model
// compiler (controllers wired, `source =` controllers compiled through the
// JIT's cache, log folders checked), with the options `chitin run` takes, and
// its diagnostics are printed. Nothing is written: no log file, no folder.
// Exit status 0 when no file has errors, 1 otherwise.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "backend/jit_backend.h"
#include "backend/run_experiment.h"
#include "cli/command.h"
#include "cli/describe.h"

namespace chitin::cli {
namespace {

class CheckCommand : public Command {
public:
  std::string name() const override { return "check"; }
  std::string description() const override {
    return "check description files as `chitin run` would, without running them; report every error";
  }

  void configure(CLI::App& app) override {
    app.add_option("FILE", files_, "description files (.chitin)")->required();
    app.add_flag("--summary", summary_, "print what each file declares");
    app.add_flag("--time-passes", time_passes_, "print the wall time of each front-end pass and of the model compiler (to stderr)");
    arguments_.configure(app, /*with_file=*/false, /*for_check=*/true);
  }

  int run(const GlobalOptions& global) override {
    int status = 0;
    // One for all files: a source compiled once is loaded once (and cached on disk).
    auto controller_sources = backend::makeJitControllerSources();
    for (const std::string& file : files_) {
      SourceManager sources;
      DiagnosticEngine diags(sources);
      std::vector<std::pair<std::string, double>> pass_times;
      FrontEndOptions options = global.frontEnd();
      if (time_passes_) options.pass_times = &pass_times;
      // --set first, as `chitin run` does: a const it replaces is needed by the front end.
      backend::RunOptions run = arguments_.options();
      run.file = file;
      model::CompileOptions compile;
      std::map<std::string, ConstOverride> consts;
      std::unique_ptr<CheckedDescription> result;
      if (backend::parseRunSets(run, sources, diags, compile, consts)) {
        options.const_overrides = &consts;
        result = runFrontEnd(file, options, sources, diags);
      }
      if (result && !diags.hasErrors()) compileModel(run, *result, diags, controller_sources, compile, pass_times);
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
  backend::RunArguments arguments_;

  // The model compiler as `chitin run` runs it, in a dry run.
  void compileModel(const backend::RunOptions& run, const CheckedDescription& description, DiagnosticEngine& diags,
                    std::shared_ptr<model::ControllerSourceCompiler> controller_sources,
                    model::CompileOptions& options, std::vector<std::pair<std::string, double>>& pass_times) const {
    const auto start = std::chrono::steady_clock::now();
    backend::modelOptions(run, std::move(controller_sources), /*dry_run=*/true, options);
    model::compileModel(description, diags, options);
    const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
    if (time_passes_) pass_times.emplace_back("model compiler", took.count());
  }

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
