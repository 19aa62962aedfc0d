// Phases 4b and 11: the EXPERIMENT. Timing comes first (the physics checks
// need the time step): duration, timestep, integrator (euler = semi-implicit
// Euler, rk4, dopri5 = adaptive Dormand-Prince 5(4)), its tolerances rtol and
// atol (dopri5 only, positive) and seed, each replaceable from the command
// line. After the model is built: PERTURB pulses, LOG files and the inputs
// given a value at t = 0.
//
// LOG: `record` lists features (wildcards already expanded by the front end;
// a whole object stands for all its state features). `interval` is rounded to
// a whole number of time steps (at least one). The format is `format` when it
// is written, else the file's extension (.mat: MATLAB, anything else: CSV).
// Files go into CompileOptions::output_dir; an existing file is an error unless
// `force` is set.
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include "diagnostics/suggest.h"
#include "model/context.h"
#include "model/unit_slips.h"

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
  warnPeriodLongerThanRun(c, log, "interval");
  spec.interval = std::max(1, static_cast<int>(std::lround(interval / c.timestep)));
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

// `rtol` / `atol`: the adaptive integrator's error control (defaults in the
// schema). Only dopri5 controls its error; a tolerance written for a fixed-step
// integrator would silently do nothing, so it is an error.
void compileTolerances(Context& c, const Object& e, Options& opt) {
  for (const char* name : {"rtol", "atol"}) {
    const double tolerance = c.number(e, name, 0);
    if (c.given(e, name) && opt.integrator != Integrator::DormandPrince54) {
      c.error(e, name, std::string("'") + name + "' applies only to the adaptive integrator, but " + e.describe() +
                           " integrates with '" + c.text(e, "integrator") + "' (fixed steps)")
          .note("write `integrator = dopri5;` to control the error, or remove '" + std::string(name) + "'");
      continue;
    }
    if (!(tolerance > 0) || !std::isfinite(tolerance)) {
      std::ostringstream got;
      got << tolerance;
      c.error(e, name, std::string("'") + name + "' must be a positive number, got " + got.str());
      continue;
    }
    (std::string(name) == "rtol" ? opt.dp_relative_tolerance : opt.dp_absolute_tolerance) = tolerance;
  }
}

}  // namespace

void compileTiming(Context& c) {
  const Object* e = c.experiment;
  double duration = e ? c.number(*e, "duration", 1) : 0;
  if (c.options.duration) duration = *c.options.duration;
  if (e == nullptr && !c.options.duration) {
    c.diags.error(SourceRange{}, "nothing to run: the description has no EXPERIMENT block")
        .note("add `EXPERIMENT name { duration = 1 s; }`, or give a duration on the command line");
  }
  if (!(duration > 0) && (e || c.options.duration)) {
    if (c.options.duration)
      c.diags.error(SourceRange{}, "the duration must be positive");
    else
      c.error(*e, "duration", "the duration of " + e->describe() + " must be positive");
  }
  c.out.spec.duration = duration;
  c.timestep = e ? c.number(*e, "timestep", 1e-4) : 1e-4;
  if (!(c.timestep > 0)) c.error(*e, "timestep", "the time step must be positive");
  Options& opt = c.builder.options();
  opt.timestep = c.timestep;
  const std::string integrator = e ? c.text(*e, "integrator") : "rk4";
  opt.integrator = integrator == "euler"    ? Integrator::SemiImplicitEuler
                   : integrator == "dopri5" ? Integrator::DormandPrince54
                                            : Integrator::RungeKutta4;
  if (e) compileTolerances(c, *e, opt);
  c.out.seed = e ? std::lround(c.number(*e, "seed")) : 0;
  if (c.options.seed) c.out.seed = *c.options.seed;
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
