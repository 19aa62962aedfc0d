// Phases 4b and 11: the EXPERIMENT. Timing comes first (the physics checks
// need the time step): duration, timestep, integrator (euler = semi-implicit
// Euler, rk4, dopri5 = adaptive Dormand-Prince 5(4)), its tolerances rtol and
// atol (dopri5 only, positive) and seed, each replaceable from the command
// line. After the model is built: PERTURB pulses, LOG files and the inputs
// given a value at t = 0.
//
// LOG: `record` lists features (wildcards already expanded by the front end;
// a whole object stands for all its state features; a path may end with a
// component, `Contact_Force.z`). `interval` is rounded to a whole number of
// time steps (at least one); `mode = mean` writes each interval's mean. The format is `format` when it
// is written, else the file's extension (.mat: MATLAB, anything else: CSV).
// Files go into CompileOptions::output_dir and stay inside it (an absolute
// path or one climbing out with ".." is an error unless allow_outside_out or
// the path came from --set); a name part over NAME_MAX or a path over
// PATH_MAX is an error; so is a file whose folder could not be created (the
// run creates it; the compiler only checks); an existing file is an error
// unless `force` is set (a warning in a dry run), and anything but a regular
// file is an error even then.
#include <unistd.h>

#include <climits>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include "diagnostics/suggest.h"
#include "model/context.h"
#include "model/unit_slips.h"

namespace chitin::model {
namespace {

sim::LogSignal signalOf(const FeatureEntry& e, const sim::FeatureRef& ref, const std::string& component) {
  sim::LogSignal s;
  s.feature = ref;
  s.path = component.empty() ? e.path : e.path + "." + component;
  s.unit = e.unit;
  return s;
}

// Where a LOG's file goes: `file` inside the output folder. Reports a name
// no file system takes (a part over NAME_MAX, the whole over PATH_MAX) and,
// unless --allow-outside-out or the file came from the command line (--set),
// a path that is absolute or climbs out with "..". Empty on error.
std::string logPath(Context& c, const Object& log, const std::string& file) {
  if (file.empty()) {
    c.error(log, "file", "the file of " + log.describe() + " must not be empty");
    return "";
  }
  const std::filesystem::path written(file);
  for (const std::filesystem::path& part : written) {
    if (part.native().size() <= NAME_MAX) continue;
    c.error(log, "file", "the file of " + log.describe() + " has a name part of " +
                             std::to_string(part.native().size()) + " bytes; file systems allow at most " +
                             std::to_string(NAME_MAX) + " (NAME_MAX) between slashes");
    return "";
  }
  const std::filesystem::path out(c.options.output_dir);
  const std::filesystem::path path = (written.is_relative() ? out / written : written).lexically_normal();
  if (path.native().size() >= PATH_MAX) {
    c.error(log, "file", "the path of " + log.describe() + " is " + std::to_string(path.native().size()) +
                             " bytes long; file systems allow at most " + std::to_string(PATH_MAX - 1) +
                             " (PATH_MAX)");
    return "";
  }
  const bool from_command_line = c.overrides.count(log.path + ".file") != 0;
  if (!c.options.allow_outside_out && !from_command_line) {
    const std::string where = written.is_absolute() ? "is an absolute path, outside the output folder"
                              : *written.lexically_normal().begin() == ".." ? "climbs out of the output folder"
                                                                             : "";
    if (!where.empty()) {
      c.error(log, "file", "log file '" + file + "' " + where + " '" + c.options.output_dir + "'")
          .note("LOG files are written inside the output folder (--out, default the current folder): give a "
                "path relative to it, or pass --allow-outside-out to write elsewhere");
      return "";
    }
  }
  return path.string();
}

void compileLog(Context& c, const Object& log, std::set<std::string>& files) {
  sim::LogSpec spec;
  const std::string file = c.text(log, "file");
  spec.file = logPath(c, log, file);
  if (spec.file.empty()) return;
  const std::filesystem::path path(spec.file);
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
  spec.mode = c.text(log, "mode") == "mean" ? sim::LogMode::Mean : sim::LogMode::Sample;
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
  auto add = [&](const FeatureEntry& e, SourceRange at, const std::string& component = "") {
    if (!seen.insert(component.empty() ? e.path : e.path + "." + component).second) return;
    if (!e.ref) {
      if (e.isParameter()) {
        c.diags.error(at, "'" + e.path + "' is a parameter of the description, constant during the run: log a "
                                         "state feature instead");
      } else if (c.body_index.count(e.object) && c.bodies[c.body_index.at(e.object)].merged) {
        c.diags.error(at, "'" + e.path + "' has no value during the run: the joint of " + e.object->describe() +
                              " is fixed (the link is merged into " +
                              c.bodies[c.bodies[c.body_index.at(e.object)].host].object->describe() +
                              "); its Link_* features are simulated");
      } else {
        c.diags.error(at, "'" + e.path + "' has no value during the run: " + e.object->describe() +
                              " is not simulated");
      }
      return;
    }
    const std::optional<sim::FeatureRef> ref = componentRef(e, component, at, c.diags);
    if (ref) spec.signals.push_back(signalOf(e, *ref, component));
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
        add(*e, r->range, t.component);
      }
    }
  }
  if (spec.signals.empty()) return;  // errors reported above
  const std::string folder_problem = folderProblem(path.parent_path());
  if (!folder_problem.empty()) {
    c.error(log, "file", "log file '" + spec.file + "' cannot be written: " + folder_problem);
    return;
  }
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::symlink_status(spec.file, ec);
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
    c.error(log, "file", "log file '" + spec.file + "' is " +
                             (std::filesystem::is_symlink(status)     ? "a symbolic link"
                              : std::filesystem::is_directory(status) ? "a folder"
                                                                      : "not a regular file") +
                             "; logs are written to regular files only");
    return;
  }
  if (!spec.force && std::filesystem::exists(status)) {
    const std::string message = "log file '" + spec.file + "' exists";
    const char* how = "use --force to overwrite it, or --out DIR to write the logs elsewhere";
    if (c.options.dry_run) {
      c.warning(log, "file", message + ": `chitin run` will not overwrite it").note(how);
    } else {
      c.error(log, "file", message).note(how);
      return;
    }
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

std::string folderProblem(const std::filesystem::path& folder) {
  namespace fs = std::filesystem;
  fs::path p = folder.empty() ? fs::path(".") : folder;
  for (;;) {
    std::error_code ec;
    const fs::file_status status = fs::status(p, ec);
    if (fs::exists(status)) {
      if (!fs::is_directory(status)) return "'" + p.string() + "' is not a folder";
      if (::access(p.c_str(), W_OK | X_OK) != 0) return "the folder '" + p.string() + "' is not writable";
      return "";
    }
    if (ec && status.type() != fs::file_type::not_found) return "cannot look at '" + p.string() + "': " + ec.message();
    const fs::path up = p.parent_path().empty() ? fs::path(".") : p.parent_path();
    if (up == p) return "'" + p.string() + "' does not exist";
    p = up;
  }
}

void compileTiming(Context& c) {
  const Object* e = c.experiment;
  double duration = e ? c.number(*e, "duration", 1) : 0;
  if (c.options.duration) duration = *c.options.duration;
  if (e == nullptr && !c.options.duration && !c.options.dry_run) {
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
  const std::string& out = c.options.output_dir;
  const std::string out_problem = out.empty() || out == "." ? "" : folderProblem(out);
  if (!out_problem.empty()) c.diags.error(SourceRange{}, "cannot use the output folder '" + out + "': " + out_problem);
  if (c.experiment) {
    std::set<std::string> files;
    for (const Object* child : c.experiment->children) {
      if (child->kind == "LOG") {
        if (out_problem.empty()) compileLog(c, *child, files);
      } else if (child->kind == "PERTURB") {
        const Object* body = c.reference(*child, "body");
        if (body == nullptr || !c.body_index.count(body)) continue;  // reported by the front end
        const BodyPlan& plan = c.bodies[c.body_index.at(body)];   // a fixed link pushes its host
        sim::PerturbationSpec p;
        p.body = plan.id;
        p.start = c.number(*child, "at");
        p.duration = c.number(*child, "duration");
        if (p.duration < 0) c.error(*child, "duration", "the duration of " + child->describe() + " must not be negative");
        if (p.duration == 0) p.duration = c.timestep;  // one time step
        if (p.start < 0) c.error(*child, "at", "the start of " + child->describe() + " must not be negative");
        p.force = c.vec3(*child, "force");
        p.torque = c.vec3(*child, "torque");
        p.point = plan.in_host.actPoint(c.vec3(*child, "point"));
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
