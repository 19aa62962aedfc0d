// One implementation of "compile a description and run its experiment",
// shared by `chitin run` (interpreter or JIT) and the executables `chitin
// build` writes (generated dynamics compiled in): the same options, the same
// messages, the same logs and the same summary.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "diagnostics/diagnostics.h"
#include "model/compile_model.h"
#include "passes/pipeline.h"

namespace chitin::backend {

/// The options of a run (`chitin run` and a built executable take the same).
struct RunOptions {
  std::string file;
  std::optional<double> duration;  // s, replaces the experiment's; +inf: until interrupted
  std::optional<std::uint64_t> seed;
  std::vector<std::string> sets;   // PATH=VALUE
  std::string out;                 // log folder ("" = current folder)
  std::string experiment;          // "" = the first
  std::vector<std::string> plugins;
  bool force = false;
  bool allow_outside_out = false;  // LOG files may leave --out
  bool quiet = false;
};

/// Declares the run options on a CLI11 app; `options()` gives them after parsing.
class RunArguments {
 public:
  /// `with_file`: the positional FILE (a built executable has its description
  /// inside). `for_check`: `chitin check`'s options (no --quiet: it has no summary to hide).
  void configure(CLI::App& app, bool with_file, bool for_check = false);
  RunOptions options() const;

 private:
  RunOptions raw_;
  std::string duration_, seed_;  // as typed; checked by CLI11, converted by options()
  CLI::Option* duration_option_ = nullptr;
  CLI::Option* seed_option_ = nullptr;
};

/// A command-line time ("2s", "2 s", "500ms", "1.5" = seconds, "inf"), read
/// by the language's own expression parser and unit table; nullopt with
/// `error` set when it is not a time.
std::optional<double> parseTimeOption(const std::string& text, std::string* error);

/// Where the dynamics come from. prepare() runs after the model compiler and
/// before the simulation is made; it may install Model::compiled_dynamics and
/// must keep whatever that points into alive until the backend is destroyed.
class DynamicsBackend {
 public:
  virtual ~DynamicsBackend() = default;
  /// 0, or the exit status to stop with (messages already printed).
  virtual int prepare(model::CompiledExperiment& experiment, const CheckedDescription& description,
                      SourceManager& sources, DiagnosticEngine& diags, const RunOptions& options) = 0;
  /// The summary's `backend` line ("jit, compiled in 0.21 s (cold)").
  virtual std::string summary() const = 0;
};

/// The general runtime's dynamics (Model::compiled_dynamics stays null).
class InterpreterBackend : public DynamicsBackend {
 public:
  int prepare(model::CompiledExperiment&, const CheckedDescription&, SourceManager&, DiagnosticEngine&,
              const RunOptions&) override {
    return 0;
  }
  std::string summary() const override { return "interp (general runtime)"; }
};

/// The model compiler's options for a run with `o` (its `--set` values are
/// parsed separately, before the front end: parseRunSets). `dry_run`: as
/// `chitin check` compiles (model::CompileOptions::dry_run).
void modelOptions(const RunOptions& o, std::shared_ptr<model::ControllerSourceCompiler> controller_sources,
                  bool dry_run, model::CompileOptions& options);

/// `o.sets` parsed (parseSets) into options.overrides, the const ones moved to
/// `consts` (takeConstOverrides), for FrontEndOptions::const_overrides.
/// Errors go to `diags`; false then.
bool parseRunSets(const RunOptions& o, SourceManager& sources, DiagnosticEngine& diags,
                  model::CompileOptions& options, std::map<std::string, ConstOverride>& consts);

/// `--set PATH=VALUE` strings to overrides: each value is parsed and evaluated
/// like a property value; errors go to `diags` at a "<command line>" entry.
bool parseSets(const std::vector<std::string>& sets, SourceManager& sources, DiagnosticEngine& diags,
               model::CompileOptions& options);

/// Moves the overrides whose path is one name (`--set HIP0=30deg`: a
/// top-level const, no object property) out of options.overrides; the front
/// end applies them before evaluating constants (FrontEndOptions::const_overrides).
std::map<std::string, ConstOverride> takeConstOverrides(model::CompileOptions& options);

/// Front end, model compiler, backend, simulation, summary. `title` starts the
/// summary ("chitin run"). `sources` compiles `source = "x.cpp";` controllers
/// (null: such a stub is an error). Returns the exit status: 0 done, 1 user
/// errors, a diverged run or a log that could not be written, 2 internal
/// errors, 128 + the signal when SIGINT (130) or SIGTERM (143) stopped the
/// run (stop_signals.h; the logs keep every row sampled until then).
int runExperiment(const RunOptions& options, const FrontEndOptions& front_end, DynamicsBackend& backend,
                  const std::string& title, std::shared_ptr<model::ControllerSourceCompiler> sources = nullptr);

/// "0.312 s" with four significant digits.
std::string formatSeconds(double s);

}  // namespace chitin::backend
