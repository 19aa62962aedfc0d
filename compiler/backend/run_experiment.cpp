#include "backend/run_experiment.h"

#include "backend/stop_signals.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <sstream>

#include "parse/parse.h"
#include "passes/evaluate_expression.h"

namespace chitin::backend {
namespace {

struct ProgressState {
  bool shown = false;
};

void drawProgress(const sim::Progress& p, void* user) {
  auto* state = static_cast<ProgressState*>(user);
  if (p.wall_time < 1.0 && !state->shown) return;  // short runs stay quiet
  state->shown = true;
  const double rtf_now = p.wall_time > 0 ? p.simulated_time / p.wall_time : 0;
  if (std::isinf(p.duration)) {  // --duration inf: no end to show
    std::fprintf(stderr, "\r%.2f s simulated, until interrupted  (%.2fx real time)", p.simulated_time, rtf_now);
    std::fflush(stderr);
    return;
  }
  const double fraction = p.duration > 0 ? std::min(1.0, p.simulated_time / p.duration) : 0;
  const int width = 30;
  const int filled = static_cast<int>(fraction * width + 0.5);
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.append(static_cast<std::size_t>(width - filled), '.');
  const double rtf = p.wall_time > 0 ? p.simulated_time / p.wall_time : 0;
  std::fprintf(stderr, "\r[%s] %3.0f%%  %.2f / %.2f s  (%.2fx real time)", bar.c_str(), fraction * 100,
               p.simulated_time, p.duration, rtf);
  std::fflush(stderr);
}

const char* integratorName(Integrator i) {
  switch (i) {
    case Integrator::SemiImplicitEuler: return "euler";
    case Integrator::RungeKutta4: return "rk4";
    case Integrator::DormandPrince54: return "dopri5";
  }
  return "?";
}

void printDiagnostics(const DiagnosticEngine& diags) {
  diags.render(std::cerr, useColour(STDERR_FILENO));
  std::cerr.flush();
}

void printSummary(const std::string& title, const RunOptions& o, const model::CompiledExperiment& x,
                  const sim::Simulation& simulation, const sim::RunSummary& s, const DynamicsBackend& backend) {
  std::ostream& out = std::cout;
  out << title << ": " << o.file;
  if (!x.experiment.empty()) out << ", experiment '" << x.experiment << "'";
  out << "\n";
  out << "  simulated  " << formatSeconds(s.simulated_time) << " in " << s.steps << (s.steps == 1 ? " step (" : " steps (")
      << x.model.opt.timestep * 1e3 << " ms, " << integratorName(x.model.opt.integrator) << ")";
  if (s.interrupted) out << (std::isinf(x.spec.duration) ? ", until interrupted" : ", interrupted");
  if (s.diverged) out << ", diverged";
  out << "\n";
  out << "  backend    " << backend.summary() << "\n";
  out << "  wall time  " << formatSeconds(s.wall_time) << ", real-time factor ";
  const auto precision = out.precision(3);
  out << s.real_time_factor << "\n";
  out.precision(precision);
  out << "  model      " << x.model.nbody << " bodies, " << x.model.nv << " dofs, " << x.model.ncontact
      << " contacts, " << x.nsensor << " sensors, " << x.nactuator << " actuators, seed " << x.seed << "\n";
  for (int i = 0; i < x.nlog; ++i) {
    const sim::LogWriter& log = simulation.log(i);
    out << "  log        " << log.path() << " (" << log.rowCount() << " rows, " << log.columns().size()
        << " columns)\n";
  }
  if (!s.log_error.empty()) out << "  error      " << s.log_error << "\n";
  if (s.warnings.empty() && s.log_error.empty()) {
    out << "  warnings   none\n";
  } else {
    for (const std::string& w : s.warnings) out << "  warning    " << w << "\n";
  }
  for (const std::string& n : s.notes) out << "  note       " << n << "\n";
}

// The --out folder and the folder of every log file (the model compiler
// checked they can be made).
bool createLogFolders(const RunOptions& o, const model::CompiledExperiment& x) {
  std::vector<std::filesystem::path> folders;
  if (!o.out.empty()) folders.emplace_back(o.out);
  for (const sim::LogSpec& log : x.spec.logs) folders.push_back(std::filesystem::path(log.file).parent_path());
  for (const std::filesystem::path& folder : folders) {
    std::error_code ec;
    if (folder.empty()) continue;
    std::filesystem::create_directories(folder, ec);
    if (ec) {
      std::cerr << "chitin: error: cannot create the folder '" << folder.string() << "': " << ec.message() << "\n";
      return false;
    }
  }
  return true;
}

// A command-line value parsed and evaluated as a property value is (units,
// arithmetic; a bare number is SI); nullopt after errors, which go to `diags`.
std::optional<Value> evaluateCommandLineValue(FileId file, SourceManager& sources, DiagnosticEngine& diags) {
  const std::size_t before = diags.errorCount();
  std::optional<ast::Expr> expr = parseExpression(file, sources, diags);
  if (!expr || diags.errorCount() > before) return std::nullopt;
  Value v = evaluate(*expr, Scope{}, diags);
  if (v.error || diags.errorCount() > before) return std::nullopt;
  return v;
}

}  // namespace

std::string formatSeconds(double s) {
  std::ostringstream out;
  out.precision(4);
  out << s << " s";
  return out.str();
}

std::optional<double> parseTimeOption(const std::string& text, std::string* error) {
  std::string word;
  for (char ch : text)
    if (ch != ' ') word += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (word == "inf" || word == "infinity") return std::numeric_limits<double>::infinity();
  SourceManager sources;
  DiagnosticEngine diags(sources);
  const std::optional<Value> value = evaluateCommandLineValue(sources.add("<command line>", text), sources, diags);
  if (!value) {
    *error = "'" + text + "' is not a time" +
             (diags.diagnostics().empty() ? std::string() : ": " + diags.diagnostics().front().message);
    return std::nullopt;
  }
  const Value& v = *value;
  if (v.kind != Value::Kind::Number || !(v.bare || v.dimension == Dimension::time1())) {
    *error = "'" + text + "' is not a time" +
             (v.kind == Value::Kind::Number ? " (its unit is " + v.dimension.str() + ")" : std::string()) +
             "; write seconds with a unit, e.g. 2s, 2 s, 500ms, or inf";
    return std::nullopt;
  }
  return v.number;
}

void RunArguments::configure(CLI::App& app, bool with_file, bool for_check) {
  if (with_file) app.add_option("FILE", raw_.file, "description file (.chitin)")->required();
  duration_option_ = app.add_option("--duration", duration_,
                                    "simulated time, units as in the language (2s, 500ms; bare: seconds; inf: "
                                    "until interrupted); replaces the experiment's")
                         ->type_name("TIME")
                         ->check([](const std::string& text) {
                           std::string error;
                           return parseTimeOption(text, &error) ? std::string() : error;
                         });
  app.add_option("--set", raw_.sets, "replace a parameter before the run: PATH=VALUE, units allowed (1.2kg)")
      ->type_name("PATH=VALUE");
  seed_option_ = app.add_option("--seed", seed_, "seed of the random number generator: a whole number 0 .. 2^64-1")
                     ->type_name("N")
                     ->check([](const std::string& text) {
                       return model::parseSeed(text) ? std::string()
                                                     : "'" + text + "' is not a seed: a whole number from 0 to " +
                                                           std::to_string(std::numeric_limits<std::uint64_t>::max());
                     });
  app.add_option("--out", raw_.out, "folder for the log files (default: the current folder)")->type_name("DIR");
  app.add_option("--experiment", raw_.experiment, "which EXPERIMENT to run (default: the first)");
  app.add_option("--plugin", raw_.plugins, "load controller, sensor and actuator classes from a shared library (repeatable)")
      ->type_name("LIB.so");
  app.add_flag("--force", raw_.force, "overwrite existing log files");
  app.add_flag("--allow-outside-out", raw_.allow_outside_out,
               "let LOG files be absolute paths or climb out of --out with ..");
  if (!for_check) app.add_flag("--quiet", raw_.quiet, "no progress bar and no summary");
}

RunOptions RunArguments::options() const {
  RunOptions o = raw_;
  std::string unused;
  if (duration_option_ != nullptr && duration_option_->count() > 0) o.duration = parseTimeOption(duration_, &unused);
  if (seed_option_ != nullptr && seed_option_->count() > 0) o.seed = model::parseSeed(seed_);
  return o;
}

void modelOptions(const RunOptions& o, std::shared_ptr<model::ControllerSourceCompiler> controller_sources,
                  bool dry_run, model::CompileOptions& options) {
  options.duration = o.duration;
  options.seed = o.seed;
  options.output_dir = o.out.empty() ? "." : o.out;
  options.force = o.force;
  options.allow_outside_out = o.allow_outside_out;
  options.experiment = o.experiment;
  options.plugins = o.plugins;
  options.source_compiler = std::move(controller_sources);
  options.dry_run = dry_run;
}

bool parseRunSets(const RunOptions& o, SourceManager& sources, DiagnosticEngine& diags,
                  model::CompileOptions& options, std::map<std::string, ConstOverride>& consts) {
  if (!parseSets(o.sets, sources, diags, options)) return false;
  consts = takeConstOverrides(options);
  return true;
}

bool parseSets(const std::vector<std::string>& sets, SourceManager& sources, DiagnosticEngine& diags,
               model::CompileOptions& options) {
  bool ok = true;
  for (const std::string& s : sets) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == s.size()) {
      diags.error(SourceRange{}, "--set expects PATH=VALUE, got '" + s + "'");
      ok = false;
      continue;
    }
    const std::string path = s.substr(0, eq);
    const std::string text = s.substr(eq + 1);
    // The whole argument, so messages about the path can quote it.
    FileId whole = sources.add("<command line>", s);
    FileId value_file = sources.add("<command line>", text);
    std::optional<Value> v = evaluateCommandLineValue(value_file, sources, diags);
    if (!v) {
      ok = false;
      continue;
    }
    model::ParameterOverride o;
    o.path = path;
    o.value = std::move(*v);
    o.range = SourceRange{whole, 1, 1, 1, static_cast<std::uint32_t>(eq + 1)};
    options.overrides.push_back(std::move(o));
  }
  return ok;
}

std::map<std::string, ConstOverride> takeConstOverrides(model::CompileOptions& options) {
  std::map<std::string, ConstOverride> consts;
  std::vector<model::ParameterOverride> rest;
  for (model::ParameterOverride& o : options.overrides) {
    if (o.path.find('.') == std::string::npos)
      consts[o.path] = ConstOverride{std::move(o.value), o.range};  // the last one wins, as for parameters
    else
      rest.push_back(std::move(o));
  }
  options.overrides = std::move(rest);
  return consts;
}

int runExperiment(const RunOptions& o, const FrontEndOptions& front_end, DynamicsBackend& backend,
                  const std::string& title, std::shared_ptr<model::ControllerSourceCompiler> controller_sources) {
  StopSignals signals;  // first, so a signal during compilation stops the run before its first step
  SourceManager sources;
  DiagnosticEngine diags(sources);
  // --set first: a const it replaces must be known before the front end evaluates constants.
  model::CompileOptions options;
  std::map<std::string, ConstOverride> consts;
  if (!parseRunSets(o, sources, diags, options, consts)) {
    printDiagnostics(diags);
    return 1;
  }
  FrontEndOptions with_consts = front_end;
  with_consts.const_overrides = &consts;
  auto description = runFrontEnd(o.file, with_consts, sources, diags);
  if (!description || diags.hasErrors()) {
    printDiagnostics(diags);
    return 1;
  }

  modelOptions(o, std::move(controller_sources), /*dry_run=*/false, options);
  auto compiled = model::compileModel(*description, diags, options);
  printDiagnostics(diags);
  if (!compiled || !createLogFolders(o, *compiled)) return 1;
  if (!o.quiet)
    for (const std::string& e : compiled->experiments_not_run)
      std::cerr << "chitin: note: " << e << " is not run: only the first EXPERIMENT runs (choose with --experiment NAME)\n";

  const std::size_t errors_before = diags.errorCount();
  const int prepared = backend.prepare(*compiled, *description, sources, diags, o);
  if (diags.errorCount() > errors_before) printDiagnostics(diags);
  if (prepared != 0) return prepared;

  std::unique_ptr<sim::Simulation> simulation;
  try {
    simulation = model::makeSimulation(*compiled);
  } catch (const sim::LogError& e) {
    std::cerr << "chitin: error: " << e.what() << "\n";
    return 1;
  } catch (const sim::SimulationError& e) {
    std::cerr << "chitin: error: " << e.what() << "\n";
    return 1;
  }

  if (!compiled->generated_log_sampler_refused.empty() && !o.quiet)
    std::cerr << "chitin: note: the logs are sampled by the general code, not the generated one ("
              << compiled->generated_log_sampler_refused << ")\n";
  if (!compiled->generated_tick_refused.empty() && !o.quiet)
    std::cerr << "chitin: note: the controllers run through the general scheduler, not the generated tick ("
              << compiled->generated_tick_refused << ")\n";

  WatchedSimulation watched(signals, simulation.get());
  ProgressState progress;
  const bool tty = ::isatty(STDERR_FILENO) != 0;
  if (tty && !o.quiet) simulation->setProgressCallback(&drawProgress, &progress);
  sim::RunSummary summary = simulation->run(-1, &signals.flag());
  try {
    simulation->finish();
  } catch (const sim::LogError& e) {
    if (summary.log_error.empty()) summary.log_error = e.what();
  }
  if (progress.shown) std::fprintf(stderr, "\r\033[K");

  if (!o.quiet) printSummary(title, o, *compiled, *simulation, summary, backend);
  // The reason a diverged run stopped (a NaN, a runaway, a controller's NaN output) is its first warning.
  for (std::size_t i = 0; i < summary.warnings.size(); ++i) {
    const bool stop = summary.diverged && i == 0;
    if (stop || o.quiet) std::cerr << (stop ? "chitin: error: " : "chitin: warning: ") << summary.warnings[i] << "\n";
  }
  if (!summary.log_error.empty()) {
    std::cout.flush();
    std::cerr << "chitin: error: " << summary.log_error << "; the run stopped at t = " << summary.simulated_time
              << " s\n";
    return 1;
  }
  if (summary.diverged) return 1;
  return summary.interrupted ? signals.exitStatus() : 0;
}

}  // namespace chitin::backend
