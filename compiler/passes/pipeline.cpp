#include "passes/pipeline.h"

#include <chrono>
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
namespace {

// Runs one pass, recording its wall time when the caller asked for pass times.
template <typename Pass>
void timed(const FrontEndOptions& options, const char* name, Pass&& pass) {
  if (options.pass_times == nullptr) {
    pass();
    return;
  }
  const auto start = std::chrono::steady_clock::now();
  pass();
  options.pass_times->emplace_back(name, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

}  // namespace

std::string stdlibDir(const FrontEndOptions& options) {
  if (options.stdlib_dir) return *options.stdlib_dir;
  const char* env = std::getenv("CHITIN_STDLIB");
  if (env != nullptr && env[0] != '\0') return env;
  return CHITIN_STDLIB_DIR;
}

std::unique_ptr<CheckedDescription> runFrontEnd(FileId file, const FrontEndOptions& options,
                                                SourceManager& sources, DiagnosticEngine& diags) {
  std::optional<ast::File> parsed;
  timed(options, "parse", [&] { parsed = parseFile(file, sources, diags); });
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
  timed(options, "expand_includes", [&] { expandIncludes(out->ast, sources, diags, paths, options.files); });
  if (diags.hasErrors()) return out;
  timed(options, "evaluate_constants", [&] { evaluateConstants(out->ast, diags, options.const_overrides); });
  if (diags.hasErrors()) return out;
  timed(options, "instantiate_templates", [&] { instantiateTemplates(out->ast, diags); });
  if (diags.hasErrors()) return out;
  out->reached = Stage::Evaluate;
  if (options.stop_after == Stage::Evaluate) {
    out->complete = true;
    return out;
  }

  timed(options, "bind_names", [&] { bindNames(out->ast, out->names, diags); });
  if (diags.hasErrors()) return out;
  out->reached = Stage::Bind;
  if (options.stop_after == Stage::Bind) {
    out->complete = true;
    return out;
  }

  timed(options, "check_schema", [&] { checkSchema(out->ast, out->names, diags); });
  timed(options, "resolve_references", [&] { resolveReferences(out->ast, out->names, diags); });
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
