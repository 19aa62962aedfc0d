#include "chitin/control/registry.h"

#include <cxxabi.h>
#include <dlfcn.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <map>
#include <mutex>

#include "chitin/sim/registry.h"  // nearestName

namespace chitin::control {

namespace {

thread_local RegistrationScope* g_scope = nullptr;

// Registrations made before global() exists or outside any scope wait here.
struct PendingStatic {
  std::vector<RegistrationScope::Entry> entries;
  std::mutex mutex;
};
PendingStatic& pendingStatic() {
  static PendingStatic pending;
  return pending;
}

// What each loaded shared object registered during its first dlopen (static
// initialisers run only once per process, so a second registry replays these).
struct PluginRecord {
  std::vector<RegistrationScope::Entry> entries;
  std::vector<sim::SensorClass> sensors;
  std::vector<sim::ActuatorClass> actuators;
};
std::mutex g_plugin_mutex;
std::map<void*, PluginRecord>& pluginRecords() {
  static std::map<void*, PluginRecord> records;
  return records;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "(none)" : out;
}

}  // namespace

// "user::MyPD" from typeid's mangled name; empty for a type the generated
// code could not name (local or unnamed-namespace classes, or no name given).
static std::string nameableType(const char* mangled) {
  if (mangled == nullptr || *mangled == 0) return {};
  int status = 0;
  char* demangled = abi::__cxa_demangle(mangled, nullptr, nullptr, &status);
  std::string out = status == 0 && demangled ? demangled : "";
  std::free(demangled);
  for (char c : out)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == ':')) return {};  // templates, lambdas
  if (out.find("(anonymous") != std::string::npos) return {};
  return out;
}

bool registerControllerClass(const char* name, ControllerFactory factory, const char* doc) {
  return registerControllerClassOfType(name, factory, doc, nullptr);
}

bool registerControllerClassOfType(const char* name, ControllerFactory factory, const char* doc,
                                   const char* mangled_type) {
  RegistrationScope::Entry entry{name ? name : "", factory, doc ? doc : "", nameableType(mangled_type)};
  if (g_scope) {
    for (const auto& e : g_scope->entries_)
      if (e.name == entry.name) return false;
    g_scope->entries_.push_back(std::move(entry));
    return true;
  }
  PendingStatic& pending = pendingStatic();
  std::lock_guard<std::mutex> lock(pending.mutex);
  for (const auto& e : pending.entries)
    if (e.name == entry.name) return false;
  pending.entries.push_back(std::move(entry));
  return true;
}

RegistrationScope::RegistrationScope() : outer_(g_scope) { g_scope = this; }
RegistrationScope::~RegistrationScope() { g_scope = outer_; }

void RegistrationScope::commit(ControllerRegistry& registry, const std::string& origin) const {
  for (const Entry& e : entries_) {
    ControllerFactory factory = e.factory;
    registry.add({e.name, [factory] { return factory(); }, origin, e.doc, "", e.cpp_type});
  }
}

ControllerRegistry& ControllerRegistry::global() {
  static ControllerRegistry registry = [] {
    ControllerRegistry r;
    registerStandardControllers(r);
    return r;
  }();
  // Static registrations (from the executable's own objects) may arrive after
  // the registry was first used; take them over on every access.
  PendingStatic& pending = pendingStatic();
  std::lock_guard<std::mutex> lock(pending.mutex);
  for (const RegistrationScope::Entry& e : pending.entries) {
    if (registry.find(e.name)) continue;  // a stdlib name taken by a static class: the stdlib wins
    ControllerFactory factory = e.factory;
    registry.add({e.name, [factory] { return factory(); }, "static", e.doc, "", e.cpp_type});
  }
  pending.entries.clear();
  return registry;
}

void ControllerRegistry::add(ControllerClass controller_class) {
  if (controller_class.name.empty()) throw std::invalid_argument("a controller class needs a name");
  if (!controller_class.create)
    throw std::invalid_argument("controller class '" + controller_class.name + "' has no factory");
  if (const ControllerClass* existing = find(controller_class.name))
    throw std::invalid_argument("controller class '" + controller_class.name + "' is already registered (from " +
                                existing->origin + ")");
  classes_.push_back(std::move(controller_class));
}

const ControllerClass* ControllerRegistry::find(std::string_view name) const {
  for (const ControllerClass& c : classes_)
    if (c.name == name) return &c;
  return nullptr;
}

std::vector<std::string> ControllerRegistry::names() const {
  std::vector<std::string> out;
  for (const ControllerClass& c : classes_) out.push_back(c.name);
  std::sort(out.begin(), out.end());
  return out;
}

std::string ControllerRegistry::unknownClassMessage(std::string_view name) const {
  const std::vector<std::string> available = names();
  std::string message = "unknown controller class '" + std::string(name) + "'";
  const std::string near = sim::nearestName(name, available);
  if (!near.empty()) message += " (did you mean '" + near + "'?)";
  return message + "; available: " + joined(available);
}

std::unique_ptr<Controller> ControllerRegistry::create(std::string_view name) const {
  const ControllerClass* c = find(name);
  if (!c) throw UnknownControllerError(unknownClassMessage(name));
  std::unique_ptr<Controller> instance = c->create();
  if (!instance) throw std::runtime_error("controller class '" + c->name + "': factory returned null");
  return instance;
}

std::vector<PortInfo> ControllerRegistry::describe(std::string_view name, const std::vector<ShapeValue>& shape) const {
  std::unique_ptr<Controller> instance = create(name);
  Declarations d;
  declareShaped(*instance, shape, d);
  std::vector<PortInfo> out;
  for (const PortDeclaration& p : d.ports()) out.push_back({p.kind, p.name, p.default_value, p.unit, p.doc, p.optional});
  return out;
}

std::vector<std::pair<std::string, std::string>> ControllerRegistry::describeFileParameters(
    std::string_view name, const std::vector<ShapeValue>& shape) const {
  std::unique_ptr<Controller> instance = create(name);
  Declarations d;
  declareShaped(*instance, shape, d);
  std::vector<std::pair<std::string, std::string>> out;
  for (const FileParameterDeclaration& f : d.fileParameters()) out.emplace_back(f.name, f.doc);
  return out;
}

std::vector<ShapeDeclaration> ControllerRegistry::describeShape(std::string_view name) const {
  std::unique_ptr<Controller> instance = create(name);
  ShapeDeclarations s;
  instance->declareShape(s);
  std::vector<ShapeDeclaration> out = s.all();
  for (ShapeDeclaration& d : out) d.count = nullptr, d.choice = nullptr, d.list = nullptr;  // the instance dies here
  return out;
}

std::vector<std::string> ControllerRegistry::loadPlugin(const std::string& path, sim::ClassRegistry* classes) {
  for (const auto& [loaded, names] : plugins_)
    if (loaded == path) return names;

  std::lock_guard<std::mutex> lock(g_plugin_mutex);
  PluginRecord record;
  {
    RegistrationScope scope;
    sim::ClassRegistrationScope class_scope;
    dlerror();
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* why = dlerror();
      throw PluginError("cannot load plugin '" + path + "': " + (why ? why : "unknown dlopen error"));
    }
    auto& records = pluginRecords();
    auto it = records.find(handle);
    if (it == records.end())
      it = records.emplace(handle, PluginRecord{scope.entries(), class_scope.sensors(), class_scope.actuators()}).first;
    record = it->second;
    // The handle stays open for the life of the process: instances and
    // factories point into it.
  }
  if (record.entries.empty() && record.sensors.empty() && record.actuators.empty())
    throw PluginError("plugin '" + path +
                      "' registered no classes (use CHITIN_REGISTER_CONTROLLER, CHITIN_REGISTER_SENSOR or "
                      "CHITIN_REGISTER_ACTUATOR, and do not link chitin_runtime into the plugin)");
  if (classes == nullptr && !(record.sensors.empty() && record.actuators.empty()))
    throw PluginError("plugin '" + path + "' registers sensor or actuator classes, but is loaded for controllers only");
  for (const auto& e : record.entries)
    if (const ControllerClass* existing = find(e.name))
      throw PluginError("plugin '" + path + "': controller class '" + e.name + "' is already registered (from " +
                        existing->origin + ")");
  for (const sim::SensorClass& c : record.sensors)
    if (classes->findSensor(c.name) || classes->findActuator(c.name))
      throw PluginError("plugin '" + path + "': class '" + c.name + "' is already registered");
  for (const sim::ActuatorClass& c : record.actuators)
    if (classes->findSensor(c.name) || classes->findActuator(c.name))
      throw PluginError("plugin '" + path + "': class '" + c.name + "' is already registered");
  std::vector<std::string> names;
  for (const auto& e : record.entries) {
    ControllerFactory factory = e.factory;
    add({e.name, [factory] { return factory(); }, path, e.doc, "", e.cpp_type});
    names.push_back(e.name);
  }
  for (const sim::SensorClass& c : record.sensors) classes->addSensor(c), names.push_back(c.name);
  for (const sim::ActuatorClass& c : record.actuators) classes->addActuator(c), names.push_back(c.name);
  plugins_.emplace_back(path, names);
  return names;
}

}  // namespace chitin::control
