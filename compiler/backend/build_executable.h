// `chitin build` and `chitin emit`: the experiment's generated C++, and a
// standalone executable made from it with the system C++ compiler
// (docs/backends.md).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "chitin/control/tick_program.h"
#include "codegen/codegen.h"
#include "diagnostics/diagnostics.h"
#include "model/compile_model.h"
#include "passes/pipeline.h"

namespace chitin::backend {

/// What code generation starts from: the checked description, the compiled
/// experiment (with the build's --set values) and the tunable flags.
struct CodegenInput {
  std::unique_ptr<CheckedDescription> description;
  std::unique_ptr<model::CompiledExperiment> experiment;
  codegen::CodegenOptions options;
  /// `source = "x.cpp";` controller files (absolute), compiled into built executables.
  std::vector<std::string> controller_sources;
  /// The controllers' tick, for codegen::emitTick; empty without controllers.
  std::optional<control::TickProgram> tick;
};

/// Front end, --set, model compiler (logs are not opened) and tunable paths
/// (--tunable and the EXPERIMENT's `tunable`). False after reporting errors to `diags`.
bool compileForCodegen(const std::string& file, const FrontEndOptions& front_end,
                       const std::vector<std::string>& sets, const std::vector<std::string>& tunables,
                       const std::string& experiment, SourceManager& sources, DiagnosticEngine& diags,
                       CodegenInput& out);

struct BuildRequest {
  std::string file;
  std::string output;  // -o EXE
  std::vector<std::string> sets;
  std::vector<std::string> tunables;
  std::string experiment;
  std::vector<std::string> include_paths;  // -I
  bool force = false;         // replace an EXE that chitin did not write
  bool keep_sources = false;  // keep EXE.chitin-build/ after a successful build
  bool quiet = false;
};

/// Writes EXE.chitin-build/{dynamics.cpp,main.cpp} and compiles and links them
/// against chitin's static libraries with `c++` (or `g++`) from PATH, without
/// a shell. Prints what went wrong; returns the exit status (0, 1 user or
/// compiler errors, 2 internal errors).
int buildExecutable(const BuildRequest& request);

/// The text of the generated main() translation unit (embedded sources,
/// build settings) for `sources` of a description compiled from `main_file`.
std::string emitMain(const SourceManager& sources, const std::string& main_file,
                     const std::vector<std::string>& include_paths, const std::string& stdlib_dir,
                     const std::vector<std::string>& sets, const std::vector<std::string>& tunables,
                     const std::string& experiment, const std::vector<std::string>& controller_sources = {});

/// True when `path` is an executable written by `chitin build` (it carries the marker).
bool isChitinBuildOutput(const std::string& path);

}  // namespace chitin::backend
