// Phase 3: contact spheres. A CONTACT in a BODY or LINK is a sphere of
// `radius` centred at `at` in the owner's frame. The runtime's contact law
// uses the material of the terrain part a sphere touches, so a CONTACT's own
// `material` is not used (one warning says so).
#include "model/context.h"

namespace chitin::model {

void compileContacts(Context& c) {
  const Object* first_with_material = nullptr;
  int with_material = 0;
  for (const Object* o : c.contacts) {
    const Object* owner = o->parent;
    if (owner == nullptr || !c.body_index.count(owner)) continue;  // owner already reported
    ContactPlan p;
    p.object = o;
    p.owner = owner;
    p.at = c.vec3(*o, "at");
    p.radius = c.number(*o, "radius");
    if (p.radius < 0) c.error(*o, "radius", "the radius of " + o->describe() + " must not be negative");
    if (c.given(*o, "material")) {
      if (first_with_material == nullptr) first_with_material = o;
      ++with_material;
    }
    c.contact_plans.push_back(p);
  }
  if (first_with_material != nullptr) {
    Diagnostic& d = c.warning(*first_with_material, "material",
                              "the material of a CONTACT is not used: the contact law takes the material of the "
                              "ground, obstacle or terrain it touches");
    if (with_material > 1) d.note(std::to_string(with_material) + " contacts give a material");
  }
}

}  // namespace chitin::model
