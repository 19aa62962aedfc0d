// Phase 3: contact spheres. A CONTACT in a BODY or LINK is a sphere of
// `radius` centred at `at` in the owner's frame.
//
// After the environment phase, a CONTACT with a `material` of its own gets,
// for every surface material, the combination of the two (docs/contact.md,
// "Materials"): the pair deforms like two spring-dampers in series, each
// taking the share of the penetration its compliance gives it.
//   k     = k1 k2 / (k1 + k2)                       springs in series
//   c     = k (w1 c1/k1 + w2 c2/k2),  w1 = k2/(k1+k2), w2 = k1/(k1+k2)
//           (each side's damping time c/k, weighted by its share of the depth)
//   model = the softer side's law (the surface's when equally stiff)
//   mu    = sqrt(mu1 mu2), static and dynamic (a material against itself keeps its own)
//   adhesion = the larger of the two (a sticky pad sticks to any surface)
// A surface without a MATERIAL takes the default material, as it does alone.
#include <algorithm>
#include <cmath>
#include <map>

#include "model/context.h"

namespace chitin::model {

void compileContacts(Context& c) {
  for (const Object* o : c.contacts) {
    const Object* owner = o->parent;
    if (owner == nullptr || !c.body_index.count(owner)) continue;  // owner already reported
    ContactPlan p;
    p.object = o;
    p.owner = owner;
    p.at = c.vec3(*o, "at");
    p.radius = c.number(*o, "radius");
    if (p.radius < 0) c.error(*o, "radius", "the radius of " + o->describe() + " must not be negative");
    if (c.given(*o, "material")) p.material = c.reference(*o, "material");
    c.contact_plans.push_back(p);
  }
}

namespace {

// The dashpot c [N s/m] a material was made from: materialFrom keeps it as
// the tangential damping (the runtime's `damping` is d = c / (k depth_ref)
// for Hunt-Crossley).
double dashpot(const contact::Material& m) { return m.tangential_damping; }

contact::Material combined(const contact::Material& own, const contact::Material& surface) {
  const double k1 = own.stiffness, k2 = surface.stiffness;
  contact::Material m;
  m.stiffness = k1 * k2 / (k1 + k2);
  const double w1 = k2 / (k1 + k2), w2 = k1 / (k1 + k2);
  const double c = m.stiffness * (w1 * dashpot(own) / k1 + w2 * dashpot(surface) / k2);
  m.model = k1 < k2 ? own.model : surface.model;
  m.damping = m.model == contact::NormalModel::HuntCrossley ? c / (m.stiffness * kHuntCrossleyReferenceDepth) : c;
  m.mu_static = std::sqrt(own.mu_static * surface.mu_static);
  m.mu_dynamic = std::sqrt(own.mu_dynamic * surface.mu_dynamic);
  m.adhesion = std::max(own.adhesion, surface.adhesion);
  m.tangential_stiffness = m.stiffness;
  m.tangential_damping = c;
  return m;
}

}  // namespace

void combineContactMaterials(Context& c) {
  std::vector<int> surface_materials;
  for (const SurfacePlan& s : c.surfaces)
    if (std::find(surface_materials.begin(), surface_materials.end(), s.material) == surface_materials.end())
      surface_materials.push_back(s.material);
  std::map<std::pair<int, int>, int> made;  // (own, surface) -> combined, in material_plans
  for (std::size_t i = 0; i < c.contact_plans.size(); ++i) {
    const Object* material = c.contact_plans[i].material;
    auto own = material ? c.material_index.find(material) : c.material_index.end();
    if (own == c.material_index.end()) continue;  // none, or reported with the MATERIAL
    for (int surface : surface_materials) {
      auto [it, fresh] = made.try_emplace({own->second, surface}, static_cast<int>(c.material_plans.size()));
      if (fresh) {
        const MaterialPlan& a = c.material_plans[static_cast<std::size_t>(own->second)];
        const MaterialPlan& b = c.material_plans[static_cast<std::size_t>(surface)];
        c.material_plans.push_back({a.name + " on " + b.name, nullptr, combined(a.material, b.material)});
      }
      c.contact_materials.push_back({i, surface, it->second});
    }
  }
}

}  // namespace chitin::model
