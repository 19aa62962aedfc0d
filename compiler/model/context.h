// Internal to the model compiler: the state the phases share, and the phases
// themselves (one .cpp file each, run in order by compile_model.cpp).
#pragma once

#include <filesystem>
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
  // A LINK with `joint = fixed` is merged into the nearest ancestor that moves
  // (its host): mass, inertia, contacts and child links are moved there.
  bool merged = false;
  std::size_t host = 0;      // index in Context::bodies of the body carrying it (itself if not merged)
  Transform in_host;         // this body's frame in the host's frame (identity if not merged)
  int frame = -1;            // merged: its fixed frame in the Model (features read it)
};

struct ContactPlan {
  const Object* object = nullptr;  // the CONTACT
  const Object* owner = nullptr;   // the BODY or LINK carrying it
  Vec3 at = Vec3::Zero();
  double radius = 0;
  const Object* material = nullptr;  // the CONTACT's own MATERIAL, or null (the surface's is used)
};

/// Contact `contact` (index in contact_plans) touching a surface of material
/// `surface` uses material `combined` (indices in material_plans).
struct ContactMaterialPlan {
  std::size_t contact = 0;
  int surface = 0, combined = 0;
};

/// Hunt-Crossley damping d [s/m] from a dashpot c [N s/m]: d = c / (k * this),
/// so the two laws damp alike at this penetration (phase_environment.cpp).
constexpr double kHuntCrossleyReferenceDepth = 0.01;  // m
/// One generated contact point of a shape, in the body frame.
struct ShapePoint {
  Vec3 at = Vec3::Zero();
  double radius = 0;                   // 0: a point
  unsigned parts = contact::kAllParts;  // terrain parts it touches
};

/// The collision geometry of a free base's BODY shape (phase_contacts.cpp).
struct ShapePlan {
  const Object* body = nullptr;  // the BODY or LINK whose shape it is
  std::string shape;        // "box", "sphere", "cylinder" or (a LINK's capsule) "radius": the property
  bool collide = true;      // false: the points are only used for the start-clearance warning
  std::size_t carrier = 0;  // index in Context::bodies of the body carrying the points (a fixed link's host)
  std::vector<ShapePoint> points;  // in the carrier's frame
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
      grounds, obstacles, terrains, experiments;
  std::vector<BodyPlan> bodies;  // bases and links, in the order they are added to the builder
  std::map<const Object*, std::size_t> body_index;  // object -> index in `bodies`
  std::map<const Object*, int> robot_of_base;        // base BODY -> robot id
  const Object* experiment = nullptr;
  std::vector<ContactPlan> contact_plans;
  std::vector<ShapePlan> shape_plans;
  std::vector<MaterialPlan> material_plans;
  std::map<const Object*, int> material_index;  // MATERIAL object -> index in material_plans
  std::vector<ContactMaterialPlan> contact_materials;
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
/// Why the folder cannot be used for files: "" when it exists as a writable
/// folder or could be created (its nearest existing ancestor is one), else
/// what is in the way. Creates nothing.
std::string folderProblem(const std::filesystem::path& folder);
/// Numbers of a tuple value (its elements' `number`s).
std::vector<double> numbers(const Value& v);
/// 3x3 rotation of a Rotation value: rpy(roll, pitch, yaw) = Rz(yaw) Ry(pitch) Rx(roll), or a quaternion (w, x, y, z).
Mat3 rotationOf(const Value& v);

/// Before the phases: `--plugin` files, `plugin = "..."` files and `source =
/// "..."` files (compiled by options.source_compiler) of CONTROLLER, SENSOR and
/// ACTUATOR blocks, the latter two relative to the file the block is written
/// in, load their controller classes into `registry` and their sensor and
/// actuator classes into `classes`.
void loadControllerPlugins(const CheckedDescription& description, DiagnosticEngine& diags,
                           const CompileOptions& options, control::ControllerRegistry& registry,
                           sim::ClassRegistry& classes);

// ---- the phases, in order ----
void applyOverrides(Context& c);         // phase_overrides.cpp: --set values checked and indexed
void assignIds(Context& c);              // phase_ids.cpp: objects sorted by kind, bodies planned
void compileBodies(Context& c);          // phase_bodies.cpp: robots, bodies, chains, links
void compileContacts(Context& c);        // phase_contacts.cpp: CONTACT spheres, BODY shape points
void compileEnvironment(Context& c);     // phase_environment.cpp: gravity, materials, ground, obstacles, terrain
void combineContactMaterials(Context& c);  // phase_contacts.cpp: a CONTACT's material with each surface's
void compileTiming(Context& c);          // phase_experiment.cpp: duration, timestep, integrator, seed
void validatePhysics(Context& c);        // phase_validate.cpp: masses, inertias, limits, warnings
bool buildModel(Context& c);             // phase_build.cpp: ModelBuilder::build, ModelError -> diagnostic
void checkShapeClearance(Context& c);     // phase_contacts.cpp: warns about a shape starting inside a surface
void compileSensors(Context& c);         // phase_sensors.cpp
void compileActuators(Context& c);       // phase_actuators.cpp
void bindFeatures(Context& c);           // phase_features.cpp: FeatureRefs for the registry
void compileControllers(Context& c);     // phase_controllers.cpp: stubs -> ControlSpec, port features
void compileExperiment(Context& c);      // phase_experiment.cpp: PERTURB, LOG, initial inputs
void computeSizes(Context& c);           // phase_build.cpp

}  // namespace chitin::model
