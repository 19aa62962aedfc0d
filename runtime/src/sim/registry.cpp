#include "chitin/sim/registry.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>

namespace chitin::sim {

int totalWidth(const std::vector<ParameterInfo>& parameters) {
  int n = 0;
  for (const ParameterInfo& p : parameters) n += featureWidth(p.type);
  return n;
}

int totalWidth(const std::vector<FeatureInfo>& features) {
  int n = 0;
  for (const FeatureInfo& f : features) n += featureWidth(f.type);
  return n;
}

namespace {
thread_local ClassRegistrationScope* g_class_scope = nullptr;

template <typename Class, typename Maker>
bool registerClass(Maker make, std::vector<Class>& (*collected)(ClassRegistrationScope&),
                   void (ClassRegistry::*add)(Class)) {
  try {
    Class c = make();
    if (g_class_scope != nullptr) {
      for (const std::string& name : g_class_scope->names())
        if (name == c.name) return false;
      collected(*g_class_scope).push_back(std::move(c));
    } else {
      (ClassRegistry::builtin().*add)(std::move(c));
    }
    return true;
  } catch (const std::exception&) {
    return false;
  }
}
}  // namespace

ClassRegistrationScope::ClassRegistrationScope() : outer_(g_class_scope) { g_class_scope = this; }
ClassRegistrationScope::~ClassRegistrationScope() { g_class_scope = outer_; }

std::vector<std::string> ClassRegistrationScope::names() const {
  std::vector<std::string> out;
  for (const SensorClass& c : sensors_) out.push_back(c.name);
  for (const ActuatorClass& c : actuators_) out.push_back(c.name);
  return out;
}

void ClassRegistrationScope::commit(ClassRegistry& registry) const {
  for (const SensorClass& c : sensors_) registry.addSensor(c);
  for (const ActuatorClass& c : actuators_) registry.addActuator(c);
}

bool registerSensorClass(SensorClassMaker make) {
  return registerClass<SensorClass>(
      make, +[](ClassRegistrationScope& s) -> std::vector<SensorClass>& { return s.sensors_; },
      &ClassRegistry::addSensor);
}

bool registerActuatorClass(ActuatorClassMaker make) {
  return registerClass<ActuatorClass>(
      make, +[](ClassRegistrationScope& s) -> std::vector<ActuatorClass>& { return s.actuators_; },
      &ClassRegistry::addActuator);
}

ClassRegistry& ClassRegistry::builtin() {
  static ClassRegistry registry = [] {
    ClassRegistry r;
    registerBuiltinClasses(r);
    return r;
  }();
  return registry;
}

void ClassRegistry::addSensor(SensorClass sensor_class) {
  if (findSensor(sensor_class.name) || findActuator(sensor_class.name))
    throw std::invalid_argument("class '" + sensor_class.name + "' is already registered");
  if (!sensor_class.create) throw std::invalid_argument("sensor class '" + sensor_class.name + "' has no factory");
  sensors_.push_back(std::move(sensor_class));
}

void ClassRegistry::addActuator(ActuatorClass actuator_class) {
  if (findSensor(actuator_class.name) || findActuator(actuator_class.name))
    throw std::invalid_argument("class '" + actuator_class.name + "' is already registered");
  if (!actuator_class.create)
    throw std::invalid_argument("actuator class '" + actuator_class.name + "' has no factory");
  actuators_.push_back(std::move(actuator_class));
}

const SensorClass* ClassRegistry::findSensor(std::string_view name) const {
  for (const SensorClass& c : sensors_)
    if (c.name == name) return &c;
  return nullptr;
}

const ActuatorClass* ClassRegistry::findActuator(std::string_view name) const {
  for (const ActuatorClass& c : actuators_)
    if (c.name == name) return &c;
  return nullptr;
}

std::vector<std::string> ClassRegistry::sensorNames() const {
  std::vector<std::string> names;
  for (const SensorClass& c : sensors_) names.push_back(c.name);
  std::sort(names.begin(), names.end());
  return names;
}

std::vector<std::string> ClassRegistry::actuatorNames() const {
  std::vector<std::string> names;
  for (const ActuatorClass& c : actuators_) names.push_back(c.name);
  std::sort(names.begin(), names.end());
  return names;
}

namespace {

int editDistance(std::string_view a, std::string_view b) {
  std::vector<int> previous(b.size() + 1), current(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) previous[j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    current[0] = static_cast<int>(i);
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                        std::tolower(static_cast<unsigned char>(b[j - 1]));
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, previous[j - 1] + (same ? 0 : 1)});
    }
    std::swap(previous, current);
  }
  return previous[b.size()];
}

}  // namespace

std::string nearestName(std::string_view name, const std::vector<std::string>& candidates) {
  std::string best;
  int best_distance = 0;
  for (const std::string& c : candidates) {
    const int d = editDistance(name, c);
    if (best.empty() || d < best_distance) {
      best = c;
      best_distance = d;
    }
  }
  // Farther than about a third of the name is a guess, not a typo.
  const int allowed = std::max<int>(2, static_cast<int>(name.size()) / 3);
  return best_distance <= allowed ? best : std::string();
}

std::vector<double> completeParameters(const std::string& class_name, const std::vector<ParameterInfo>& parameters,
                                       const std::vector<double>& given) {
  const int width = totalWidth(parameters);
  std::vector<double> values;
  if (given.empty()) {
    for (const ParameterInfo& p : parameters) values.insert(values.end(), p.default_value.begin(), p.default_value.end());
  } else {
    values = given;
  }
  if (static_cast<int>(values.size()) != width)
    throw SimulationError(class_name + ": expected " + std::to_string(width) + " parameter values, got " +
                          std::to_string(values.size()));
  std::size_t k = 0;
  for (const ParameterInfo& p : parameters) {
    for (int e = 0; e < featureWidth(p.type); ++e, ++k) {
      if (!(values[k] >= p.minimum))  // also rejects NaN
        throw SimulationError(class_name + ": parameter '" + p.name + "' = " + std::to_string(values[k]) +
                              " is below its minimum " + std::to_string(p.minimum));
    }
  }
  return values;
}

}  // namespace chitin::sim

namespace chitin::sim {

void registerBuiltinSensors(ClassRegistry& registry);    // sensors.cpp
void registerBuiltinActuators(ClassRegistry& registry);  // actuators.cpp

void registerBuiltinClasses(ClassRegistry& registry) {
  registerBuiltinSensors(registry);
  registerBuiltinActuators(registry);
}

}  // namespace chitin::sim
