// chitin check FILE...: runs the whole front end on each file and prints its
// diagnostics. Exit status 0 when no file has errors, 1 otherwise.
#include <iostream>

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
  }

  int run(const GlobalOptions& global) override {
    int status = 0;
    for (const std::string& file : files_) {
      SourceManager sources;
      DiagnosticEngine diags(sources);
      auto result = runFrontEnd(file, global.frontEnd(), sources, diags);
      printDiagnostics(diags);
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
};

}  // namespace
}  // namespace chitin::cli

using chitin::cli::CheckCommand;
CHITIN_REGISTER_COMMAND(CheckCommand)
