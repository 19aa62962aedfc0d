// The subcommand registry of the `chitin` tool. A subcommand is a class
// derived from Command in its own .cpp file, registered with
// CHITIN_REGISTER_COMMAND(ClassName); main.cpp knows none of them by name.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "passes/pipeline.h"

namespace chitin::cli {

/// Options shared by every subcommand (given before or after the subcommand name).
struct GlobalOptions {
  std::vector<std::string> include_paths;  // -I DIR

  FrontEndOptions frontEnd() const {
    FrontEndOptions o;
    o.include_paths = include_paths;
    return o;
  }
};

class Command {
public:
  virtual ~Command() = default;
  virtual std::string name() const = 0;
  virtual std::string description() const = 0;
  /// Declares the subcommand's options and arguments on its CLI11 app.
  virtual void configure(CLI::App& app) = 0;
  /// Runs it; returns the exit status (0 success, 1 user errors).
  virtual int run(const GlobalOptions& global) = 0;
};

using CommandFactory = std::unique_ptr<Command> (*)();

/// Adds a subcommand to the registry (called from static initialisers).
bool registerCommand(CommandFactory factory);
/// Every registered subcommand, in registration order (sorted by name by main).
const std::vector<CommandFactory>& registeredCommands();

/// Renders `diags` to stderr, in colour when stderr is a terminal and NO_COLOR is unset.
void printDiagnostics(const DiagnosticEngine& diags);

}  // namespace chitin::cli

#define CHITIN_REGISTER_COMMAND(Type)                                                      \
  namespace {                                                                              \
  const bool chitin_registered_##Type = ::chitin::cli::registerCommand(                    \
      []() -> std::unique_ptr<::chitin::cli::Command> { return std::make_unique<Type>(); }); \
  }
