// Phases 4b and 11: the EXPERIMENT. Timing comes first (the physics checks
// need the time step): duration, timestep, integrator (euler = semi-implicit
// Euler, rk4, dopri5 = adaptive Dormand-Prince 5(4)) and seed, each replaceable
// from the command line. After the model is built: PERTURB pulses, LOG files
// and the inputs given a value at t = 0.
//
// Errors: a duration that is not positive, shorter than one time step or of
// more than kMaxRunSteps steps (+inf runs until interrupted); a seed that is
// not a whole number 0 .. 2^64 - 1; a LOG interval of more than
// kMaxPeriodTicks steps. Warning: more than kManyRunSteps steps. Times become
// tick counts only through countSteps (chitin/time_steps.h).
//
// LOG: `record` lists features (wildcards already expanded by the front end;
// a whole object stands for all its state features). `interval` is rounded to
// a whole number of time steps (at least one). The format is `format` when it
// is written, else the file's extension (.mat: MATLAB, anything else: CSV).
// Files go into CompileOptions::output_dir; an existing file is an error unless
// `force` is set.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <set>

#include "chitin/time_steps.h"
#include "diagnostics/suggest.h"
#include "model/context.h"

namespace chitin::model {
namespace {

sim::LogSignal signalOf(const FeatureEntry& e) {
  sim::LogSignal s;
  s.feature = *e.ref;
  s.path = e.path;
  s.unit = e.unit;
  return s;
}

void compileLog(Context& c, const Object& log, std::set<std::string>& files) {
  sim::LogSpec spec;
  const std::string file = c.text(log, "file");
  if (file.empty()) {
    c.error(log, "file", "the file of " + log.describe() + " must not be empty");
    return;
  }
  std::filesystem::path path(file);
  if (path.is_relative()) path = std::filesystem::path(c.options.output_dir) / path;
  spec.file = path.lexically_normal().string();
  if (!files.insert(spec.file).second) {
    c.error(log, "file", "two LOG blocks write '" + spec.file + "'");
    return;
  }
  // Format: written `format`, else by extension.
  std::string ext = path.extension().string();
  for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (c.given(log, "format")) {
    spec.format = c.text(log, "format") == "mat" ? sim::LogFormat::Mat : sim::LogFormat::Csv;
    const bool mismatch = (spec.format == sim::LogFormat::Mat && ext == ".csv") ||
                          (spec.format == sim::LogFormat::Csv && ext == ".mat");
    if (mismatch)
      c.warning(log, "format", "'" + file + "' is written as " + c.text(log, "format") + " despite its extension");
  } else {
    spec.format = ext == ".mat" ? sim::LogFormat::Mat : sim::LogFormat::Csv;
  }
  const double interval = c.number(log, "interval", 0.01);
  const StepCount ticks = countSteps(interval, c.timestep, kMaxPeriodTicks);
  if (ticks.status == StepCount::Status::TooMany) {
    c.error(log, "interval", "the interval of " + log.describe() + " is more than " +
                                 std::to_string(kMaxPeriodTicks) + " time steps")
        .note("the longest interval at this time step is " +
              secondsText(static_cast<double>(kMaxPeriodTicks) * c.timestep));
    return;
  }
  spec.interval = static_cast<int>(std::max<std::int64_t>(1, ticks.steps));
  if (interval > 0 && std::abs(spec.interval * c.timestep - interval) > 1e-3 * interval)
    c.warning(log, "interval", "the interval of " + log.describe() + " is rounded to " +
                                   std::to_string(spec.interval) + " time steps (" +
                                   std::to_string(spec.interval * c.timestep) + " s)");
  spec.force = c.options.force;

  // Signals from the front end's resolution of `record`.
  const PropertySlot* record = log.property("record");
  std::set<std::string> seen;
  auto add = [&](const FeatureEntry& e, SourceRange at) {
    if (!seen.insert(e.path).second) return;
    if (!e.ref) {
      if (e.isParameter()) {
        c.diags.error(at, "'" + e.path + "' is a parameter of the description, constant during the run: log a "
                                         "state feature instead");
      } else {
        c.diags.error(at, "'" + e.path + "' has no value during the run: " + e.object->describe() +
                              " is not simulated");
      }
      return;
    }
    spec.signals.push_back(signalOf(e));
  };
  if (record != nullptr && record->stmt != nullptr) {
    for (const ResolvedReference* r : c.names.resolutionsOf(record->stmt)) {
      for (const ResolvedTarget& t : r->targets) {
        if (t.tail == ResolvedTarget::Tail::Object) {
          // A whole object: every state feature it has at runtime.
          int n = 0;
          for (const FeatureEntry* e : c.out.features.of(t.object)) {
            if (e->isParameter() || !e->ref) continue;
            add(*e, r->range);
            ++n;
          }
          if (n == 0 && !(r->written.size() > 1 && std::find(r->written.begin(), r->written.end(), "*") !=
                                                         r->written.end()))
            c.diags.error(r->range, "'" + t.object->path + "' has no state features to log");
          continue;
        }
        const std::string p = t.object->path + "." + t.feature;
        const FeatureEntry* e = c.out.features.find(p);
        if (e == nullptr) {
          Diagnostic& d = c.diags.error(r->range, "'" + p + "' is not simulated by this runtime");
          std::vector<std::string> have, all;
          for (const FeatureEntry* f : c.out.features.of(t.object)) {
            all.push_back(f->name);
            if (!f->isParameter()) have.push_back(f->name);
          }
          if (auto best = nearest(t.feature, all)) d.note("did you mean '" + *best + "'?");
          if (!have.empty()) d.note("state features of " + t.object->describe() + ": " + quotedList(have, 40));
          continue;
        }
        add(*e, r->range);
      }
    }
  }
  if (spec.signals.empty()) return;  // errors reported above
  if (!spec.force && std::filesystem::exists(spec.file)) {
    c.error(log, "file", "log file '" + spec.file + "' exists")
        .note("use --force to overwrite it, or --out DIR to write the logs elsewhere");
    return;
  }
  c.out.spec.logs.push_back(std::move(spec));
}

}  // namespace

namespace {

std::string plain(double x) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", x);
  return buffer;
}

/// The run's length: positive, at least one time step, at most kMaxRunSteps
/// steps; +infinity runs until interrupted. Warns past kManyRunSteps steps.
void checkDuration(Context& c, double duration) {
  const Object* e = c.experiment;
  const bool from_command_line = c.options.duration.has_value();
  auto report = [&](const std::string& message) -> Diagnostic& {
    if (from_command_line) return c.diags.error(SourceRange{}, "--duration: " + message);
    return c.error(*e, "duration", message);
  };
  const std::string what = from_command_line ? "the duration" : "the duration of " + e->describe();
  if (!(duration > 0)) {
    report(what + " must be positive");
    return;
  }
  if (std::isinf(duration) || !(c.timestep > 0)) return;  // inf: until interrupted
  const StepCount n = countSteps(duration, c.timestep, kMaxRunSteps);
  if (n.status == StepCount::Status::TooMany) {
    report(what + " (" + secondsText(duration) + ") is more than " + std::to_string(kMaxRunSteps) +
           " time steps of " + secondsText(c.timestep))
        .note("the longest run at this time step is " + secondsText(static_cast<double>(kMaxRunSteps) * c.timestep) +
              "; `--duration inf` runs until interrupted");
    return;
  }
  if (duration < c.timestep) {
    report(what + " (" + secondsText(duration) + ") is shorter than one time step (" + secondsText(c.timestep) + ")");
    return;
  }
  if (n.steps > kManyRunSteps) {
    Diagnostic& d = from_command_line
                        ? c.diags.warning(SourceRange{}, "--duration: " + std::to_string(n.steps) + " time steps")
                        : c.warning(*e, "duration", what + " is " + std::to_string(n.steps) + " time steps");
    d.note("more than " + std::to_string(kManyRunSteps) + " steps of " + secondsText(c.timestep) +
           " take hours; is the time step meant to be this small?");
  }
}

/// The seed: a whole number from 0 to 2^64 - 1. A plain integer literal is
/// read from its text (a double holds integers exactly only up to 2^53).
void compileSeed(Context& c) {
  const Object* e = c.experiment;
  if (c.options.seed) {
    c.out.seed = *c.options.seed;
    return;
  }
  c.out.seed = 0;
  if (e == nullptr || !c.given(*e, "seed")) return;
  const SourceRange at = c.where(*e, "seed");
  if (at.valid() && at.line == at.end_line && at.file < c.diags.sources().size()) {
    const std::string_view line = c.diags.sources().file(at.file).line(at.line);
    if (at.col >= 1 && at.end_col <= line.size() + 1 && at.col < at.end_col) {
      const std::string_view text = line.substr(at.col - 1, at.end_col - at.col);
      if (!text.empty() && text.find_first_not_of("0123456789") == std::string_view::npos) {
        if (const std::optional<std::uint64_t> v = parseSeed(text)) {
          c.out.seed = *v;
          return;
        }
        c.error(*e, "seed", "the seed " + std::string(text) + " is larger than the largest seed, " +
                                std::to_string(std::numeric_limits<std::uint64_t>::max()));
        return;
      }
    }
  }
  const double x = c.number(*e, "seed");
  // 2^64 is the first double past the range; every double below it that is whole fits.
  if (!(x >= 0) || !(x < 18446744073709551616.0) || std::floor(x) != x) {
    c.error(*e, "seed", "the seed must be a whole number from 0 to " +
                            std::to_string(std::numeric_limits<std::uint64_t>::max()) + ", got " + plain(x));
    return;
  }
  c.out.seed = static_cast<std::uint64_t>(x);
}

}  // namespace

std::optional<std::uint64_t> parseSeed(std::string_view text) {
  if (text.empty() || text.size() > 20 || text.find_first_not_of("0123456789") != std::string_view::npos)
    return std::nullopt;
  std::uint64_t v = 0;
  for (char ch : text) {
    const std::uint64_t digit = static_cast<std::uint64_t>(ch - '0');
    if (v > (std::numeric_limits<std::uint64_t>::max() - digit) / 10) return std::nullopt;
    v = v * 10 + digit;
  }
  return v;
}

void compileTiming(Context& c) {
  const Object* e = c.experiment;
  if (e == nullptr && !c.options.duration) {
    c.diags.error(SourceRange{}, "nothing to run: the description has no EXPERIMENT block")
        .note("add `EXPERIMENT name { duration = 1 s; }`, or give a duration on the command line");
  }
  c.timestep = e ? c.number(*e, "timestep", 1e-4) : 1e-4;
  if (!(c.timestep > 0) || !std::isfinite(c.timestep)) c.error(*e, "timestep", "the time step must be positive");
  double duration = e ? c.number(*e, "duration", 1) : 0;
  if (c.options.duration) duration = *c.options.duration;
  if (e || c.options.duration) checkDuration(c, duration);
  c.out.spec.duration = duration;
  Options& opt = c.builder.options();
  opt.timestep = c.timestep;
  const std::string integrator = e ? c.text(*e, "integrator") : "rk4";
  opt.integrator = integrator == "euler"    ? Integrator::SemiImplicitEuler
                   : integrator == "dopri5" ? Integrator::DormandPrince54
                                            : Integrator::RungeKutta4;
  compileSeed(c);
}

void compileExperiment(Context& c) {
  if (c.experiment) {
    std::set<std::string> files;
    for (const Object* child : c.experiment->children) {
      if (child->kind == "LOG") {
        compileLog(c, *child, files);
      } else if (child->kind == "PERTURB") {
        const Object* body = c.reference(*child, "body");
        if (body == nullptr || !c.out.ids.bodies.count(body->path)) continue;  // reported by the front end
        sim::PerturbationSpec p;
        p.body = c.out.ids.bodies.at(body->path);
        p.start = c.number(*child, "at");
        p.duration = c.number(*child, "duration");
        if (p.duration < 0) c.error(*child, "duration", "the duration of " + child->describe() + " must not be negative");
        if (p.duration == 0) p.duration = c.timestep;  // one time step
        if (p.start < 0) c.error(*child, "at", "the start of " + child->describe() + " must not be negative");
        p.force = c.vec3(*child, "force");
        p.torque = c.vec3(*child, "torque");
        p.point = c.vec3(*child, "point");
        c.out.spec.perturbations.push_back(p);
      }
    }
  }
  // --set on inputs: their values at t = 0.
  for (const ParameterOverride& o : c.input_overrides) {
    const FeatureEntry* e = c.out.features.find(o.path);
    if (e == nullptr || !e->ref) {
      c.diags.error(o.range, "'" + o.path + "' has no value during the run: its object is not simulated");
      continue;
    }
    c.out.initial_inputs.push_back({o.path, *e->ref, numbers(o.value)});
  }
}

}  // namespace chitin::model
