// chitin build FILE -o EXE [--set PATH=VALUE]... [--tunable PATH]...
//                   [--experiment NAME] [--force] [--keep-sources] [--quiet]
//
// Writes the experiment's generated dynamics and a main() that embeds the
// description's sources into EXE.chitin-build/, and compiles and links them
// with the system C++ compiler into a standalone executable that takes the
// options of `chitin run` (docs/backends.md).
#include "backend/build_executable.h"
#include "cli/command.h"

namespace chitin::cli {
namespace {

class BuildCommand : public Command {
 public:
  std::string name() const override { return "build"; }
  std::string description() const override { return "build a standalone executable of an experiment"; }

  void configure(CLI::App& app) override {
    app.add_option("FILE", request_.file, "description file (.chitin)")->required();
    app.add_option("-o,--output", request_.output, "the executable to write")->required()->type_name("EXE");
    app.add_option("--set", request_.sets, "replace a parameter before building: PATH=VALUE")
        ->type_name("PATH=VALUE");
    app.add_option("--tunable", request_.tunables,
                   "keep this parameter variable, so the executable's --set may change it (repeatable)")
        ->type_name("PATH");
    app.add_option("--experiment", request_.experiment, "which EXPERIMENT (default: the first)");
    app.add_flag("--force", request_.force, "replace EXE even if `chitin build` did not write it");
    app.add_flag("--keep-sources", request_.keep_sources, "keep EXE.chitin-build/ (the generated C++)");
    app.add_flag("--quiet", request_.quiet, "print nothing on success");
  }

  int run(const GlobalOptions& global) override {
    request_.include_paths = global.include_paths;
    return backend::buildExecutable(request_);
  }

 private:
  backend::BuildRequest request_;
};

}  // namespace
}  // namespace chitin::cli

using chitin::cli::BuildCommand;
CHITIN_REGISTER_COMMAND(BuildCommand)
