// chitin: the command-line front door. Subcommands live in their own files and
// register themselves (command.h); this file only wires CLI11 and the
// internal-error boundary.
#include <algorithm>
#include <iostream>

#include "cli/command.h"
#include "support/internal_error.h"

#ifndef CHITIN_VERSION
#define CHITIN_VERSION "unknown"
#endif

int main(int argc, char** argv) {
  using namespace chitin::cli;
  return chitin::runReportingInternalErrors([&]() -> int {
    CLI::App app{"chitin: a simulation testbed for biologically inspired robots"};
    app.set_version_flag("--version", std::string("chitin ") + CHITIN_VERSION);
    app.require_subcommand(1);
    app.fallthrough();

    GlobalOptions global;
    app.add_option("-I,--include-path", global.include_paths, "add DIR to the include search path")
        ->type_name("DIR")
        ->allow_extra_args(false);

    std::vector<std::unique_ptr<Command>> commands;
    for (CommandFactory make : registeredCommands()) commands.push_back(make());
    std::sort(commands.begin(), commands.end(),
              [](const auto& a, const auto& b) { return a->name() < b->name(); });

    Command* chosen = nullptr;
    for (auto& command : commands) {
      CLI::App* sub = app.add_subcommand(command->name(), command->description());
      command->configure(*sub);
      Command* c = command.get();
      sub->callback([&chosen, c]() { chosen = c; });
    }

    try {
      app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
      // --help and --version exit 0; a usage error is a user error (1), since 2
      // is reserved for internal errors.
      return app.exit(e) == 0 ? 0 : 1;
    }
    if (chosen == nullptr) return 1;
    return chosen->run(global);
  });
}
