// chitin emit FILE [--set PATH=VALUE]... [--tunable PATH]... [--experiment NAME]
//                  [-o FILE.cpp] [--force]
//
// Prints the C++ the code generator makes of the experiment's dynamics and
// of its controllers' tick (what `chitin run` compiles with the JIT and
// `chitin build` into an executable): two translation units, the tick after
// the dynamics. With -o FILE.cpp the tick goes to FILE.tick.cpp.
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
  std::string description() const override {
    return "print the C++ generated for an experiment's dynamics and controllers";
  }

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
    namespace fs = std::filesystem;
    std::string tick_file = "tick.cpp";
    if (!output_.empty()) {
      input.options.file_name = fs::path(output_).filename().string();
      tick_file = (fs::path(output_).parent_path() / (fs::path(output_).stem().string() + ".tick.cpp")).string();
    }
    std::vector<codegen::GeneratedCode> units = {codegen::emitExperiment(*input.experiment, input.options)};
    if (input.tick) units.push_back(codegen::emitExperimentTick(*input.tick, fs::path(tick_file).filename().string(), input.options));
    if (output_.empty()) {
      for (std::size_t i = 0; i < units.size(); ++i) {
        if (i > 0) std::cout << "\n// ======== next translation unit: " << units[i].file_name << " ========\n";
        std::cout << units[i].text;
      }
      return 0;
    }
    const std::vector<std::string> paths = {output_, tick_file};
    std::error_code ec;
    for (std::size_t i = 0; i < units.size(); ++i)
      if (fs::exists(paths[i], ec) && !force_) {
        std::cerr << "chitin: error: '" << paths[i] << "' exists; not replacing it (use --force)\n";
        return 1;
      }
    for (std::size_t i = 0; i < units.size(); ++i) {
      std::ofstream out(paths[i], std::ios::binary | std::ios::trunc);
      if (out) out << units[i].text;
      out.close();
      if (!out) {
        std::cerr << "chitin: error: cannot write '" << paths[i] << "'\n";
        return 1;
      }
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
