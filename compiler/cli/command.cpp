#include "cli/command.h"

#include <unistd.h>

#include <iostream>

namespace chitin::cli {

static std::vector<CommandFactory>& registry() {
  static std::vector<CommandFactory> commands;
  return commands;
}

bool registerCommand(CommandFactory factory) {
  registry().push_back(factory);
  return true;
}

const std::vector<CommandFactory>& registeredCommands() { return registry(); }

void printDiagnostics(const DiagnosticEngine& diags) {
  diags.render(std::cerr, useColour(STDERR_FILENO));
  std::cerr.flush();
}

}  // namespace chitin::cli
