// Internal to the model compiler: the state the phases share, and the phases
// themselves (one .cpp file each, run in order by compile_model.cpp).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "chitin/model_builder.h"
#include "model/compile_model.h"

namespace chitin::model {

/// What the ids phase learns about one body (robot base or link).
struct BodyPlan {
  const Object* object = nullptr;  // BODY or LINK
  const Object* robot = nullptr;
  bool is_link = false;
  const Object* parent = nullptr;  // LINK: the BODY or LINK it hangs from
  const Object* chain = nullptr;   // LINK: its CHAIN
  bool first_in_chain = false;     // LINK: gets the chain's mount transform
  int id = -1;                     // body id once added to the builder
  RobotSpec robot_spec;            // BODY (base)
  LinkSpec link_spec;              // LINK
  double mass = 0;
  Mat3 inertia = Mat3::Zero();
};

struct ContactPlan {
  const Object* object = nullptr;  // the CONTACT
  const Object* owner = nullptr;   // the BODY or LINK carrying it
  Vec3 at = Vec3::Zero();
  double radius = 0;
};

struct MaterialPlan {
  std::string name;  // MATERIAL path, or "<surface path>.material" for a surface's own copy
  const Object* object = nullptr;
  contact::Material material;
};

struct SurfacePlan {
  enum class Kind { Ground, Plane, Box, Heightfield };
  Kind kind = Kind::Ground;
  const Object* object = nullptr;
  int material = 0;  // index into Context::material_plans
  double slope = 0, offset = 0;
  Vec3 normal = Vec3::UnitZ();
  contact::Box box;
  contact::Heightfield field;
};

struct Context {
  Context(const CheckedDescription& d, DiagnosticEngine& g, const CompileOptions& o, const sim::ClassRegistry& c,
          CompiledExperiment& x)
      : desc(d), names(d.names), diags(g), options(o), classes(c), out(x) {}

  const CheckedDescription& desc;
  const Namespace& names;
  DiagnosticEngine& diags;
  const CompileOptions& options;
  const sim::ClassRegistry& classes;
  CompiledExperiment& out;
  ModelBuilder builder;

  /// `--set` values by parameter path.
  std::map<std::string, ParameterOverride> overrides;  // parameters (checked, normalised)
  std::vector<ParameterOverride> input_overrides;       // inputs: values at t = 0

  // Objects by kind, in declaration order (filled by the ids phase).
  std::vector<const Object*> robots, chains, contacts, sensors, actuators, controllers, materials, environments,
      grounds, obstacles, terrains, experiments, unsupported;
  std::vector<BodyPlan> bodies;  // bases and links, in the order they are added to the builder
  std::map<const Object*, std::size_t> body_index;  // object -> index in `bodies`
  std::map<const Object*, int> robot_of_base;        // base BODY -> robot id
  const Object* experiment = nullptr;
  std::vector<ContactPlan> contact_plans;
  std::vector<MaterialPlan> material_plans;
  std::map<const Object*, int> material_index;  // MATERIAL object -> index in material_plans
  std::vector<SurfacePlan> surfaces;
  Vec3 gravity = Vec3(0, 0, -9.81);
  double timestep = 1e-4;

  // ---- property access (an override wins over the file) ----
  /// The value of `name` on `o`: the --set override, else the valid property
  /// (written or defaulted), else nullptr.
  const Value* value(const Object& o, const std::string& name) const;
  /// Whether the user gave `name` (in the file or with --set), not a default.
  bool given(const Object& o, const std::string& name) const;
  double number(const Object& o, const std::string& name, double fallback = 0) const;
  Vec3 vec3(const Object& o, const std::string& name, const Vec3& fallback = Vec3::Zero()) const;
  Mat3 rotation(const Object& o, const std::string& name) const;
  std::string text(const Object& o, const std::string& name) const;  // String or Symbol
  /// The object a reference property names (first target), or nullptr.
  const Object* reference(const Object& o, const std::string& name) const;

  // ---- where to report ----
  SourceRange where(const Object& o) const;                            // the block's name
  SourceRange where(const Object& o, const std::string& property) const;  // the property, else the block
  Diagnostic& error(const Object& o, const std::string& message);
  Diagnostic& error(const Object& o, const std::string& property, const std::string& message);
  Diagnostic& warning(const Object& o, const std::string& property, const std::string& message);
};

/// "0.05 s": a time for a message, six significant digits.
std::string secondsText(double s);

/// The inertia tensor of an `inertia` tuple (ixx, iyy, izz, ixy, ixz, iyz).
Mat3 inertiaFromTuple(const Value& v);
/// Numbers of a tuple value (its elements' `number`s).
std::vector<double> numbers(const Value& v);
/// 3x3 rotation of a Rotation value: rpy(roll, pitch, yaw) = Rz(yaw) Ry(pitch) Rx(roll), or a quaternion (w, x, y, z).
Mat3 rotationOf(const Value& v);

/// Before the phases: `--plugin` files, CONTROLLER `plugin = "..."` files and
/// `source = "..."` files (compiled by options.source_compiler), the latter two
/// relative to the file the stub is written in, load into `registry`.
void loadControllerPlugins(const CheckedDescription& description, DiagnosticEngine& diags,
                           const CompileOptions& options, control::ControllerRegistry& registry);

// ---- the phases, in order ----
void applyOverrides(Context& c);         // phase_overrides.cpp: --set values checked and indexed
void assignIds(Context& c);              // phase_ids.cpp: objects sorted by kind, bodies planned
void compileBodies(Context& c);          // phase_bodies.cpp: robots, bodies, chains, links
void compileContacts(Context& c);        // phase_contacts.cpp
void compileEnvironment(Context& c);     // phase_environment.cpp: gravity, materials, ground, obstacles, terrain
void compileTiming(Context& c);          // phase_experiment.cpp: duration, timestep, integrator, seed
void validatePhysics(Context& c);        // phase_validate.cpp: masses, inertias, limits, warnings
bool buildModel(Context& c);             // phase_build.cpp: ModelBuilder::build, ModelError -> diagnostic
void compileSensors(Context& c);         // phase_sensors.cpp
void compileActuators(Context& c);       // phase_actuators.cpp
void bindFeatures(Context& c);           // phase_features.cpp: FeatureRefs for the registry
void compileControllers(Context& c);     // phase_controllers.cpp: stubs -> ControlSpec, port features
void compileExperiment(Context& c);      // phase_experiment.cpp: PERTURB, LOG, initial inputs
void computeSizes(Context& c);           // phase_build.cpp

}  // namespace chitin::model
