// The front end as one straight line of passes (docs/architecture.md):
//
//   parse -> expand_includes -> evaluate_constants -> instantiate_templates
//         -> bind_names -> check_schema -> resolve_references
//
// It stops after parse errors, after the evaluation group (includes, constants,
// templates) if that reported errors, and after bind_names if names clash: the
// later passes would only repeat those errors in other words. check_schema and
// resolve_references run together, resolve skipping whatever check rejected.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ast/ast.h"
#include "diagnostics/diagnostics.h"
#include "diagnostics/source_manager.h"
#include "passes/bind_names.h"
#include "passes/evaluate_constants.h"

namespace chitin {

enum class Stage {
  Parse,        // the AST as written
  Evaluate,     // includes expanded, constants evaluated, templates instantiated
  Bind,         // + namespace built
  Resolve,      // + schema checked, references resolved (everything)
};

struct FrontEndOptions {
  std::vector<std::string> include_paths;  // -I folders, searched in order
  /// The standard library folder, searched after include_paths. When unset:
  /// $CHITIN_STDLIB if set, else the build's CHITIN_STDLIB_DIR.
  std::optional<std::string> stdlib_dir;
  Stage stop_after = Stage::Resolve;
  /// Files held in memory (resolved path -> text), found before the disk by
  /// the main file and by includes (an executable built by `chitin build`
  /// carries its description this way). Not owned; may be null.
  const std::map<std::string, std::string>* files = nullptr;
  /// When set, each pass that runs appends its name and wall time in seconds
  /// (`chitin check --time-passes`, bench/frontend_runs). Not owned; may be null.
  std::vector<std::pair<std::string, double>>* pass_times = nullptr;
  /// `--set NAME=VALUE` of top-level consts, applied by evaluate_constants
  /// (backend::takeConstOverrides). Not owned; may be null.
  const std::map<std::string, ConstOverride>* const_overrides = nullptr;
};

/// A checked description: the AST after every pass and the namespace over it.
/// Not copyable or movable (the namespace points into the AST): hold it by pointer.
struct CheckedDescription {
  FileId main_file = kNoFile;
  ast::File ast;
  Namespace names;
  /// The last stage that ran to completion without errors stopping the line.
  std::optional<Stage> reached;
  /// Every requested pass ran (there may still be errors: see the DiagnosticEngine).
  bool complete = false;

  CheckedDescription() = default;
  CheckedDescription(const CheckedDescription&) = delete;
  CheckedDescription& operator=(const CheckedDescription&) = delete;
};

/// The stdlib folder for `options` (see FrontEndOptions::stdlib_dir).
std::string stdlibDir(const FrontEndOptions& options);

/// Runs the front end on a file already in `sources`. Returns nullptr when it
/// could not be parsed; otherwise the description as far as the passes got.
std::unique_ptr<CheckedDescription> runFrontEnd(FileId file, const FrontEndOptions& options,
                                                SourceManager& sources, DiagnosticEngine& diags);
/// Loads `path` and runs the front end on it (nullptr when it cannot be read or parsed).
std::unique_ptr<CheckedDescription> runFrontEnd(const std::string& path, const FrontEndOptions& options,
                                                SourceManager& sources, DiagnosticEngine& diags);

}  // namespace chitin
