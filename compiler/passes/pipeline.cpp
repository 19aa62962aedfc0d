#include "passes/pipeline.h"

#include <cstdlib>

#include "parse/parse.h"
#include "passes/check_schema.h"
#include "passes/evaluate_constants.h"
#include "passes/expand_includes.h"
#include "passes/instantiate_templates.h"
#include "passes/resolve_references.h"

#ifndef CHITIN_STDLIB_DIR
#define CHITIN_STDLIB_DIR "stdlib"
#endif

namespace chitin {

std::string stdlibDir(const FrontEndOptions& options) {
  if (options.stdlib_dir) return *options.stdlib_dir;
  const char* env = std::getenv("CHITIN_STDLIB");
  if (env != nullptr && env[0] != '\0') return env;
  return CHITIN_STDLIB_DIR;
}

std::unique_ptr<CheckedDescription> runFrontEnd(FileId file, const FrontEndOptions& options,
                                                SourceManager& sources, DiagnosticEngine& diags) {
  std::optional<ast::File> parsed = parseFile(file, sources, diags);
  if (!parsed || diags.hasErrors()) return nullptr;

  auto out = std::make_unique<CheckedDescription>();
  out->main_file = file;
  out->ast = std::move(*parsed);
  out->reached = Stage::Parse;
  if (options.stop_after == Stage::Parse) {
    out->complete = true;
    return out;
  }

  // Evaluation group: a failure here leaves holes later passes would trip over.
  std::vector<std::string> paths = options.include_paths;
  paths.push_back(stdlibDir(options));
  expandIncludes(out->ast, sources, diags, paths, options.files);
  if (diags.hasErrors()) return out;
  evaluateConstants(out->ast, diags);
  if (diags.hasErrors()) return out;
  instantiateTemplates(out->ast, diags);
  if (diags.hasErrors()) return out;
  out->reached = Stage::Evaluate;
  if (options.stop_after == Stage::Evaluate) {
    out->complete = true;
    return out;
  }

  bindNames(out->ast, out->names, diags);
  if (diags.hasErrors()) return out;
  out->reached = Stage::Bind;
  if (options.stop_after == Stage::Bind) {
    out->complete = true;
    return out;
  }

  checkSchema(out->ast, out->names, diags);
  resolveReferences(out->ast, out->names, diags);
  out->reached = Stage::Resolve;
  out->complete = true;
  return out;
}

std::unique_ptr<CheckedDescription> runFrontEnd(const std::string& path, const FrontEndOptions& options,
                                                SourceManager& sources, DiagnosticEngine& diags) {
  if (options.files != nullptr) {
    auto it = options.files->find(path);
    if (it != options.files->end()) return runFrontEnd(sources.add(path, it->second), options, sources, diags);
  }
  std::string error;
  FileId file = sources.load(path, &error);
  if (file == kNoFile) {
    diags.error(SourceRange{}, error);
    return nullptr;
  }
  return runFrontEnd(file, options, sources, diags);
}

}  // namespace chitin
