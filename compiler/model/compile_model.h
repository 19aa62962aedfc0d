// The model compiler: a checked description (the front end's output) becomes a
// runnable experiment: a runtime Model, a SimulationSpec for the simulation
// layer and the feature registry that maps every dotted path to an accessor.
//
// compileModel runs fixed phases in order (compile_model.cpp; each phase is
// one file in this folder, see docs/model-compiler.md):
//
//   overrides -> ids -> bodies/chains/links -> contacts -> environment
//     -> validate physics -> build Model -> sensors -> actuators
//     -> controllers -> experiment -> sizes
//
// Every user error is a diagnostic at the object's source position; the result
// is nullptr when any error was reported.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "chitin/control/registry.h"
#include "chitin/control/scheduler.h"
#include "chitin/model.h"
#include "chitin/sim/registry.h"
#include "chitin/sim/simulation.h"
#include "diagnostics/diagnostics.h"
#include "model/controller_sources.h"
#include "model/feature_registry.h"
#include "passes/pipeline.h"

namespace chitin::model {

/// One `--set PATH=VALUE`: a parameter replaced before compilation.
struct ParameterOverride {
  std::string path;  // dotted path of the parameter ("simplebot.base.mass")
  Value value;       // evaluated, SI
  SourceRange range; // where it was written (a "<command line>" source entry)
};

struct CompileOptions {
  std::vector<ParameterOverride> overrides;
  std::optional<double> duration;  // replaces the EXPERIMENT's duration
  std::optional<std::uint64_t> seed;  // replaces the EXPERIMENT's seed
  std::string output_dir = ".";    // LOG files are written here
  bool force = false;              // overwrite existing log files
  bool allow_outside_out = false;  // LOG files may be absolute or climb out of output_dir
  /// The experiment to compile when the file has several (default: the first).
  std::string experiment;
  const sim::ClassRegistry* registry = nullptr;  // default: ClassRegistry::builtin()
  /// Controller classes (default: ControllerRegistry::global(), copied; plugins load into the copy).
  const control::ControllerRegistry* controllers = nullptr;
  /// Plugins (controller, sensor and actuator classes) to load before compiling (`chitin run --plugin PATH`).
  std::vector<std::string> plugins;
  /// Compiles `source = "file.cpp";` of controllers, sensors and actuators; without one, such a stub is an error.
  std::shared_ptr<ControllerSourceCompiler> source_compiler;
  /// `chitin check`: compile as for a run, but as a check of the file on its
  /// own: a file without EXPERIMENT (a robot to include) is no error, and an
  /// existing log file is a warning (a run may give --force). Nothing is
  /// written either way; log folders are only checked to be creatable.
  bool dry_run = false;
};

/// Where each object of the description went in the runtime.
struct ObjectIds {
  std::map<std::string, int> robots;     // ROBOT path -> robot id
  std::map<std::string, int> bodies;     // BODY and LINK path -> body id
  std::map<std::string, int> contacts;   // CONTACT path -> contact id
  std::map<std::string, int> sensors;    // SENSOR path -> index in SimulationSpec::sensors
  std::map<std::string, int> actuators;  // ACTUATOR path -> index in SimulationSpec::actuators
  std::map<std::string, int> materials;  // MATERIAL path -> material index
};

/// An input slot (Joint_GoalAngle, TorqueMotor.command ...) given a value before the run.
struct InitialInput {
  std::string path;
  sim::FeatureRef ref;
  std::vector<double> values;
};

/// Everything `chitin run` needs.
struct CompiledExperiment {
  Model model;
  sim::SimulationSpec spec;
  FeatureRegistry features;
  ObjectIds ids;
  std::vector<InitialInput> initial_inputs;
  std::string experiment;  // path of the EXPERIMENT compiled ("" if the file has none)
  std::uint64_t seed = 0;  // 0 .. 2^64 - 1; every random stream derives from it
  /// Sizes computed in the last phase, for summaries.
  int nsensor = 0, nactuator = 0, nlog = 0, nperturbation = 0;
  /// The EXPERIMENTs of the file other than the one compiled (only one runs).
  std::vector<std::string> experiments_not_run;

  /// The controller stubs, ready for control::Scheduler::build.
  control::ControlSpec control;
  /// The classes the stubs were checked against (the global registry plus plugins).
  std::shared_ptr<control::ControllerRegistry> controller_classes;
  /// Holds the code of `source` controllers (their classes are in controller_classes).
  std::shared_ptr<ControllerSourceCompiler> source_compiler;
  /// The sensor and actuator classes (CompileOptions::registry or the built-ins,
  /// plus those of plugins and `source =` files); makeSimulation's default.
  /// Declared after source_compiler, so it goes first: the factories of
  /// `source =` classes are code that source_compiler holds.
  std::shared_ptr<sim::ClassRegistry> sensor_classes;
  /// Holds generated code that controller_classes, generated_tick and
  /// model.compiled_dynamics point into (the JIT backend's module); declared
  /// before `schedulers`, so the instances go first.
  std::vector<std::shared_ptr<void>> generated_code;
  /// FeatureSource::ControllerPort slot i: (controller path, port name).
  std::vector<std::pair<std::string, std::string>> controller_ports;
  /// FeatureSource::ControllerSteps slot i: the controller path whose step() count it reads.
  std::vector<std::string> controller_steps;
  /// One scheduler per simulation made by makeSimulation, kept alive here: a
  /// simulation must not outlive the experiment it was made from.
  mutable std::vector<std::unique_ptr<control::Scheduler>> schedulers;
  /// Generated code for the controllers' tick (the JIT backend, a built
  /// executable): makeSimulation's schedulers run it. Empty: the general tick.
  control::GeneratedTick generated_tick;
  /// Generated log sampling (the JIT backend, a built executable): makeSimulation installs it.
  sim::GeneratedLogSampler generated_log_sampler;
  /// Why the last makeSimulation could not use generated_log_sampler ("" = it could, or there is none).
  mutable std::string generated_log_sampler_refused;
  /// Why the last makeSimulation could not use generated_tick (it was made
  /// for other controllers or channels, e.g. after a --set of a channel
  /// property in a built executable); its scheduler runs the general tick.
  mutable std::string generated_tick_refused;
};

/// A seed written as decimal digits, 0 .. 2^64 - 1 (no sign, no exponent);
/// nullopt for anything else or a larger number.
std::optional<std::uint64_t> parseSeed(std::string_view text);

/// Compiles `description` (a complete front-end result without errors).
/// Returns nullptr when errors were reported to `diags`.
std::unique_ptr<CompiledExperiment> compileModel(const CheckedDescription& description, DiagnosticEngine& diags,
                                                 const CompileOptions& options = {});

/// The controllers' tick as the scheduler of makeSimulation will run it (for
/// the code generator); nullopt when the experiment has no controllers.
/// Throws sim::SimulationError as makeSimulation does.
std::optional<control::TickProgram> tickProgram(const CompiledExperiment& experiment);

/// Creates the simulation for a compiled experiment, with a fresh controller
/// scheduler (stored in `experiment.schedulers`) attached, and writes its
/// initial inputs. Throws what the Simulation constructor throws.
std::unique_ptr<sim::Simulation> makeSimulation(const CompiledExperiment& experiment,
                                                const sim::ClassRegistry* registry = nullptr);

}  // namespace chitin::model
