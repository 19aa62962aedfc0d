// chitin run FILE [--duration T] [--set PATH=VALUE]... [--seed N] [--out DIR]
//                 [--force] [--quiet] [--experiment NAME] [--plugin LIB.so]...
//
// Compiles a description (front end, then the model compiler) and runs its
// EXPERIMENT with the general runtime. Logs go into --out (default: the
// current directory) and are never overwritten without --force. SIGINT and
// SIGTERM stop the run cleanly (logs flushed). On a terminal a progress bar
// appears once a run has taken a second. Exit status: 0 done (or stopped by a
// signal), 1 user errors or a diverged run, 2 internal error.
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "cli/command.h"
#include "model/compile_model.h"
#include "parse/parse.h"
#include "passes/evaluate_expression.h"

namespace chitin::cli {
namespace {

std::atomic<bool> g_stop{false};

extern "C" void onSignal(int) { g_stop.store(true); }

struct ProgressState {
  bool shown = false;
};

void drawProgress(const sim::Progress& p, void* user) {
  auto* state = static_cast<ProgressState*>(user);
  if (p.wall_time < 1.0 && !state->shown) return;  // short runs stay quiet
  state->shown = true;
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

std::string formatSeconds(double s) {
  std::ostringstream out;
  out.precision(4);
  out << s << " s";
  return out.str();
}

const char* integratorName(Integrator i) {
  switch (i) {
    case Integrator::SemiImplicitEuler: return "euler";
    case Integrator::RungeKutta4: return "rk4";
    case Integrator::DormandPrince54: return "dopri5";
  }
  return "?";
}

class RunCommand : public Command {
 public:
  std::string name() const override { return "run"; }
  std::string description() const override { return "compile a description and run its experiment"; }

  void configure(CLI::App& app) override {
    app.add_option("FILE", file_, "description file (.chitin)")->required();
    duration_option_ = app.add_option("--duration", duration_, "simulated time in seconds (replaces the experiment's)");
    app.add_option("--set", sets_, "replace a parameter before the run: PATH=VALUE, units allowed (1.2kg)")
        ->type_name("PATH=VALUE");
    seed_option_ = app.add_option("--seed", seed_, "seed of the random number generator");
    app.add_option("--out", out_, "folder for the log files (default: the current folder)")->type_name("DIR");
    app.add_option("--experiment", experiment_, "which EXPERIMENT to run (default: the first)");
    app.add_option("--plugin", plugins_, "load controller classes from a shared library (repeatable)")
        ->type_name("LIB.so");
    app.add_flag("--force", force_, "overwrite existing log files");
    app.add_flag("--quiet", quiet_, "no progress bar and no summary");
  }

  int run(const GlobalOptions& global) override {
    SourceManager sources;
    DiagnosticEngine diags(sources);
    auto description = runFrontEnd(file_, global.frontEnd(), sources, diags);
    if (!description || diags.hasErrors()) {
      printDiagnostics(diags);
      return 1;
    }

    model::CompileOptions options;
    if (duration_option_->count() > 0) options.duration = duration_;
    if (seed_option_->count() > 0) options.seed = seed_;
    options.output_dir = out_.empty() ? "." : out_;
    options.force = force_;
    options.experiment = experiment_;
    options.plugins = plugins_;
    if (!parseSets(sources, diags, options)) {
      printDiagnostics(diags);
      return 1;
    }
    if (!out_.empty()) {
      std::error_code ec;
      std::filesystem::create_directories(out_, ec);
      if (ec) {
        std::cerr << "chitin: error: cannot create the output folder '" << out_ << "': " << ec.message() << "\n";
        return 1;
      }
    }
    auto compiled = model::compileModel(*description, diags, options);
    printDiagnostics(diags);
    if (!compiled) return 1;
    if (!compiled->not_simulated.empty() && !quiet_) {
      std::cerr << "chitin: note: " << compiled->not_simulated.size()
                << " object(s) are checked but not simulated yet:\n";
      for (const std::string& s : compiled->not_simulated) std::cerr << "  " << s << "\n";
    }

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

    ProgressState progress;
    const bool tty = ::isatty(STDERR_FILENO) != 0;
    if (tty && !quiet_) simulation->setProgressCallback(&drawProgress, &progress);
    g_stop.store(false);
    auto previous_int = std::signal(SIGINT, onSignal);
    auto previous_term = std::signal(SIGTERM, onSignal);
    const sim::RunSummary summary = simulation->run(-1, &g_stop);
    simulation->finish();
    std::signal(SIGINT, previous_int);
    std::signal(SIGTERM, previous_term);
    if (progress.shown) std::fprintf(stderr, "\r\033[K");

    if (!quiet_) printSummary(*compiled, *simulation, summary);
    for (const std::string& w : summary.warnings)
      if (quiet_) std::cerr << "chitin: warning: " << w << "\n";
    return summary.diverged ? 1 : 0;
  }

 private:
  /// --set PATH=VALUE: the value is parsed and evaluated like a property value.
  bool parseSets(SourceManager& sources, DiagnosticEngine& diags, model::CompileOptions& options) {
    bool ok = true;
    for (const std::string& s : sets_) {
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
      const std::size_t before = diags.errorCount();
      std::optional<ast::Expr> expr = parseExpression(value_file, sources, diags);
      if (!expr || diags.errorCount() > before) {
        ok = false;
        continue;
      }
      Value v = evaluate(*expr, Scope{}, diags);
      if (v.error || diags.errorCount() > before) {
        ok = false;
        continue;
      }
      model::ParameterOverride o;
      o.path = path;
      o.value = v;
      o.range = SourceRange{whole, 1, 1, 1, static_cast<std::uint32_t>(eq + 1)};
      options.overrides.push_back(std::move(o));
    }
    return ok;
  }

  void printSummary(const model::CompiledExperiment& x, const sim::Simulation& simulation,
                    const sim::RunSummary& s) const {
    std::ostream& out = std::cout;
    out << "chitin run: " << file_;
    if (!x.experiment.empty()) out << ", experiment '" << x.experiment << "'";
    out << "\n";
    out << "  simulated  " << formatSeconds(s.simulated_time) << " in " << s.steps << " steps ("
        << x.model.opt.timestep * 1e3 << " ms, " << integratorName(x.model.opt.integrator) << ")";
    if (s.interrupted) out << ", interrupted";
    if (s.diverged) out << ", diverged";
    out << "\n";
    out << "  wall time  " << formatSeconds(s.wall_time) << ", real-time factor ";
    out.precision(3);
    out << s.real_time_factor << "\n";
    out << "  model      " << x.model.nbody << " bodies, " << x.model.nv << " dofs, " << x.model.ncontact
        << " contacts, " << x.nsensor << " sensors, " << x.nactuator << " actuators, seed " << x.seed << "\n";
    for (int i = 0; i < x.nlog; ++i) {
      const sim::LogWriter& log = simulation.log(i);
      out << "  log        " << log.path() << " (" << log.rowCount() << " rows, " << log.columns().size()
          << " columns)\n";
    }
    if (s.warnings.empty()) {
      out << "  warnings   none\n";
    } else {
      for (const std::string& w : s.warnings) out << "  warning    " << w << "\n";
    }
  }

  std::string file_;
  double duration_ = 0;
  long seed_ = 0;
  CLI::Option* duration_option_ = nullptr;
  CLI::Option* seed_option_ = nullptr;
  std::vector<std::string> sets_;
  std::vector<std::string> plugins_;
  std::string out_;
  std::string experiment_;
  bool force_ = false;
  bool quiet_ = false;
};

}  // namespace
}  // namespace chitin::cli

using chitin::cli::RunCommand;
CHITIN_REGISTER_COMMAND(RunCommand)
