// Controller classes by name: the standard library (compiled in), classes
// registered by static initialisers in the executable, plugins (.so files
// loaded with dlopen) and, later, classes compiled in process by the JIT.
//
// Routes into a registry:
//  * add(ControllerClass): direct (the JIT can hand over any factory here).
//  * CHITIN_REGISTER_CONTROLLER in code running while a RegistrationScope is
//    active on the thread (loadPlugin opens one around dlopen; the JIT opens
//    one around running a module's static initialisers): the classes go to
//    that scope and then into its registry.
//  * CHITIN_REGISTER_CONTROLLER outside any scope: ControllerRegistry::global().
//
// Plugins are built without linking chitin_runtime; they resolve
// chitin::control::registerControllerClass (and Declarations) from the host
// executable, which must export its symbols (CMake: ENABLE_EXPORTS ON, i.e.
// -rdynamic). dlerror() names a missing symbol otherwise.
#pragma once

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "chitin/controller.h"

namespace chitin::sim {
class ClassRegistry;
}

namespace chitin::control {

struct ControllerClass {
  std::string name;                                 // what `class = "..."` names
  std::function<std::unique_ptr<Controller>()> create;
  std::string origin;                               // "stdlib", "static", the plugin path, "jit:<source>"
  std::string doc;
  /// How a generated control tick calls step() without virtual dispatch
  /// (compiler/codegen/emit_tick.cpp); both empty: through the vtable.
  std::string step_entry;  // extern "C" void f(void* controller, double t, double period), in the host (stdlib)
  std::string cpp_type;    // fully qualified C++ class ("user::MyPD"), for code compiled with the class's source
};

/// A declared port without a live instance (for the compiler and catalogs).
struct PortInfo {
  PortKind kind = PortKind::Input;
  std::string name;
  double default_value = 0;
  std::string unit;
  std::string doc;
  bool optional = false;
};

/// A plugin that cannot be loaded; the message names the file and gives dlerror().
class PluginError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// An unknown class name; the message lists the available classes.
class UnknownControllerError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

class ControllerRegistry {
 public:
  /// An empty registry (tests, sandboxes).
  ControllerRegistry() = default;
  /// The process-wide registry: the standard library plus static registrations.
  static ControllerRegistry& global();

  /// Throws std::invalid_argument if the name is taken or there is no factory.
  void add(ControllerClass controller_class);

  const ControllerClass* find(std::string_view name) const;  // nullptr if unknown
  std::vector<std::string> names() const;                    // sorted

  /// A new instance (declare() not yet called). Throws UnknownControllerError.
  std::unique_ptr<Controller> create(std::string_view name) const;
  /// "unknown controller class 'SimplePd' (did you mean 'SimplePD'?); available: PID, SimplePD"
  std::string unknownClassMessage(std::string_view name) const;
  /// Instantiates the class once, with `shape` applied, and lists its declared
  /// ports. Throws UnknownControllerError, ShapeError for a shape that does not fit.
  std::vector<PortInfo> describe(std::string_view name, const std::vector<ShapeValue>& shape = {}) const;
  /// The class's file parameters (name, doc), from the same kind of throwaway instance.
  std::vector<std::pair<std::string, std::string>> describeFileParameters(
      std::string_view name, const std::vector<ShapeValue>& shape = {}) const;
  /// The class's shape parameters (members null). Throws UnknownControllerError.
  std::vector<ShapeDeclaration> describeShape(std::string_view name) const;

  /// dlopens `path` and adds the controller classes it registers here and its
  /// sensor and actuator classes (CHITIN_REGISTER_SENSOR / _ACTUATOR) to
  /// `classes` (an error if it registers some and `classes` is null); returns
  /// the names of all of them. Loading the same file again into this registry
  /// is a no-op returning the same names; loading it into another registry
  /// adds the same classes there. Throws PluginError (file, dlerror(),
  /// duplicate names, no classes at all).
  std::vector<std::string> loadPlugin(const std::string& path, sim::ClassRegistry* classes = nullptr);

 private:
  std::vector<ControllerClass> classes_;
  std::vector<std::pair<std::string, std::vector<std::string>>> plugins_;  // path -> class names
};

/// While alive, CHITIN_REGISTER_CONTROLLER calls on this thread are collected
/// here instead of going to global(). Scopes nest (the innermost collects).
class RegistrationScope {
 public:
  struct Entry {
    std::string name;
    ControllerFactory factory = nullptr;
    std::string doc;
    std::string cpp_type;  // demangled; empty if the registration did not say
  };
  RegistrationScope();
  ~RegistrationScope();
  RegistrationScope(const RegistrationScope&) = delete;
  RegistrationScope& operator=(const RegistrationScope&) = delete;

  const std::vector<Entry>& entries() const { return entries_; }
  /// Adds every collected class to `registry` with the given origin; throws
  /// std::invalid_argument on a name already there.
  void commit(ControllerRegistry& registry, const std::string& origin) const;

 private:
  friend bool registerControllerClassOfType(const char*, ControllerFactory, const char*, const char*);
  std::vector<Entry> entries_;
  RegistrationScope* outer_ = nullptr;
};

/// Adds SimplePD and PID (stdlib/controllers/); called by global().
void registerStandardControllers(ControllerRegistry& registry);

}  // namespace chitin::control
