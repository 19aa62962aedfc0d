// chitin emit FILE [--set PATH=VALUE]... [--tunable PATH]... [--experiment NAME]
//                  [-o FILE.cpp] [--force]
//
// Prints the C++ the code generator makes of the experiment's dynamics (what
// `chitin run` compiles with the JIT and `chitin build` into an executable).
// Parameters named by --tunable (or the EXPERIMENT's `tunable`) are read from
// the Model at run time; everything else is folded in. docs/backends.md.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>

#include "backend/build_executable.h"
#include "cli/command.h"

namespace chitin::cli {
namespace {

class EmitCommand : public Command {
 public:
  std::string name() const override { return "emit"; }
  std::string description() const override { return "print the C++ generated for an experiment's dynamics"; }

  void configure(CLI::App& app) override {
    app.add_option("FILE", file_, "description file (.chitin)")->required();
    app.add_option("--set", sets_, "replace a parameter before generating: PATH=VALUE")->type_name("PATH=VALUE");
    app.add_option("--tunable", tunables_, "keep this parameter variable (repeatable; `*` allowed)")
        ->type_name("PATH");
    app.add_option("--experiment", experiment_, "which EXPERIMENT (default: the first)");
    app.add_option("-o,--output", output_, "write to this file instead of standard output")->type_name("FILE.cpp");
    app.add_flag("--force", force_, "replace an existing output file");
  }

  int run(const GlobalOptions& global) override {
    SourceManager sources;
    DiagnosticEngine diags(sources);
    backend::CodegenInput input;
    const bool ok =
        backend::compileForCodegen(file_, global.frontEnd(), sets_, tunables_, experiment_, sources, diags, input);
    printDiagnostics(diags);
    if (!ok) return 1;
    if (!output_.empty()) input.options.file_name = std::filesystem::path(output_).filename().string();
    const codegen::GeneratedCode code = codegen::emitExperiment(*input.experiment, input.options);
    if (output_.empty()) {
      std::cout << code.text;
      return 0;
    }
    std::error_code ec;
    if (std::filesystem::exists(output_, ec) && !force_) {
      std::cerr << "chitin: error: '" << output_ << "' exists; not replacing it (use --force)\n";
      return 1;
    }
    std::ofstream out(output_, std::ios::binary | std::ios::trunc);
    if (out) out << code.text;
    out.close();
    if (!out) {
      std::cerr << "chitin: error: cannot write '" << output_ << "'\n";
      return 1;
    }
    return 0;
  }

 private:
  std::string file_;
  std::vector<std::string> sets_;
  std::vector<std::string> tunables_;
  std::string experiment_;
  std::string output_;
  bool force_ = false;
};

}  // namespace
}  // namespace chitin::cli

using chitin::cli::EmitCommand;
CHITIN_REGISTER_COMMAND(EmitCommand)
