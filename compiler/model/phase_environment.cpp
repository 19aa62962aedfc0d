// Phase 4: the environment: gravity, the MATERIALs (by name, the standard
// library's included), and the terrain parts: GROUND planes (with slope),
// OBSTACLE boxes and TERRAIN height fields.
//
// Materials: `damping` is a linear dashpot c in N s/m. For the Hunt-Crossley
// law the runtime wants d in s/m (F = k x (1 + d xdot)); chitin converts with
// d = c / (k * 1 cm), i.e. the two laws damp alike at 1 cm of penetration.
// The friction anchor spring takes the normal stiffness k and the dashpot c.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "model/context.h"

namespace chitin::model {
namespace {

/// A material from `o`'s MATERIAL properties (a MATERIAL, or a surface with
/// --set overrides of its material's properties), starting from `base`.
contact::Material materialFrom(const Context& c, const Object& o, contact::Material base, double base_damping,
                               bool* changed = nullptr) {
  auto pick = [&](const char* name, double fallback) {
    if (const Value* v = c.value(o, name); v && v->kind == Value::Kind::Number) {
      if (changed) *changed = true;
      return v->number;
    }
    return fallback;
  };
  contact::Material m = base;
  m.stiffness = pick("stiffness", base.stiffness);
  const double damping = pick("damping", base_damping);
  if (const Value* model = c.value(o, "model"); model && model->kind == Value::Kind::Symbol) {
    m.model = model->text() == "huntcrossley" ? contact::NormalModel::HuntCrossley : contact::NormalModel::Linear;
    if (changed && c.given(o, "model")) *changed = true;
  }
  m.mu_static = pick("mu_static", base.mu_static);
  m.mu_dynamic = pick("mu_dynamic", base.mu_dynamic);
  m.adhesion = pick("adhesion", base.adhesion);
  m.damping = m.model == contact::NormalModel::HuntCrossley
                  ? (m.stiffness > 0 ? damping / (m.stiffness * kHuntCrossleyReferenceDepth) : 0)
                  : damping;
  m.tangential_stiffness = m.stiffness;
  m.tangential_damping = damping;
  return m;
}

/// The schema's MATERIAL defaults (the material of a surface that names none).
contact::Material defaultMaterial(double* damping) {
  contact::Material m;
  m.stiffness = 1e5;
  *damping = 1e3;
  m.model = contact::NormalModel::Linear;
  m.mu_static = 0.8;
  m.mu_dynamic = 0.6;
  m.adhesion = 0;
  m.damping = *damping;
  m.tangential_stiffness = m.stiffness;
  m.tangential_damping = *damping;
  return m;
}

void checkMaterial(Context& c, const Object& o, const contact::Material& m, double damping) {
  if (!(m.stiffness > 0)) c.error(o, "stiffness", "the contact stiffness of " + o.describe() + " must be positive");
  if (damping < 0) c.error(o, "damping", "the contact damping of " + o.describe() + " must not be negative");
  if (m.mu_static < 0 || m.mu_dynamic < 0)
    c.error(o, "mu_static", "the friction coefficients of " + o.describe() + " must not be negative");
  else if (m.mu_dynamic > m.mu_static)
    c.error(o, "mu_dynamic", "mu_dynamic of " + o.describe() + " (" + std::to_string(m.mu_dynamic) +
                                 ") exceeds mu_static (" + std::to_string(m.mu_static) + ")");
  if (m.adhesion < 0) c.error(o, "adhesion", "the adhesion of " + o.describe() + " must not be negative");
}

/// Material index of a surface: its MATERIAL (or the default), or a copy
/// with the surface's --set overrides.
int surfaceMaterial(Context& c, const Object& surface) {
  int index = -1;
  double base_damping = 0;
  contact::Material base;
  if (const Object* m = c.reference(surface, "material")) {
    auto it = c.material_index.find(m);
    if (it != c.material_index.end()) {
      index = it->second;
      base = c.material_plans[static_cast<std::size_t>(index)].material;
      base_damping = c.number(*m, "damping");
    }
  }
  if (index < 0) {
    base = defaultMaterial(&base_damping);
    // One shared default material.
    for (std::size_t i = 0; i < c.material_plans.size(); ++i)
      if (c.material_plans[i].name == "<default>") index = static_cast<int>(i);
    if (index < 0) {
      c.material_plans.push_back({"<default>", nullptr, base});
      index = static_cast<int>(c.material_plans.size()) - 1;
    }
  }
  bool changed = false;
  contact::Material own = materialFrom(c, surface, base, base_damping, &changed);
  if (!changed) return index;
  checkMaterial(c, surface, own, c.number(surface, "damping", base_damping));
  c.material_plans.push_back({surface.path + ".material", &surface, own});
  return static_cast<int>(c.material_plans.size()) - 1;
}

bool readHeights(Context& c, const Object& t, const std::string& file, contact::Heightfield& field) {
  std::filesystem::path path(file);
  if (path.is_relative() && t.decl && t.decl->range.valid()) {
    const std::string& from = c.diags.sources().file(t.decl->range.file).path;
    path = std::filesystem::path(from).parent_path() / path;
  }
  std::string ext = path.extension().string();
  if (ext != ".csv" && ext != ".txt") {
    c.error(t, "heightfield", "cannot read the height field '" + file +
                                  "': only CSV files of heights (one row per line) are supported so far");
    return false;
  }
  std::ifstream in(path);
  if (!in) {
    c.error(t, "heightfield", "cannot open the height field '" + path.string() + "'");
    return false;
  }
  std::vector<std::vector<double>> rows;
  std::string line;
  while (std::getline(in, line)) {
    for (char& ch : line)
      if (ch == ',' || ch == ';' || ch == '\t') ch = ' ';
    std::istringstream ls(line);
    std::vector<double> row;
    double x;
    while (ls >> x) row.push_back(x);
    if (!row.empty()) rows.push_back(row);
  }
  if (rows.size() < 2 || rows[0].size() < 2) {
    c.error(t, "heightfield", "the height field '" + file + "' needs at least 2 rows of 2 numbers");
    return false;
  }
  for (const auto& r : rows) {
    if (r.size() != rows[0].size()) {
      c.error(t, "heightfield", "the rows of the height field '" + file + "' have different lengths");
      return false;
    }
  }
  field.ny = static_cast<int>(rows.size());
  field.nx = static_cast<int>(rows[0].size());
  double top = 0;
  for (const auto& r : rows)
    for (double h : r) top = std::max(top, h);
  field.heights.clear();
  for (const auto& r : rows)
    for (double h : r) field.heights.push_back(h);
  const double scale = c.vec3(t, "size").z() / (top > 0 ? top : 1);
  for (double& h : field.heights) h *= scale;
  return true;
}

}  // namespace

void compileEnvironment(Context& c) {
  // Gravity: from the ENVIRONMENT (one may give it).
  const Object* gravity_from = nullptr;
  for (const Object* env : c.environments) {
    if (!c.given(*env, "gravity")) continue;
    if (gravity_from != nullptr) {
      c.error(*env, "gravity", "gravity is given twice").note("first given here", c.where(*gravity_from, "gravity"));
      continue;
    }
    gravity_from = env;
  }
  if (gravity_from) c.gravity = c.vec3(*gravity_from, "gravity");

  // Materials, by path.
  for (const Object* m : c.materials) {
    double damping = c.number(*m, "damping");
    contact::Material base;
    contact::Material mat = materialFrom(c, *m, base, damping);
    checkMaterial(c, *m, mat, damping);
    c.material_index[m] = static_cast<int>(c.material_plans.size());
    c.out.ids.materials[m->path] = static_cast<int>(c.material_plans.size());
    c.material_plans.push_back({m->path, m, mat});
  }

  for (const Object* g : c.grounds) {
    SurfacePlan s;
    s.object = g;
    s.material = surfaceMaterial(c, *g);
    s.slope = c.number(*g, "slope");
    s.offset = c.number(*g, "offset");
    s.normal = c.vec3(*g, "normal", Vec3::UnitZ());
    if (!(s.normal.norm() > 0)) {
      c.error(*g, "normal", "the normal of " + g->describe() + " must not be zero");
      continue;
    }
    s.normal.normalize();
    s.kind = (s.normal - Vec3::UnitZ()).norm() < 1e-12 ? SurfacePlan::Kind::Ground : SurfacePlan::Kind::Plane;
    if (std::abs(s.slope) >= M_PI / 2) c.error(*g, "slope", "the slope of " + g->describe() + " must be below 90 deg");
    c.surfaces.push_back(s);
  }
  for (const Object* o : c.obstacles) {
    SurfacePlan s;
    s.kind = SurfacePlan::Kind::Box;
    s.object = o;
    s.material = surfaceMaterial(c, *o);
    s.box.centre = c.vec3(*o, "position");
    s.box.rotation = c.rotation(*o, "orientation");
    s.box.half_sizes = c.vec3(*o, "box", Vec3::Constant(1)) / 2;
    if (!(s.box.half_sizes.minCoeff() > 0)) {
      c.error(*o, "box", "the box of " + o->describe() + " must have positive extents");
      continue;
    }
    c.surfaces.push_back(s);
  }
  for (const Object* t : c.terrains) {
    SurfacePlan s;
    s.kind = SurfacePlan::Kind::Heightfield;
    s.object = t;
    s.material = surfaceMaterial(c, *t);
    const Vec3 size = c.vec3(*t, "size");
    const Vec3 centre = c.vec3(*t, "position");
    contact::Heightfield& f = s.field;
    if (c.value(*t, "heightfield")) {
      if (!readHeights(c, *t, c.text(*t, "heightfield"), f)) continue;
    } else {
      const std::vector<double> grid = numbers(*c.value(*t, "grid"));
      f.ny = static_cast<int>(std::lround(grid[0]));
      f.nx = static_cast<int>(std::lround(grid[1]));
      if (f.nx < 2 || f.ny < 2) {
        c.error(*t, "grid", "the grid of " + t->describe() + " needs at least 2 rows and 2 columns");
        continue;
      }
      f.heights.assign(static_cast<std::size_t>(f.nx * f.ny), 0.0);  // a generated field is flat
    }
    f.dx = size.x() / (f.nx - 1);
    f.dy = size.y() / (f.ny - 1);
    f.x0 = centre.x() - size.x() / 2;
    f.y0 = centre.y() - size.y() / 2;
    for (double& h : f.heights) h += centre.z();
    if (!(f.dx > 0 && f.dy > 0)) {
      c.error(*t, "size", "the size of " + t->describe() + " must be positive");
      continue;
    }
    c.surfaces.push_back(s);
  }
}

}  // namespace chitin::model
