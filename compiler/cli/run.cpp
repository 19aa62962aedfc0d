// chitin run FILE [--backend interp|jit] [--duration T] [--set PATH=VALUE]...
//                 [--seed N] [--out DIR] [--force] [--allow-outside-out] [--quiet]
//                 [--experiment NAME]
//                 [--plugin LIB.so]...
//
// Compiles a description (front end, then the model compiler) and runs its
// EXPERIMENT. The dynamics are the experiment's generated code compiled in
// process (--backend=jit, the default; docs/backends.md) or the general
// runtime (--backend=interp). Logs go into --out (default: the current
// directory), stay inside it unless --allow-outside-out, and are never
// overwritten without --force. SIGINT and SIGTERM stop the run cleanly (logs
// flushed), a second one at once (backend/stop_signals.h). On a terminal a
// progress bar appears once a run has taken a second. Exit status: 0 done,
// 1 user errors, a diverged run or a log write failure, 2 internal error,
// 130 / 143 stopped by SIGINT / SIGTERM.
//
// The run itself (options, simulation, summary) is backend/run_experiment.h,
// shared with the executables `chitin build` writes.
#include <iostream>

#include "backend/jit_backend.h"
#include "backend/run_experiment.h"
#include "cli/command.h"

namespace chitin::cli {
namespace {

class RunCommand : public Command {
 public:
  std::string name() const override { return "run"; }
  std::string description() const override { return "compile a description and run its experiment"; }

  void configure(CLI::App& app) override {
    arguments_.configure(app, /*with_file=*/true);
    app.add_option("--backend", backend_, "where the dynamics come from: jit (generated code, default) or interp")
        ->type_name("interp|jit");
  }

  int run(const GlobalOptions& global) override {
    const backend::RunOptions options = arguments_.options();
    // `source = "x.cpp";` controllers are compiled by the JIT with either backend.
    auto sources = backend::makeJitControllerSources();
    if (backend_ == "jit") {
      backend::JitBackend jit;
      return backend::runExperiment(options, global.frontEnd(), jit, "chitin run", sources);
    }
    if (backend_ == "interp") {
      backend::InterpreterBackend interp;
      return backend::runExperiment(options, global.frontEnd(), interp, "chitin run", sources);
    }
    std::cerr << "chitin: error: unknown backend '" << backend_ << "'; choose --backend=jit or --backend=interp\n";
    return 1;
  }

 private:
  backend::RunArguments arguments_;
  std::string backend_ = "jit";
};

}  // namespace
}  // namespace chitin::cli

using chitin::cli::RunCommand;
CHITIN_REGISTER_COMMAND(RunCommand)
