// chitin dump --ast|--resolved|--features FILE [--json]: shows what the front end
// made of a file. --ast is the syntax tree as parsed; --resolved the namespace
// after every pass, with defaults and resolved references; --features every
// dotted path with its type, unit and access (cli/dump_features.cpp). The hidden --schema-markdown
// prints the generated language reference (docs/language-reference.md).
#include <iostream>

#include "ast/ast.h"
#include "cli/command.h"
#include "cli/describe.h"
#include "cli/dump_features.h"
#include "schema/schema.h"

namespace chitin::cli {
namespace {

class DumpCommand : public Command {
public:
  std::string name() const override { return "dump"; }
  std::string description() const override { return "print the syntax tree or the resolved description"; }

  void configure(CLI::App& app) override {
    auto* ast = app.add_flag("--ast", ast_, "the syntax tree as parsed");
    auto* resolved = app.add_flag("--resolved", resolved_, "the checked description, references resolved");
    auto* schema = app.add_flag("--schema-markdown", schema_, "the language reference (markdown)")->group("");
    auto* features = app.add_flag("--features", features_, "every feature and parameter path: type, unit, access");
    ast->excludes(resolved)->excludes(schema)->excludes(features);
    resolved->excludes(schema)->excludes(features);
    app.add_flag("--json", json_, "JSON instead of text");
    app.add_option("FILE", file_, "description file");
  }

  int run(const GlobalOptions& global) override {
    if (schema_) {
      std::cout << schema::referenceMarkdown();
      return 0;
    }
    if (!ast_ && !resolved_ && !features_) {
      std::cerr << "chitin dump: give --ast, --resolved or --features\n";
      return 1;
    }
    if (file_.empty()) {
      std::cerr << "chitin dump: give a FILE\n";
      return 1;
    }
    SourceManager sources;
    DiagnosticEngine diags(sources);
    FrontEndOptions options = global.frontEnd();
    options.stop_after = ast_ ? Stage::Parse : Stage::Resolve;
    auto result = runFrontEnd(file_, options, sources, diags);
    printDiagnostics(diags);
    if (!result || diags.hasErrors()) return 1;
    if (features_) {
      printFeatures(std::cout, *result, json_);
    } else if (ast_) {
      if (json_)
        std::cout << ast::dumpJson(result->ast, sources);
      else
        std::cout << ast::dumpText(result->ast);
    } else if (json_) {
      printResolvedJson(std::cout, *result, sources);
    } else {
      printResolved(std::cout, *result);
    }
    return 0;
  }

private:
  bool ast_ = false, resolved_ = false, schema_ = false, features_ = false, json_ = false;
  std::string file_;
};

}  // namespace
}  // namespace chitin::cli

using chitin::cli::DumpCommand;
CHITIN_REGISTER_COMMAND(DumpCommand)
