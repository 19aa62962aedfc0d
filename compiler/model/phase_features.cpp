// Phase 10: binds the feature registry to the built model: every state
// feature, input and runtime parameter gets its sim::FeatureRef (an address in
// Data or SimState). Entries of objects that are not simulated keep none. A
// fixed (merged) LINK's Link_* features read its frame on the body carrying
// it; its Joint_* features keep none. Controller_Steps takes a slot in
// CompiledExperiment::controller_steps, Perturb_Active the PERTURB's index.
#include <algorithm>

#include "model/context.h"

namespace chitin::model {

namespace {

// The index compileExperiment gives the PERTURB `o` in SimulationSpec::perturbations:
// the experiment's PERTURB children in order (it drops one only with an error reported).
int perturbationIndex(const Object& o) {
  int index = 0;
  for (const Object* sibling : o.parent->children) {
    if (sibling == &o) return index;
    if (sibling->kind == "PERTURB") ++index;
  }
  return -1;
}

}  // namespace

void bindFeatures(Context& c) {
  for (const FeatureEntry& entry : c.out.features.entries()) {
    if (!entry.runtime || entry.object == nullptr) continue;
    FeatureEntry& e = *c.out.features.find(entry.path);
    const Object& o = *e.object;
    std::optional<sim::FeatureRef> ref;
    const auto plan = c.body_index.find(&o);
    if (plan != c.body_index.end() && c.bodies[plan->second].merged) {  // a fixed link: its frame, no joint
      ref = sim::resolveFrameFeature(c.out.model, c.bodies[plan->second].frame, e.runtime_name);
    } else if (o.kind == "LINK" || o.kind == "BODY") {
      auto it = c.out.ids.bodies.find(o.path);
      if (it != c.out.ids.bodies.end())
        ref = sim::resolveModelFeature(c.out.model, sim::ObjectKind::Body, it->second, e.runtime_name);
    } else if (o.kind == "CONTACT") {
      auto it = c.out.ids.contacts.find(o.path);
      if (it != c.out.ids.contacts.end())
        ref = sim::resolveModelFeature(c.out.model, sim::ObjectKind::Contact, it->second, e.runtime_name);
    } else if (o.kind == "ROBOT") {
      auto it = c.out.ids.robots.find(o.path);
      if (it != c.out.ids.robots.end())
        ref = sim::resolveModelFeature(c.out.model, sim::ObjectKind::Robot, it->second, e.runtime_name);
    } else if (o.kind == "EXPERIMENT") {
      if (&o == c.experiment) ref = sim::resolveModelFeature(c.out.model, sim::ObjectKind::Experiment, 0, e.runtime_name);
    } else if (o.kind == "CONTROLLER") {  // its ports get their refs in the controllers phase
      if (std::find(c.controllers.begin(), c.controllers.end(), &o) != c.controllers.end()) {
        const int slot = static_cast<int>(c.out.controller_steps.size());
        ref = sim::resolveModelFeature(c.out.model, sim::ObjectKind::Controller, slot, e.runtime_name);
        if (ref) c.out.controller_steps.push_back(o.path);
      }
    } else if (o.kind == "PERTURB") {
      if (o.parent == c.experiment && c.experiment != nullptr)
        ref = sim::resolveModelFeature(c.out.model, sim::ObjectKind::Perturbation, perturbationIndex(o),
                                       e.runtime_name);
    } else if (o.kind == "SENSOR") {
      auto it = c.out.ids.sensors.find(o.path);
      if (it != c.out.ids.sensors.end())
        ref = sim::resolveInstanceFeature(c.out.spec, c.classes, sim::ObjectKind::Sensor, it->second, e.runtime_name);
    } else if (o.kind == "ACTUATOR") {
      auto it = c.out.ids.actuators.find(o.path);
      if (it != c.out.ids.actuators.end())
        ref = sim::resolveInstanceFeature(c.out.spec, c.classes, sim::ObjectKind::Actuator, it->second,
                                          e.runtime_name);
    }
    e.ref = ref;
  }
}

}  // namespace chitin::model
