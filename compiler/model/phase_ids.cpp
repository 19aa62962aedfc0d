// Phase 1: sorts the objects by kind and plans the bodies: each ROBOT's first
// BODY is its base, every LINK becomes a body whose parent is the previous
// LINK of its sequence (a CHAIN's LINKs, or the LINKs nested in a LINK, which
// start a branch) or the sequence's start (the CHAIN's parent, or the
// enclosing LINK). Bodies are ordered so that every parent comes first; robot
// and body ids are then the order in which the builder receives them.
#include <set>

#include "model/context.h"

namespace chitin::model {
namespace {

const Object* enclosing(const Object* o, const char* kind) {
  for (const Object* p = o->parent; p != nullptr && !p->isRoot(); p = p->parent)
    if (p->kind == kind) return p;
  return nullptr;
}

void planSequence(Context& c, const Object& container, const Object* start, const Object* chain,
                  const Object* robot, std::vector<BodyPlan>& out) {
  const Object* previous = start;
  bool first = true;
  for (const Object* child : container.children) {
    if (child->kind != "LINK") continue;
    BodyPlan p;
    p.object = child;
    p.robot = robot;
    p.is_link = true;
    p.parent = previous;
    p.chain = chain;
    p.first_in_chain = first && container.kind == "CHAIN";
    out.push_back(p);
    // A LINK inside this LINK starts a branch from it.
    planSequence(c, *child, child, chain, robot, out);
    previous = child;
    first = false;
  }
}

// A block the schema knows but nothing simulates yet: an error where it stands.
void notImplemented(Context& c, const Object& o, const std::string& instead) {
  c.error(o, o.kind + " is not implemented yet").note(instead);
}

}  // namespace

void assignIds(Context& c) {
  for (const Object* o : c.names.objects()) {
    const std::string& k = o->kind;
    if (k == "ROBOT") c.robots.push_back(o);
    else if (k == "CHAIN") c.chains.push_back(o);
    else if (k == "CONTACT") c.contacts.push_back(o);
    else if (k == "SENSOR") c.sensors.push_back(o);
    else if (k == "ACTUATOR") c.actuators.push_back(o);
    else if (k == "CONTROLLER") c.controllers.push_back(o);
    else if (k == "MATERIAL") c.materials.push_back(o);
    else if (k == "ENVIRONMENT") c.environments.push_back(o);
    else if (k == "GROUND") c.grounds.push_back(o);
    else if (k == "OBSTACLE") c.obstacles.push_back(o);
    else if (k == "TERRAIN") c.terrains.push_back(o);
    else if (k == "EXPERIMENT") c.experiments.push_back(o);
    else if (k == "RECORD") notImplemented(c, *o, "to write features to a file, use a LOG block");
    else if (k == "PANEL") notImplemented(c, *o, "to change a parameter, use --set PATH=VALUE");
  }

  // The experiment to run.
  if (!c.options.experiment.empty()) {
    for (const Object* e : c.experiments)
      if (e->name == c.options.experiment || e->path == c.options.experiment) c.experiment = e;
    if (c.experiment == nullptr) {
      std::vector<std::string> names;
      for (const Object* e : c.experiments) names.push_back(e->name);
      Diagnostic& d = c.diags.error(SourceRange{}, "no EXPERIMENT named '" + c.options.experiment + "'");
      if (!names.empty()) d.note("the file declares: " + [&] {
        std::string s;
        for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
        return s;
      }());
    }
  } else if (!c.experiments.empty()) {
    c.experiment = c.experiments.front();
    for (std::size_t i = 1; i < c.experiments.size(); ++i)
      c.out.experiments_not_run.push_back(c.experiments[i]->describe());
  }
  if (c.experiment) c.out.experiment = c.experiment->path;

  // Bodies: one base per robot, then the chains in an order where parents come first.
  std::map<const Object*, const Object*> base_of_robot;
  for (const Object* robot : c.robots) {
    const Object* base = nullptr;
    for (const Object* child : robot->children) {
      if (child->kind != "BODY") continue;
      if (base == nullptr) {
        base = child;
        continue;
      }
      c.error(*child, robot->describe() + " has a second BODY '" + child->name +
                          "': a robot has one base body; add other parts as LINKs of a CHAIN")
          .note("the base is BODY '" + base->name + "'", c.where(*base));
    }
    if (base == nullptr) {
      c.error(*robot, robot->describe() + " has no BODY: give it a base body");
      continue;
    }
    base_of_robot[robot] = base;
    BodyPlan p;
    p.object = base;
    p.robot = robot;
    const int robot_id = static_cast<int>(c.robot_of_base.size());
    c.robot_of_base[base] = robot_id;
    c.out.ids.robots[robot->path] = robot_id;
    c.body_index[base] = c.bodies.size();
    c.bodies.push_back(p);
  }

  // Chains whose parent is placed join the list; repeat until none is left.
  std::vector<const Object*> pending;
  for (const Object* chain : c.chains) {
    const Object* robot = enclosing(chain, "ROBOT");
    if (robot == nullptr || !base_of_robot.count(robot)) continue;
    pending.push_back(chain);
  }
  while (!pending.empty()) {
    bool progress = false;
    for (auto it = pending.begin(); it != pending.end();) {
      const Object* chain = *it;
      const Object* robot = enclosing(chain, "ROBOT");
      const Object* start = c.reference(*chain, "parent");
      if (start == nullptr) start = base_of_robot[robot];
      if (!c.body_index.count(start)) {
        ++it;
        continue;
      }
      if (enclosing(start, "ROBOT") != robot && start->parent != robot) {
        c.error(*chain, "parent", chain->describe() + " hangs from '" + start->path + "', which belongs to another robot");
        it = pending.erase(it);
        continue;
      }
      std::vector<BodyPlan> seq;
      planSequence(c, *chain, start, chain, robot, seq);
      for (BodyPlan& p : seq) {
        c.body_index[p.object] = c.bodies.size();
        c.bodies.push_back(p);
      }
      if (seq.empty()) c.warning(*chain, "", chain->describe() + " has no LINK");
      it = pending.erase(it);
      progress = true;
    }
    if (!progress) {
      for (const Object* chain : pending)
        c.error(*chain, "parent", chain->describe() + " hangs from a link that is never placed (a cycle of CHAIN parents)");
      break;
    }
  }
}

}  // namespace chitin::model
