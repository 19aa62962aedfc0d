#include "chitin/control/scheduler.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <istream>
#include <map>
#include <ostream>
#include <sstream>

#include "chitin/sim/feature.h"
#include "chitin/sim/registry.h"  // nearestName
#include "chitin/time_steps.h"

namespace chitin::control {

struct Scheduler::Instance {
  std::string name;
  std::string class_name;
  std::string origin, step_entry, cpp_type;  // from the registry's ControllerClass
  std::unique_ptr<Controller> controller;
  Declarations declarations;
  int period_ticks = 1;
  double period = 0;  // period_ticks * timestep
  long invocations = 0;
  std::vector<int> inputs;   // link indices, processed before step
  std::vector<int> outputs;  // link indices, processed after step
};

struct Scheduler::Link {
  ChannelStages stages;  // stages 1-7
  int delay_ticks = 0;   // D
  int read_offset = 0;   // the delay line delivers the value pushed read_offset ticks ago: D, or D - 1 (stale source)
  int owner = -1;
  bool is_input = true;
  std::string label;  // "robot1.jointbrain.angle"
  // source
  bool source_is_feature = false;
  sim::FeatureRef source_ref;
  int source_component = 0;
  const double* source_member = nullptr;
  // destination
  bool target_is_feature = false;
  sim::FeatureRef target_ref;
  int target_component = 0;
  double* target_member = nullptr;
};

// One channel of the tick's program, in execution order; everything a tick
// touches is here (64 bytes), so the 90 channels of the hexapod fit in a few
// kilobytes. The source and target are pointers bound to the current Data and
// SimState.
//
// A held value changes only at the sample ticks k = 0, m, 2m, ...; the value
// delivered at tick k is the held value of tick k - L (L = Link::read_offset),
// so it changes only at the ticks L, L + m, L + 2m, ... The delay line
// therefore stores samples, not ticks: a ring of R = floor(L / m) + 1 samples,
// written at a sample tick and read at a delivery tick, where the value due is
// the oldest one (the slot written next). Between these events a tick only
// compares the tick with the next event and stores the delivered value to its target, and without a
// lowpass stage (which must see every tick) the source is read only at sample
// ticks. The stages collapse to `gain * x + bias` for channels without noise,
// resolution, limits or dropout. The result is bit for bit what
// RuntimeChannel::process gives for the same spec and seed (tested).
struct Scheduler::Hot {
  const double* source = nullptr;  // bound source element; nullptr: sim::readFeature
  double* target = nullptr;        // bound target element; nullptr: sim::writeFeature
  double delivered = 0;            // the value written to the target every tick
  double gain = 1, bias = 0;       // affine channels: held = gain * x + bias
  double* ring = nullptr;          // ring_size samples in ring_pool_
  ChannelStages* stages = nullptr; // in links_
  long next_event = 0;             // min(next_sample, next_delivery); every tick with a lowpass
  long next_sample = 0;            // 0, m, 2m, ...
  long next_delivery = 0;          // L, L + m, L + 2m, ...
  int ring_size = 1;               // R
  int pos = 0;                     // the slot written next (= the oldest sample)
  int sample_ticks = 1;            // m
  int link = -1;                   // index in links_
  bool lowpass = false;            // stages->advance every tick
  bool affine = false;             // no noise, resolution, limits or dropout (and no lowpass)
};

// One controller in execution order: its input channels are hot_[begin, middle),
// its output channels hot_[middle, end).
struct Scheduler::Step {
  int instance = -1;            // index in instances_
  Controller* controller = nullptr;
  long* invocations = nullptr;  // Instance::invocations
  double period = 0;
  int period_ticks = 1;
  int countdown = 0;            // ticks until the next invocation: step when 0 (tick % period_ticks == 0)
  int begin = 0, middle = 0, end = 0;
};

// The Data / SimState (and their arrays) the feature pointers of hot_ point
// into; control() rebinds when any of them changes.
struct Scheduler::Binding {
  static constexpr int kSize = 17;
  std::array<const void*, kSize> key{};
  static std::array<const void*, kSize> of(const Model& model, const Data& data, const sim::SimState& state) {
    return {&model,
            &data,
            &state,
            data.q.data(),
            data.v.data(),
            data.qacc.data(),
            data.applied_force.data(),
            data.contact_force.data(),
            state.joint_command_torque.data(),
            state.joint_goal_angle.data(),
            state.joint_goal_velocity.data(),
            state.sensor_output.data(),
            state.sensor_param.data(),
            state.actuator_input.data(),
            state.actuator_output.data(),
            state.actuator_param.data(),
            state.controller_port.data()};
  }
};

// A generated tick's frame: the pointer tables it reads (channel and step
// order of program()), its channel state and what the fallbacks need.
struct Scheduler::Generated {
  ChitinTickFrame frame{};
  std::vector<const double*> source;  // (nchannel)
  std::vector<double*> target;        // (nchannel)
  std::vector<void*> stages;          // (nchannel)
  std::vector<void*> controller;      // (nstep)
  std::vector<long*> invocations;     // (nstep)
  std::vector<double> state;          // state_size bytes, rounded up to doubles
  // Bound for the fallbacks (chitin_rt_tick_read / _write) at each control().
  Scheduler* self = nullptr;
  const Model* model = nullptr;
  const Data* data = nullptr;
  sim::SimState* sim_state = nullptr;
};

Scheduler::~Scheduler() = default;

namespace {

using Code = ControlDiagnostic::Code;

std::string number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", x);
  return buffer;
}

std::string suggestion(std::string_view name, const std::vector<std::string>& candidates) {
  const std::string near = sim::nearestName(name, candidates);
  return near.empty() ? std::string() : " (did you mean '" + near + "'?)";
}

// Two feature references name the same element.
bool sameElement(const sim::FeatureRef& a, int ca, const sim::FeatureRef& b, int cb) {
  return a.source == b.source && a.index == b.index && a.offset + ca == b.offset + cb;
}

struct Edge {
  int from = -1, to = -1;
  int link = -1;         // the channel whose delay may break a cycle
  bool breakable = false;
  std::string label;     // "a.torque -> b.goal"
};

// Kahn's algorithm, taking the lowest index among the ready nodes (so the
// order follows the description where the wiring allows). Returns the order,
// shorter than n if there is a cycle.
std::vector<int> topologicalOrder(int n, const std::vector<Edge>& edges, bool hard_only) {
  std::vector<int> indegree(static_cast<std::size_t>(n), 0);
  for (const Edge& e : edges)
    if (!hard_only || !e.breakable) ++indegree[static_cast<std::size_t>(e.to)];
  std::vector<char> done(static_cast<std::size_t>(n), 0);
  std::vector<int> order;
  for (;;) {
    int next = -1;
    for (int i = 0; i < n; ++i)
      if (!done[static_cast<std::size_t>(i)] && indegree[static_cast<std::size_t>(i)] == 0) {
        next = i;
        break;
      }
    if (next < 0) break;
    done[static_cast<std::size_t>(next)] = 1;
    order.push_back(next);
    for (const Edge& e : edges)
      if ((!hard_only || !e.breakable) && e.from == next) --indegree[static_cast<std::size_t>(e.to)];
  }
  return order;
}

}  // namespace

ControlBuild Scheduler::build(const ControlSpec& spec, const ControllerRegistry& registry) {
  ControlBuild result;
  std::unique_ptr<Scheduler> self(new Scheduler());
  self->timestep_ = spec.timestep;
  auto error = [&](Code code, const std::string& controller, const std::string& port, std::string message) {
    result.errors.push_back({code, controller, port, std::move(message), {}});
  };
  if (!(spec.timestep > 0)) {
    error(Code::BadPeriod, "", "", "the time step must be > 0 s, got " + number(spec.timestep));
    return result;
  }

  // ---- instances, declarations, parameters, periods ----
  std::map<std::string, int> by_name;
  std::vector<int> spec_of;  // instance -> index into spec.controllers
  for (std::size_t s = 0; s < spec.controllers.size(); ++s) {
    const ControllerSpec& cs = spec.controllers[s];
    if (by_name.count(cs.name)) {
      error(Code::DuplicateController, cs.name, "", "controller '" + cs.name + "' is defined twice");
      continue;
    }
    auto instance = std::make_unique<Instance>();
    instance->name = cs.name;
    instance->class_name = cs.class_name;
    if (const ControllerClass* cls = registry.find(cs.class_name)) {
      instance->origin = cls->origin;
      instance->step_entry = cls->step_entry;
      instance->cpp_type = cls->cpp_type;
    }
    try {
      instance->controller = registry.create(cs.class_name);
    } catch (const UnknownControllerError& e) {
      error(Code::UnknownClass, cs.name, "", "controller '" + cs.name + "': " + e.what());
      continue;
    }
    try {
      declareShaped(*instance->controller, cs.shape, instance->declarations);
    } catch (const ShapeError& e) {
      error(Code::DeclarationError, cs.name, e.parameter(),
            "controller '" + cs.name + "' (class " + cs.class_name + "): " + e.what());
      continue;
    } catch (const std::exception& e) {
      error(Code::DeclarationError, cs.name, "",
            "controller '" + cs.name + "' (class " + cs.class_name + "): declare() failed: " + e.what());
      continue;
    }
    for (const auto& [pname, value] : cs.parameters) {
      const PortDeclaration* p = instance->declarations.find(pname);
      if (!p || p->kind != PortKind::Parameter) {
        error(Code::UnknownParameter, cs.name, pname,
              "controller '" + cs.name + "': class " + cs.class_name + " has no parameter '" + pname + "'" +
                  suggestion(pname, instance->declarations.names(PortKind::Parameter)));
        continue;
      }
      *p->value = value;
    }
    for (const auto& [pname, path] : cs.file_parameters) {
      const FileParameterDeclaration* f = instance->declarations.findFile(pname);
      if (!f) {
        std::vector<std::string> files;
        for (const FileParameterDeclaration& d : instance->declarations.fileParameters()) files.push_back(d.name);
        error(Code::UnknownParameter, cs.name, pname,
              "controller '" + cs.name + "': class " + cs.class_name + " has no file parameter '" + pname + "'" +
                  suggestion(pname, files));
        continue;
      }
      *f->value = path;
    }
    if (cs.period == 0) {
      instance->period_ticks = 1;
    } else {
      const StepCount n = countSteps(cs.period, spec.timestep, kMaxPeriodTicks);
      if (n.status == StepCount::Status::TooMany) {
        error(Code::BadPeriod, cs.name, "",
              "controller '" + cs.name + "': samplerate (period) " + number(cs.period) + " s is more than " +
                  std::to_string(kMaxPeriodTicks) + " time steps; the longest is " +
                  number(static_cast<double>(kMaxPeriodTicks) * spec.timestep) + " s");
        continue;
      }
      const std::optional<long> ticks = wholeTicks(cs.period, spec.timestep);
      if (!ticks || *ticks < 1) {
        error(Code::BadPeriod, cs.name, "",
              "controller '" + cs.name + "': samplerate (period) " + number(cs.period) +
                  " s is not a whole multiple of the time step " + number(spec.timestep) + " s (" +
                  number(cs.period / spec.timestep) + " steps)");
        continue;
      }
      instance->period_ticks = static_cast<int>(*ticks);
    }
    instance->period = instance->period_ticks * spec.timestep;
    by_name[cs.name] = static_cast<int>(self->instances_.size());
    spec_of.push_back(static_cast<int>(s));
    self->instances_.push_back(std::move(instance));
  }

  // ---- links ----
  std::vector<std::pair<const double*, std::string>> driven_members;        // member, by whom
  std::vector<std::pair<std::pair<sim::FeatureRef, int>, std::string>> driven_features;
  auto claimMember = [&](const double* member, const std::string& who, const std::string& controller,
                         const std::string& port) {
    for (const auto& [m, by] : driven_members)
      if (m == member) {
        error(Code::DrivenTwice, controller, port,
              "'" + controller + "." + port + "' is driven twice: by " + by + " and by " + who);
        return false;
      }
    driven_members.emplace_back(member, who);
    return true;
  };
  auto configureChannel = [&](Link& link, ChannelSpec channel, const std::string& controller,
                              const std::string& port) {
    if (channel.path.empty()) channel.path = controller + "." + port;
    const ChannelCheck check = checkChannel(channel, spec.timestep);
    if (!check.ok()) {
      error(check.bad_delay ? Code::BadDelay : Code::BadChannel, controller, port, check.error);
      return;
    }
    link.stages.configure(channel, check.timing, spec.seed);
    link.delay_ticks = link.read_offset = check.timing.delay_ticks;
    if (!check.warning.empty()) result.warnings.push_back({Code::DelayRounded, controller, port, check.warning, {}});
  };
  auto resolveController = [&](const std::string& name, const std::string& controller, const std::string& port) {
    auto it = by_name.find(name);
    if (it != by_name.end()) return it->second;
    std::vector<std::string> names;
    for (const auto& [n, i] : by_name) names.push_back(n);
    error(Code::UnknownController, controller, port,
          "'" + controller + "." + port + "' refers to controller '" + name + "', which does not exist" +
              suggestion(name, names));
    return -1;
  };

  for (int i = 0; i < static_cast<int>(self->instances_.size()); ++i) {
    Instance& inst = *self->instances_[static_cast<std::size_t>(i)];
    const ControllerSpec& cs = spec.controllers[static_cast<std::size_t>(spec_of[static_cast<std::size_t>(i)])];
    for (const InputBinding& in : cs.inputs) {
      const PortDeclaration* p = inst.declarations.find(in.input);
      if (!p || p->kind != PortKind::Input) {
        error(Code::UnknownPort, inst.name, in.input,
              "controller '" + inst.name + "': class " + inst.class_name + " has no input '" + in.input + "'" +
                  suggestion(in.input, inst.declarations.names(PortKind::Input)));
        continue;
      }
      Link link;
      link.owner = i;
      link.is_input = true;
      link.label = inst.name + "." + in.input;
      link.target_member = p->value;
      if (in.source.kind == Signal::Kind::Feature) {
        if (in.source.component < 0 || in.source.component >= in.source.feature.width()) {
          error(Code::UnknownPort, inst.name, in.input,
                "'" + link.label + "': component " + std::to_string(in.source.component) + " of a " +
                    sim::featureTypeName(in.source.feature.type) + " feature");
          continue;
        }
        link.source_is_feature = true;
        link.source_ref = in.source.feature;
        link.source_component = in.source.component;
      } else if (in.source.kind == Signal::Kind::Controller) {
        const int from = resolveController(in.source.controller, inst.name, in.input);
        if (from < 0) continue;
        const Instance& producer = *self->instances_[static_cast<std::size_t>(from)];
        const PortDeclaration* out = producer.declarations.find(in.source.port);
        if (!out || out->kind != PortKind::Output) {
          error(Code::UnknownPort, inst.name, in.input,
                "'" + link.label + "' reads '" + producer.name + "." + in.source.port + "', but class " +
                    producer.class_name + " has no output '" + in.source.port + "'" +
                    suggestion(in.source.port, producer.declarations.names(PortKind::Output)));
          continue;
        }
        link.source_member = out->value;
      } else {
        error(Code::MissingInput, inst.name, in.input, "input '" + link.label + "' has no feature to read");
        continue;
      }
      if (!claimMember(p->value, "its INPUTVAR", inst.name, in.input)) continue;
      if (p->connected) *p->connected = true;
      configureChannel(link, in.channel, inst.name, in.input);
      inst.inputs.push_back(static_cast<int>(self->links_.size()));
      self->links_.push_back(std::move(link));
    }
    for (const OutputBinding& ob : cs.outputs) {
      const PortDeclaration* p = inst.declarations.find(ob.output);
      if (!p || p->kind != PortKind::Output) {
        error(Code::UnknownPort, inst.name, ob.output,
              "controller '" + inst.name + "': class " + inst.class_name + " has no output '" + ob.output + "'" +
                  suggestion(ob.output, inst.declarations.names(PortKind::Output)));
        continue;
      }
      Link link;
      link.owner = i;
      link.is_input = false;
      link.label = inst.name + "." + ob.output;
      link.source_member = p->value;
      if (ob.target.kind == Signal::Kind::Feature) {
        const sim::FeatureRef& ref = ob.target.feature;
        if (!ref.writable()) {
          error(Code::ReadOnlyTarget, inst.name, ob.output,
                "output '" + link.label + "' targets a read-only feature");
          continue;
        }
        if (ob.target.component < 0 || ob.target.component >= ref.width()) {
          error(Code::UnknownPort, inst.name, ob.output,
                "'" + link.label + "': component " + std::to_string(ob.target.component) + " of a " +
                    sim::featureTypeName(ref.type) + " feature");
          continue;
        }
        bool taken = false;
        for (const auto& [element, by] : driven_features)
          if (sameElement(element.first, element.second, ref, ob.target.component)) {
            error(Code::DrivenTwice, inst.name, ob.output,
                  "a feature is driven twice: by " + by + " and by " + link.label);
            taken = true;
          }
        if (taken) continue;
        driven_features.push_back({{ref, ob.target.component}, link.label});
        link.target_is_feature = true;
        link.target_ref = ref;
        link.target_component = ob.target.component;
      } else if (ob.target.kind == Signal::Kind::Controller) {
        const int to = resolveController(ob.target.controller, inst.name, ob.output);
        if (to < 0) continue;
        Instance& consumer = *self->instances_[static_cast<std::size_t>(to)];
        const PortDeclaration* target = consumer.declarations.find(ob.target.port);
        if (!target || target->kind == PortKind::Output) {
          std::vector<std::string> candidates = consumer.declarations.names(PortKind::Input);
          for (const std::string& n : consumer.declarations.names(PortKind::Parameter)) candidates.push_back(n);
          error(Code::UnknownPort, inst.name, ob.output,
                "'" + link.label + "' drives '" + consumer.name + "." + ob.target.port + "', but class " +
                    consumer.class_name + " has no input or parameter '" + ob.target.port + "'" +
                    suggestion(ob.target.port, candidates));
          continue;
        }
        if (!claimMember(target->value, "'" + link.label + "'", consumer.name, ob.target.port)) continue;
        if (target->connected) *target->connected = true;
        link.target_member = target->value;
      } else {
        error(Code::UnknownPort, inst.name, ob.output, "output '" + link.label + "' has no target");
        continue;
      }
      configureChannel(link, ob.channel, inst.name, ob.output);
      inst.outputs.push_back(static_cast<int>(self->links_.size()));
      self->links_.push_back(std::move(link));
    }
  }

  // ---- required inputs ----
  for (const auto& instance : self->instances_)
    for (const PortDeclaration& p : instance->declarations.ports()) {
      if (p.kind != PortKind::Input || p.optional) continue;
      bool wired = false;
      for (const auto& [member, by] : driven_members) wired = wired || member == p.value;
      if (!wired)
        error(Code::MissingInput, instance->name, p.name,
              "controller '" + instance->name + "': input '" + p.name + "' of class " + instance->class_name +
                  " is not wired (add INPUTVAR " + p.name + " { feature = ...; })");
    }
  if (!result.errors.empty()) return result;

  // ---- dependency graph ----
  const int n = static_cast<int>(self->instances_.size());
  std::vector<Edge> edges;
  for (int l = 0; l < static_cast<int>(self->links_.size()); ++l) {
    const Link& link = self->links_[static_cast<std::size_t>(l)];
    const bool delayed = link.delay_ticks >= 1;
    if (link.is_input && !link.source_is_feature) {
      // consumer reads a producer's output member directly
      for (int p = 0; p < n; ++p)
        for (const PortDeclaration& d : self->instances_[static_cast<std::size_t>(p)]->declarations.ports())
          if (d.kind == PortKind::Output && d.value == link.source_member)
            edges.push_back({p, link.owner, l, delayed,
                             self->instances_[static_cast<std::size_t>(p)]->name + "." + d.name + " -> " + link.label});
    } else if (link.is_input) {
      // consumer reads a feature some controller writes
      for (const Link& writer : self->links_)
        if (!writer.is_input && writer.target_is_feature &&
            sameElement(writer.target_ref, writer.target_component, link.source_ref, link.source_component))
          edges.push_back({writer.owner, link.owner, l, delayed, writer.label + " -> feature -> " + link.label});
    } else if (!link.target_is_feature) {
      // producer's output drives a consumer's input or parameter member
      for (int c = 0; c < n; ++c)
        for (const PortDeclaration& d : self->instances_[static_cast<std::size_t>(c)]->declarations.ports())
          if (d.value == link.target_member)
            edges.push_back({link.owner, c, l, delayed,
                             link.label + " -> " + self->instances_[static_cast<std::size_t>(c)]->name + "." + d.name});
    }
  }

  std::vector<int> order = topologicalOrder(n, edges, false);
  if (static_cast<int>(order.size()) != n) {
    order = topologicalOrder(n, edges, true);
    if (static_cast<int>(order.size()) != n) {
      // Walk backwards along undelayed edges among the unordered controllers until one repeats.
      std::vector<char> ordered(static_cast<std::size_t>(n), 0);
      for (int i : order) ordered[static_cast<std::size_t>(i)] = 1;
      int v = 0;
      while (ordered[static_cast<std::size_t>(v)]) ++v;
      std::vector<int> walk{v};
      std::vector<const Edge*> via;
      for (;;) {
        const Edge* in = nullptr;
        for (const Edge& e : edges)
          if (!e.breakable && e.to == v && !ordered[static_cast<std::size_t>(e.from)]) {
            in = &e;
            break;
          }
        v = in->from;
        via.push_back(in);
        auto seen = std::find(walk.begin(), walk.end(), v);
        if (seen != walk.end()) {
          const std::size_t start = static_cast<std::size_t>(seen - walk.begin());
          ControlDiagnostic d;
          d.code = Code::Cycle;
          // via[k] runs walk[k+1] -> walk[k], and via.back() runs walk[start] -> walk.back():
          // forwards the cycle is walk[start], walk.back(), ..., walk[start + 1], walk[start].
          const std::size_t j = walk.size();
          d.cycle.push_back(self->instances_[static_cast<std::size_t>(walk[start])]->name);
          for (std::size_t k = j; k-- > start + 1;)
            d.cycle.push_back(self->instances_[static_cast<std::size_t>(walk[k])]->name);
          d.cycle.push_back(d.cycle.front());
          d.controller = d.cycle.front();
          std::string chain, wires;
          for (const std::string& name : d.cycle) chain += (chain.empty() ? "" : " -> ") + name;
          for (std::size_t k = j; k-- > start;) wires += (wires.empty() ? "" : "; ") + via[k]->label;
          d.message = "controllers form a cycle within one tick: " + chain + " (" + wires +
                      "); give an input channel on the cycle a delay of at least one time step";
          result.errors.push_back(std::move(d));
          return result;
        }
        walk.push_back(v);
      }
    }
    // Delayed edges that now point backwards (or loop) see a source one tick
    // old: their channel delivers one push earlier so the delay stays exact.
    std::vector<int> position(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k) position[static_cast<std::size_t>(order[static_cast<std::size_t>(k)])] = k;
    std::vector<char> compensated(self->links_.size(), 0);
    for (const Edge& e : edges)
      if (e.breakable && position[static_cast<std::size_t>(e.from)] >= position[static_cast<std::size_t>(e.to)] &&
          !compensated[static_cast<std::size_t>(e.link)]) {
        Link& link = self->links_[static_cast<std::size_t>(e.link)];
        if (link.delay_ticks >= 1) link.read_offset = link.delay_ticks - 1;
        compensated[static_cast<std::size_t>(e.link)] = 1;
      }
  }
  self->order_ = std::move(order);
  self->compile();

  // init() reads files (trajectories, weight tables): its failures are the
  // user's to fix, so they are reported like wiring errors.
  for (auto& instance : self->instances_) {
    try {
      instance->controller->init();
    } catch (const std::exception& e) {
      result.errors.push_back({ControlDiagnostic::Code::InitError, instance->name, "",
                               "controller '" + instance->name + "': " + e.what(), {}});
    }
  }
  if (!result.errors.empty()) return result;
  result.scheduler = std::move(self);
  return result;
}

void Scheduler::compile() {
  std::size_t ring_size = 0;
  for (int i : order_) {
    const Instance& c = *instances_[static_cast<std::size_t>(i)];
    Step step;
    step.instance = i;
    step.controller = c.controller.get();
    step.invocations = &instances_[static_cast<std::size_t>(i)]->invocations;
    step.period = c.period;
    step.period_ticks = c.period_ticks;
    step.begin = static_cast<int>(hot_.size());
    for (int pass = 0; pass < 2; ++pass) {
      if (pass == 1) step.middle = static_cast<int>(hot_.size());
      for (int l : pass == 0 ? c.inputs : c.outputs) {
        Link& link = links_[static_cast<std::size_t>(l)];
        Hot h;
        h.link = l;
        h.stages = &link.stages;
        h.sample_ticks = link.stages.timing().sample_ticks;
        h.ring_size = link.read_offset / h.sample_ticks + 1;
        h.next_delivery = link.read_offset;
        h.lowpass = link.stages.hasLowpass();
        h.affine = !h.lowpass && link.stages.affine();
        h.gain = link.stages.gain();
        h.bias = link.stages.bias();
        // Members are bound now; features when the Data and SimState are known.
        if (!(link.is_input && link.source_is_feature)) h.source = link.source_member;
        if (link.is_input || !link.target_is_feature) h.target = link.target_member;
        ring_size += static_cast<std::size_t>(h.ring_size);
        hot_.push_back(h);
      }
    }
    step.end = static_cast<int>(hot_.size());
    steps_.push_back(step);
  }
  ring_pool_.assign(ring_size, 0.0);
  std::size_t at = 0;
  for (Hot& h : hot_) {
    h.ring = ring_pool_.data() + at;
    at += static_cast<std::size_t>(h.ring_size);
  }
  binding_ = std::make_unique<Binding>();
}

void Scheduler::bind(const Model& model, const Data& data, const sim::SimState& state) {
  for (Hot& h : hot_) {
    const Link& link = links_[static_cast<std::size_t>(h.link)];
    if (link.is_input && link.source_is_feature)
      h.source = sim::featureElement(model, data, state, link.source_ref, link.source_component);
    if (!link.is_input && link.target_is_feature)
      h.target = const_cast<double*>(sim::featureElement(model, data, state, link.target_ref, link.target_component));
  }
  binding_->key = Binding::of(model, data, state);
  if (frame_) {
    for (std::size_t c = 0; c < hot_.size(); ++c) {
      frame_->source[c] = hot_[c].source;
      frame_->target[c] = hot_[c].target;
    }
  }
}

template <bool kFirstTick>
void Scheduler::run(const Model& model, const Data& data, sim::SimState& state) {
  const double t = static_cast<double>(tick_) * timestep_;
  Hot* const hot = hot_.data();
  auto read = [&](const Hot& h) {
    if (h.source != nullptr) return *h.source;
    const Link& link = links_[static_cast<std::size_t>(h.link)];  // a computed feature (pose, orientation, ...)
    double element[4];
    sim::readFeature(model, data, state, link.source_ref, element);
    return element[link.source_component];
  };
  // A new held value (at a sample tick) goes into the ring. On the first tick
  // the ring is filled with it and it is delivered: the signal is taken to
  // have been at rest before t = 0.
  auto push = [](Hot& h, double held) {
    if constexpr (kFirstTick) {
      for (int k = 0; k < h.ring_size; ++k) h.ring[k] = held;
      h.delivered = held;
    }
    h.ring[h.pos] = held;
    h.pos = h.pos + 1 == h.ring_size ? 0 : h.pos + 1;
  };
  const long tick = tick_;
  auto event = [&](Hot& h) {
    if (h.lowpass) {
      const double held = h.stages->advance(read(h));  // the filter sees every tick
      if (tick == h.next_sample) push(h, held);
    } else if (tick == h.next_sample) {
      const double x = read(h);
      push(h, h.affine ? h.gain * x + h.bias : h.stages->sampleAt(x));
    }
    if (tick == h.next_sample) h.next_sample += h.sample_ticks;
    if (tick == h.next_delivery) {
      h.delivered = h.ring[h.pos];
      h.next_delivery += h.sample_ticks;
    }
    h.next_event = h.lowpass ? tick + 1 : std::min(h.next_sample, h.next_delivery);
  };
  auto advance = [&](Hot& h) {
    if (tick == h.next_event) event(h);
    if (h.target != nullptr) {
      *h.target = h.delivered;
    } else {  // a target feature that is not plain storage: the generic path (which throws if unbound)
      const Link& link = links_[static_cast<std::size_t>(h.link)];
      double element[4];
      if (link.target_ref.width() == 1) {
        sim::writeFeature(model, state, link.target_ref, &h.delivered);
      } else {
        sim::readFeature(model, data, state, link.target_ref, element);
        element[link.target_component] = h.delivered;
        sim::writeFeature(model, state, link.target_ref, element);
      }
    }
  };
  for (Step& s : steps_) {
    for (int h = s.begin; h < s.middle; ++h) advance(hot[h]);
    if (s.countdown == 0) {
      s.countdown = s.period_ticks;
      s.controller->step(t, s.period);
      ++*s.invocations;
      // Each output once per step(): a NaN is the controller's fault, not the joint's it would reach.
      for (int h = s.middle; h < s.end; ++h)
        if (const double* y = hot[h].source; y != nullptr && !std::isfinite(*y)) fault(h, tick, *y);
    }
    --s.countdown;
    for (int h = s.middle; h < s.end; ++h) advance(hot[h]);
  }
  ++tick_;
}

void Scheduler::control(const Model& model, const Data& data, sim::SimState& state) {
  if (binding_->key != Binding::of(model, data, state)) bind(model, data, state);
  if (generated_) {
    Generated& g = *frame_;
    g.model = &model;
    g.data = &data;
    g.sim_state = &state;
    g.frame.tick = tick_;
    g.frame.time = static_cast<double>(tick_) * timestep_;  // as run() computes t
    generated_.tick(&g.frame);
    ++tick_;
    return;
  }
  if (tick_ == 0)
    run<true>(model, data, state);
  else
    run<false>(model, data, state);
}

void Scheduler::reset() {
  tick_ = 0;
  fault_ = {};
  for (Link& link : links_) link.stages.reset();
  for (Hot& h : hot_) {
    h.pos = 0;
    h.next_event = h.next_sample = 0;
    h.next_delivery = links_[static_cast<std::size_t>(h.link)].read_offset;
    h.delivered = 0;
  }
  for (Step& s : steps_) s.countdown = 0;
  if (frame_) std::fill(frame_->state.begin(), frame_->state.end(), 0.0);
  for (auto& instance : instances_) {
    instance->invocations = 0;
    instance->controller->init();
  }
}

TickProgram Scheduler::program() const {
  TickProgram p;
  p.timestep = timestep_;
  for (const Step& step : steps_) {
    const Instance* instance = instances_[static_cast<std::size_t>(step.instance)].get();
    TickStep t;
    t.controller = instance->name;
    t.class_name = instance->class_name;
    t.origin = instance->origin;
    t.step_entry = instance->step_entry;
    t.cpp_type = instance->cpp_type;
    t.period_ticks = step.period_ticks;
    t.period = step.period;
    t.first_input = step.begin;
    t.first_output = step.middle;
    t.end = step.end;
    p.steps.push_back(std::move(t));
  }
  for (const Hot& h : hot_) {
    const Link& link = links_[static_cast<std::size_t>(h.link)];
    TickChannel c;
    c.label = link.label;
    c.input = link.is_input;
    c.sample_ticks = h.sample_ticks;
    c.read_offset = link.read_offset;
    c.ring_size = h.ring_size;
    c.lowpass = h.lowpass;
    c.affine = h.affine;
    c.gain = h.gain;
    c.bias = h.bias;
    p.channels.push_back(std::move(c));
  }
  return p;
}

bool Scheduler::useGeneratedTick(const GeneratedTick& code, std::string* why) {
  auto fail = [&](std::string message) {
    if (why) *why = std::move(message);
    return false;
  };
  if (!code) return fail("no generated tick");
  if (tick_ != 0) return fail("the scheduler has already run");
  if (code.signature != program().signature())
    return fail("the generated control tick was made for other controllers or channels; generate it again");
  if (code.state_size < 0) return fail("the generated control tick reports a negative state size");
  auto g = std::make_unique<Generated>();
  g->self = this;
  g->source.assign(hot_.size(), nullptr);
  g->target.assign(hot_.size(), nullptr);
  for (std::size_t c = 0; c < hot_.size(); ++c) {
    g->source[c] = hot_[c].source;
    g->target[c] = hot_[c].target;
    g->stages.push_back(hot_[c].stages);
  }
  for (Step& step : steps_) {
    g->controller.push_back(step.controller);
    g->invocations.push_back(step.invocations);
  }
  g->state.assign((static_cast<std::size_t>(code.state_size) + sizeof(double) - 1) / sizeof(double) + 1, 0.0);
  g->frame.source = g->source.data();
  g->frame.target = g->target.data();
  g->frame.stages = g->stages.data();
  g->frame.controller = g->controller.data();
  g->frame.invocations = g->invocations.data();
  g->frame.state = g->state.data();
  g->frame.context = g.get();
  frame_ = std::move(g);
  generated_ = code;
  binding_->key = {};  // bind again at the next control(), filling the tables
  return true;
}

std::string Scheduler::failure() const {
  if (fault_.channel < 0) return {};
  const Link& link = links_[static_cast<std::size_t>(hot_[static_cast<std::size_t>(fault_.channel)].link)];
  std::string controller, port = link.label;
  for (const Step& step : steps_)
    if (fault_.channel >= step.begin && fault_.channel < step.end) {
      controller = instances_[static_cast<std::size_t>(step.instance)]->name;
      if (port.size() > controller.size() && port.compare(0, controller.size(), controller) == 0)
        port = port.substr(controller.size() + 1);
    }
  const char* what = std::isnan(fault_.value) ? "NaN" : fault_.value > 0 ? "inf" : "-inf";
  return "controller '" + controller + "' output '" + port + "' produced " + what + " at t = " +
         number(static_cast<double>(fault_.tick) * timestep_) + " s";
}

int Scheduler::find(std::string_view name) const {
  for (std::size_t i = 0; i < instances_.size(); ++i)
    if (instances_[i]->name == name) return static_cast<int>(i);
  return -1;
}

const std::string& Scheduler::name(int controller) const { return instances_.at(static_cast<std::size_t>(controller))->name; }
Controller& Scheduler::controller(int controller) { return *instances_.at(static_cast<std::size_t>(controller))->controller; }
const Declarations& Scheduler::declarations(int controller) const {
  return instances_.at(static_cast<std::size_t>(controller))->declarations;
}
int Scheduler::periodTicks(int controller) const { return instances_.at(static_cast<std::size_t>(controller))->period_ticks; }
long Scheduler::invocations(int controller) const { return instances_.at(static_cast<std::size_t>(controller))->invocations; }
const long* Scheduler::invocationCounter(int controller) const {
  return &instances_.at(static_cast<std::size_t>(controller))->invocations;
}

double* Scheduler::port(int controller, std::string_view port_name) {
  if (controller < 0 || controller >= controllerCount()) return nullptr;
  const PortDeclaration* p = instances_[static_cast<std::size_t>(controller)]->declarations.find(port_name);
  return p ? p->value : nullptr;
}

void Scheduler::saveState(std::ostream& out) const {
  for (const auto& instance : instances_) {
    std::ostringstream block;
    instance->controller->saveState(block);
    const std::string bytes = block.str();
    out << instance->name << ' ' << bytes.size() << '\n';
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out << '\n';
  }
}

void Scheduler::loadState(std::istream& in) {
  std::string name;
  std::size_t size = 0;
  while (in >> name >> size) {
    in.get();  // the newline after the header
    std::string bytes(size, '\0');
    in.read(bytes.data(), static_cast<std::streamsize>(size));
    in.get();
    const int i = find(name);
    if (i < 0) throw std::runtime_error("saved controller state names unknown controller '" + name + "'");
    std::istringstream block(bytes);
    instances_[static_cast<std::size_t>(i)]->controller->loadState(block);
  }
}

}  // namespace chitin::control

// ---- the runtime side of a generated tick (chitin/generated/abi.h) ----

extern "C" double chitin_rt_tick_read(const ChitinTickFrame* frame, int channel) {
  using chitin::control::Scheduler;
  const auto& g = *static_cast<const Scheduler::Generated*>(frame->context);
  const auto& link = g.self->links_[static_cast<std::size_t>(g.self->hot_[static_cast<std::size_t>(channel)].link)];
  double element[4];
  chitin::sim::readFeature(*g.model, *g.data, *g.sim_state, link.source_ref, element);
  return element[link.source_component];
}

extern "C" void chitin_rt_tick_write(const ChitinTickFrame* frame, int channel, double value) {
  using chitin::control::Scheduler;
  const auto& g = *static_cast<const Scheduler::Generated*>(frame->context);
  const auto& link = g.self->links_[static_cast<std::size_t>(g.self->hot_[static_cast<std::size_t>(channel)].link)];
  double element[4];
  if (link.target_ref.width() == 1) {
    chitin::sim::writeFeature(*g.model, *g.sim_state, link.target_ref, &value);
  } else {
    chitin::sim::readFeature(*g.model, *g.data, *g.sim_state, link.target_ref, element);
    element[link.target_component] = value;
    chitin::sim::writeFeature(*g.model, *g.sim_state, link.target_ref, element);
  }
}

extern "C" void chitin_rt_tick_fault(const ChitinTickFrame* frame, int channel, double value) {
  using chitin::control::Scheduler;
  const auto& g = *static_cast<const Scheduler::Generated*>(frame->context);
  g.self->fault(channel, frame->tick, value);
}

extern "C" double chitin_rt_channel_advance(void* stages, double x) {
  return static_cast<chitin::control::ChannelStages*>(stages)->advance(x);
}

extern "C" double chitin_rt_channel_sample(void* stages, double x) {
  return static_cast<chitin::control::ChannelStages*>(stages)->sampleAt(x);
}

extern "C" void chitin_rt_controller_step(void* controller, double t, double period) {
  static_cast<chitin::Controller*>(controller)->step(t, period);
}
