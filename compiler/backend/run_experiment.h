// One implementation of "compile a description and run its experiment",
// shared by `chitin run` (interpreter or JIT) and the executables `chitin
// build` writes (generated dynamics compiled in): the same options, the same
// messages, the same logs and the same summary.
#pragma once

#include <cstdint>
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
  bool quiet = false;
};

/// Declares the run options on a CLI11 app; `options()` gives them after parsing.
class RunArguments {
 public:
  /// `with_file`: the positional FILE (a built executable has its description inside).
  void configure(CLI::App& app, bool with_file);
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

/// `--set PATH=VALUE` strings to overrides: each value is parsed and evaluated
/// like a property value; errors go to `diags` at a "<command line>" entry.
bool parseSets(const std::vector<std::string>& sets, SourceManager& sources, DiagnosticEngine& diags,
               model::CompileOptions& options);

/// Front end, model compiler, backend, simulation, summary. `title` starts the
/// summary ("chitin run"). `sources` compiles `source = "x.cpp";` controllers
/// (null: such a stub is an error). Returns the exit status: 0 done (or
/// stopped by a signal), 1 user errors or a diverged run, 2 internal errors.
int runExperiment(const RunOptions& options, const FrontEndOptions& front_end, DynamicsBackend& backend,
                  const std::string& title, std::shared_ptr<model::ControllerSourceCompiler> sources = nullptr);

/// "0.312 s" with four significant digits.
std::string formatSeconds(double s);

}  // namespace chitin::backend
