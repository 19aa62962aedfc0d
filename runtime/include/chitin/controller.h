// The C++ controller API: derive from chitin::Controller, bind parameters,
// inputs and outputs to member variables in declare(), and compute outputs
// from inputs in step(). A controller knows nothing about the simulator; the
// runtime (chitin/control/scheduler.h) fills the inputs through their
// channels, calls step() at the controller's period and carries the outputs
// to their targets. See docs/controllers.md.
//
//   class SimplePD : public chitin::Controller {
//    public:
//     void declare(chitin::Declarations& d) override {
//       d.parameter("kp", kp_, 1.0, "N m/rad", "proportional gain");
//       d.input("angle", angle_, "rad");
//       d.input("goal", goal_, "rad");
//       d.output("torque", torque_, "N m");
//     }
//     void step(double t, double period) override { torque_ = kp_ * (goal_ - angle_); }
//    private:
//     double kp_ = 0, angle_ = 0, goal_ = 0, torque_ = 0;
//   };
//   CHITIN_REGISTER_CONTROLLER(SimplePD, "SimplePD")
//
// This header needs only the standard library, so plugins compile against it
// without Eigen or the rest of the runtime.
#pragma once

#include <array>
#include <iosfwd>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <typeinfo>
#include <vector>

namespace chitin {

enum class PortKind { Parameter, Input, Output };
const char* portKindName(PortKind kind);  // "parameter", "input", "output"

/// One declared parameter, input or output, bound to a member variable.
struct PortDeclaration {
  PortKind kind = PortKind::Input;
  std::string name;            // e.g. "kp", "angle", "goal.x"
  double* value = nullptr;     // the controller's member variable
  double default_value = 0;    // parameters: the default written by declare(); others: unused
  std::string unit;            // SI, as in the feature catalog ("rad", "N m/rad", "1")
  std::string doc;
  bool optional = false;       // inputs: may stay unwired
  bool* connected = nullptr;   // optional inputs: set to true by the runtime when wired
};

/// A text parameter naming a file the controller reads in init() (a CSV
/// trajectory, a table of weights). The stub sets it with `name = "file.csv";`;
/// a relative path is resolved against the folder of the description file.
struct FileParameterDeclaration {
  std::string name;
  std::string* value = nullptr;  // the controller's member variable
  std::string doc;
};

/// What declare() fills. Names must be unique across all kinds (file parameters too);
/// a duplicate throws std::invalid_argument (a bug in the controller class).
class Declarations {
 public:
  /// A parameter (a feature: settable from the stub, --set, panels, or another
  /// controller's output). Writes `default_value` into `value` now.
  Declarations& parameter(std::string name, double& value, double default_value, std::string unit = "1",
                          std::string doc = {});
  /// An input the stub must wire (INPUTVAR name { feature = ...; }).
  Declarations& input(std::string name, double& value, std::string unit = "1", std::string doc = {});
  /// An input that may stay unwired; `connected` tells step() whether it is.
  Declarations& optionalInput(std::string name, double& value, bool& connected, std::string unit = "1",
                              std::string doc = {});
  /// An output; its value is held between invocations.
  Declarations& output(std::string name, double& value, std::string unit = "1", std::string doc = {});

  /// A file parameter (see FileParameterDeclaration); `value` keeps what it holds as the default.
  Declarations& fileParameter(std::string name, std::string& value, std::string doc = {});

  /// Vector-valued ports are declared as scalars "name.x", "name.y", "name.z".
  Declarations& input3(const std::string& name, std::array<double, 3>& value, const std::string& unit = "1",
                       const std::string& doc = {});
  Declarations& output3(const std::string& name, std::array<double, 3>& value, const std::string& unit = "1",
                        const std::string& doc = {});

  const std::vector<PortDeclaration>& ports() const { return ports_; }
  /// The port named `name` (any kind), or nullptr.
  const PortDeclaration* find(std::string_view name) const;
  /// Names of the ports of one kind, in declaration order.
  std::vector<std::string> names(PortKind kind) const;
  const std::vector<FileParameterDeclaration>& fileParameters() const { return files_; }
  /// The file parameter named `name`, or nullptr.
  const FileParameterDeclaration* findFile(std::string_view name) const;

 private:
  Declarations& add(PortDeclaration port);
  std::vector<PortDeclaration> ports_;
  std::vector<FileParameterDeclaration> files_;
};

/// Shape parameters decide which ports a class declares: a number of legs, a
/// named gait pattern, a list of phase offsets. The stub writes them like other
/// parameters (`legs = 4; pattern = trot; phases = (0, 0.5, 0.5, 0);`); they
/// are applied after declareShape() and before declare(), and are fixed for the
/// run (they are not features: nothing can change them while it runs).
enum class ShapeKind { Count, Choice, List };
const char* shapeKindName(ShapeKind kind);  // "whole number", "name", "list of numbers"

struct ShapeDeclaration {
  ShapeKind kind = ShapeKind::Count;
  std::string name;
  std::string doc;
  int* count = nullptr;  // Count: the member, its default and its range
  int default_count = 0, minimum = 0, maximum = 0;
  std::string* choice = nullptr;     // Choice: the member ("" until the stub names one)
  std::vector<std::string> choices;  // the names the stub may write
  std::vector<double>* list = nullptr;  // List: the member (empty until the stub gives one)
  std::string unit;                     // List: unit of the elements ("cycle": bare numbers)
};

/// A shape parameter's value as the stub gives it.
struct ShapeValue {
  std::string name;
  ShapeKind kind = ShapeKind::Count;
  double number = 0;         // Count
  std::string text;          // Choice
  std::vector<double> list;  // List
};

/// A shape that does not fit together (a pattern for six legs with legs = 4),
/// thrown by declare() or by ShapeDeclarations::apply; `parameter` names the
/// shape parameter the message is about, so the compiler reports it there.
class ShapeError : public std::invalid_argument {
 public:
  ShapeError(std::string parameter, const std::string& message)
      : std::invalid_argument(message), parameter_(std::move(parameter)) {}
  const std::string& parameter() const { return parameter_; }

 private:
  std::string parameter_;
};

/// What declareShape() fills. A duplicate name throws std::invalid_argument.
class ShapeDeclarations {
 public:
  /// A whole number in [minimum, maximum]; writes `default_value` into `value` now.
  ShapeDeclarations& count(std::string name, int& value, int default_value, int minimum, int maximum,
                           std::string doc = {});
  /// One of `choices`; `value` is cleared now and stays empty unless the stub names one.
  ShapeDeclarations& choice(std::string name, std::string& value, std::vector<std::string> choices,
                            std::string doc = {});
  /// A list of numbers; `value` is cleared now and stays empty unless the stub gives one.
  ShapeDeclarations& list(std::string name, std::vector<double>& value, std::string unit = "1", std::string doc = {});

  const std::vector<ShapeDeclaration>& all() const { return shapes_; }
  const ShapeDeclaration* find(std::string_view name) const;
  /// Writes `v` into its member. Throws ShapeError (naming v.name) for a name
  /// the class does not declare, a value of the wrong kind, a count out of
  /// range or a name that is not one of the choices.
  void apply(const ShapeValue& v) const;

 private:
  ShapeDeclarations& add(ShapeDeclaration shape);
  std::vector<ShapeDeclaration> shapes_;
};

/// The base class of every controller. One object per instance (per stub):
/// every instance has its own state.
class Controller {
 public:
  virtual ~Controller() = default;

  /// Registers parameters (with defaults and units), inputs and outputs.
  /// Called once, after the shape (if any) and before any parameter is set.
  virtual void declare(Declarations& d) = 0;

  /// Optional: declares the shape parameters (see ShapeDeclarations). Called
  /// right after construction; the stub's shape values are applied before
  /// declare(), which may then declare ports that depend on them.
  virtual void declareShape(ShapeDeclarations& s) { (void)s; }

  /// Called after the stub's parameter values were applied and before the
  /// first step (and again on a reset). Inputs are not valid yet.
  virtual void init() {}

  /// Reads the input members, writes the output members. t is the simulated
  /// time of this invocation (a multiple of `period`), period the time between
  /// invocations, s. Must not allocate (it runs inside the simulation tick).
  virtual void step(double t, double period) = 0;

  /// Optional: internal state for learning controllers (text or binary, the
  /// class's choice); loadState must accept what saveState wrote.
  virtual void saveState(std::ostream& out) const { (void)out; }
  virtual void loadState(std::istream& in) { (void)in; }
};

/// declareShape(), the shape values, then declare(d): how the runtime and the
/// compiler declare an instance. Throws ShapeError for a shape that does not fit.
void declareShaped(Controller& controller, const std::vector<ShapeValue>& shape, Declarations& d);

namespace control {

using ControllerFactory = std::unique_ptr<Controller> (*)();

/// What CHITIN_REGISTER_CONTROLLER calls from a static initialiser: adds the
/// class to the registry being loaded on this thread (a plugin or JIT module,
/// see RegistrationScope in chitin/control/registry.h), otherwise to
/// ControllerRegistry::global(). Never throws; returns false on a duplicate name.
bool registerControllerClass(const char* name, ControllerFactory factory, const char* doc);

/// The same, also recording the class's C++ type (`typeid(Class).name()`,
/// mangled): a generated control tick compiled together with the class's
/// source then calls its step() directly and can inline it
/// (compiler/codegen/emit_tick.cpp). What CHITIN_REGISTER_CONTROLLER calls.
bool registerControllerClassOfType(const char* name, ControllerFactory factory, const char* doc,
                                   const char* mangled_type);

}  // namespace control
}  // namespace chitin

#define CHITIN_CONTROLLER_CONCAT_INNER(a, b) a##b
#define CHITIN_CONTROLLER_CONCAT(a, b) CHITIN_CONTROLLER_CONCAT_INNER(a, b)

/// Makes `Class` findable by `Name` (a string literal). Use at namespace scope
/// in a .cpp file, once per class. Class may be namespace-qualified.
#define CHITIN_REGISTER_CONTROLLER(Class, Name)                                                          \
  namespace {                                                                                            \
  const bool CHITIN_CONTROLLER_CONCAT(chitin_controller_registered_, __COUNTER__) =                      \
      ::chitin::control::registerControllerClassOfType(                                                  \
          Name, +[]() -> std::unique_ptr<::chitin::Controller> { return std::make_unique<Class>(); }, \
          #Class, typeid(Class).name());                                                                 \
  }
