#include "chitin/sim/feature.h"

#include <cmath>
#include <cstring>
#include <stdexcept>

#include "chitin/energy.h"
#include "chitin/sim/perturbation.h"
#include "chitin/sim/registry.h"

namespace chitin::sim {

const char* featureTypeName(FeatureType type) {
  switch (type) {
    case FeatureType::Scalar: return "scalar";
    case FeatureType::Vec3: return "vec3";
    case FeatureType::Quaternion: return "quaternion";
  }
  return "?";
}

const char* featureAccessName(FeatureAccess access) {
  switch (access) {
    case FeatureAccess::ReadOnly: return "read-only";
    case FeatureAccess::Input: return "input";
    case FeatureAccess::Parameter: return "parameter";
  }
  return "?";
}

const char* objectKindName(ObjectKind kind) {
  switch (kind) {
    case ObjectKind::Joint: return "joint";
    case ObjectKind::Body: return "body";
    case ObjectKind::Contact: return "contact";
    case ObjectKind::Sensor: return "sensor";
    case ObjectKind::Actuator: return "actuator";
    case ObjectKind::Robot: return "robot";
    case ObjectKind::Experiment: return "experiment";
    case ObjectKind::Controller: return "controller";
    case ObjectKind::Perturbation: return "perturbation";
  }
  return "?";
}

namespace {

using T = FeatureType;
using A = FeatureAccess;

struct ModelFeature {
  FeatureInfo info;
  FeatureSource source;
};

const std::vector<ModelFeature>& jointTable() {
  static const std::vector<ModelFeature> table = {
      {{"Joint_Angle", T::Scalar, "rad", A::ReadOnly, "joint position (m for a prismatic joint)"},
       FeatureSource::JointAngle},
      {{"Joint_Velocity", T::Scalar, "rad/s", A::ReadOnly, "joint velocity (m/s for a prismatic joint)"},
       FeatureSource::JointVelocity},
      {{"Joint_Acceleration", T::Scalar, "rad/s^2", A::ReadOnly,
        "joint acceleration at the current state with the inputs held (m/s^2 prismatic)"},
       FeatureSource::JointAcceleration},
      {{"Joint_Torque", T::Scalar, "N m", A::Input,
        "raw torque command added to the joint each tick, besides any actuator (N prismatic)"},
       FeatureSource::JointTorque},
      {{"Joint_AppliedTorque", T::Scalar, "N m", A::ReadOnly,
        "total torque applied in the last tick: Joint_Torque plus actuators (N prismatic)"},
       FeatureSource::JointAppliedTorque},
      {{"Joint_GoalAngle", T::Scalar, "rad", A::Input,
        "position set-point read by a PositionServo; starts at the initial joint position"},
       FeatureSource::JointGoalAngle},
      {{"Joint_GoalVelocity", T::Scalar, "rad/s", A::Input, "velocity set-point read by a VelocityServo"},
       FeatureSource::JointGoalVelocity},
      {{"Joint_ReactionForce", T::Vec3, "N", A::ReadOnly,
        "force the parent exerts on the link through the joint, link axes"},
       FeatureSource::JointReactionForce},
      {{"Joint_ReactionMoment", T::Vec3, "N m", A::ReadOnly,
        "moment the parent exerts on the link through the joint, about the joint origin, link axes"},
       FeatureSource::JointReactionMoment},
  };
  return table;
}

const std::vector<ModelFeature>& bodyTable() {
  static const std::vector<ModelFeature> table = {
      {{"Body_Position", T::Vec3, "m", A::ReadOnly, "body-frame origin, world frame"}, FeatureSource::BodyPosition},
      {{"Body_Orientation", T::Quaternion, "1", A::ReadOnly, "unit quaternion (w, x, y, z) of body axes in world"},
       FeatureSource::BodyOrientation},
      {{"Body_Velocity", T::Vec3, "m/s", A::ReadOnly, "velocity of the body origin, world frame"},
       FeatureSource::BodyVelocity},
      {{"Body_AngularVelocity", T::Vec3, "rad/s", A::ReadOnly, "angular velocity, world frame"},
       FeatureSource::BodyAngularVelocity},
      {{"Body_Acceleration", T::Vec3, "m/s^2", A::ReadOnly,
        "acceleration of the body origin, world frame, without gravity (0 at rest)"},
       FeatureSource::BodyAcceleration},
      {{"Body_AngularAcceleration", T::Vec3, "rad/s^2", A::ReadOnly, "angular acceleration, world frame"},
       FeatureSource::BodyAngularAcceleration},
      {{"Body_ExternalForce", T::Vec3, "N", A::ReadOnly,
        "sum of the contact and perturbation forces on the body, world frame (no gravity, no joint forces)"},
       FeatureSource::BodyExternalForce},
      {{"Body_ExternalTorque", T::Vec3, "N m", A::ReadOnly,
        "moment of the contact and perturbation wrenches about the body origin, world frame"},
       FeatureSource::BodyExternalTorque},
  };
  return table;
}

const std::vector<ModelFeature>& contactTable() {
  static const std::vector<ModelFeature> table = {
      {{"Contact_Force", T::Vec3, "N", A::ReadOnly, "force of the terrain on the sphere, world frame"},
       FeatureSource::ContactForce},
      {{"Contact_Active", T::Scalar, "1", A::ReadOnly, "1 while the sphere penetrates the terrain, else 0"},
       FeatureSource::ContactActive},
      {{"Contact_Position", T::Vec3, "m", A::ReadOnly,
        "surface point where the contact force acts, world frame; while not touching, the sphere's lowest "
        "point along gravity"},
       FeatureSource::ContactPosition},
      {{"Contact_Depth", T::Scalar, "m", A::ReadOnly, "penetration depth of the sphere; 0 while not touching"},
       FeatureSource::ContactDepth},
  };
  return table;
}

const std::vector<ModelFeature>& robotTable() {
  static const std::vector<ModelFeature> table = {
      {{"Robot_CenterOfMass", T::Vec3, "m", A::ReadOnly, "centre of mass of the robot's bodies, world frame"},
       FeatureSource::RobotCenterOfMass},
      {{"Robot_Momentum", T::Vec3, "kg m/s", A::ReadOnly,
        "linear momentum of the robot's bodies (total mass times centre-of-mass velocity), world frame"},
       FeatureSource::RobotMomentum},
      {{"Robot_AngularMomentum", T::Vec3, "kg m^2/s", A::ReadOnly,
        "angular momentum of the robot's bodies about its centre of mass, world frame"},
       FeatureSource::RobotAngularMomentum},
      {{"Robot_KineticEnergy", T::Scalar, "N m", A::ReadOnly,
        "kinetic energy of the robot's bodies, sum of 1/2 v^T I v (rotor armature excluded), J"},
       FeatureSource::RobotKineticEnergy},
      {{"Robot_PotentialEnergy", T::Scalar, "N m", A::ReadOnly,
        "gravitational potential energy -sum m g . c of the robot's bodies, J: zero with the centre of mass in "
        "the plane through the world origin normal to gravity (z = 0 for the default gravity)"},
       FeatureSource::RobotPotentialEnergy},
      {{"Robot_Energy", T::Scalar, "N m", A::ReadOnly,
        "Robot_KineticEnergy + Robot_PotentialEnergy, J (no contact or joint-limit springs)"},
       FeatureSource::RobotEnergy},
  };
  return table;
}

const std::vector<ModelFeature>& experimentTable() {
  static const std::vector<ModelFeature> table = {
      {{"Experiment_Time", T::Scalar, "s", A::ReadOnly, "simulated time since the start of the run"},
       FeatureSource::ExperimentTime},
  };
  return table;
}

const std::vector<ModelFeature>& controllerTable() {
  static const std::vector<ModelFeature> table = {
      {{"Controller_Steps", T::Scalar, "1", A::ReadOnly,
        "how many times the control code has run: its step() calls so far (a log row at t counts those at times "
        "before t, so 0 at t = 0)"},
       FeatureSource::ControllerSteps},
  };
  return table;
}

const std::vector<ModelFeature>& perturbationTable() {
  static const std::vector<ModelFeature> table = {
      {{"Perturb_Active", T::Scalar, "1", A::ReadOnly,
        "1 while the perturbation acts, else 0: at time t, 1 when the pulse covers any part of the tick [t, t + h) "
        "(c > 0)"},
       FeatureSource::PerturbActive},
  };
  return table;
}

const std::vector<ModelFeature>& tableOf(ObjectKind kind) {
  static const std::vector<ModelFeature> empty;
  switch (kind) {
    case ObjectKind::Joint: return jointTable();
    case ObjectKind::Body: return bodyTable();
    case ObjectKind::Contact: return contactTable();
    case ObjectKind::Robot: return robotTable();
    case ObjectKind::Experiment: return experimentTable();
    case ObjectKind::Controller: return controllerTable();
    case ObjectKind::Perturbation: return perturbationTable();
    default: return empty;
  }
}

std::vector<FeatureInfo> infosOf(ObjectKind kind) {
  std::vector<FeatureInfo> out;
  for (const ModelFeature& f : tableOf(kind)) out.push_back(f.info);
  return out;
}

void appendClassFeatures(std::vector<CatalogEntry>& out, ObjectKind kind, const std::string& class_name,
                         const std::vector<FeatureInfo>& features) {
  for (const FeatureInfo& f : features) out.push_back({kind, class_name, f});
}

void appendParameters(std::vector<CatalogEntry>& out, ObjectKind kind, const std::string& class_name,
                      const std::vector<ParameterInfo>& parameters) {
  for (const ParameterInfo& p : parameters)
    out.push_back({kind, class_name, {p.name, p.type, p.unit, FeatureAccess::Parameter, p.doc}});
}

// Copies a 3-vector expression into out[0..2].
template <typename Derived>
void store3(double* out, const Eigen::MatrixBase<Derived>& expression) {
  const Vec3 value = expression;
  out[0] = value[0];
  out[1] = value[1];
  out[2] = value[2];
}

}  // namespace

const std::vector<FeatureInfo>& modelFeatures(ObjectKind kind) {
  static const std::vector<FeatureInfo> joint = infosOf(ObjectKind::Joint);
  static const std::vector<FeatureInfo> body = infosOf(ObjectKind::Body);
  static const std::vector<FeatureInfo> contact = infosOf(ObjectKind::Contact);
  static const std::vector<FeatureInfo> robot = infosOf(ObjectKind::Robot);
  static const std::vector<FeatureInfo> experiment = infosOf(ObjectKind::Experiment);
  static const std::vector<FeatureInfo> controller = infosOf(ObjectKind::Controller);
  static const std::vector<FeatureInfo> perturbation = infosOf(ObjectKind::Perturbation);
  static const std::vector<FeatureInfo> none;
  switch (kind) {
    case ObjectKind::Joint: return joint;
    case ObjectKind::Body: return body;
    case ObjectKind::Contact: return contact;
    case ObjectKind::Robot: return robot;
    case ObjectKind::Experiment: return experiment;
    case ObjectKind::Controller: return controller;
    case ObjectKind::Perturbation: return perturbation;
    default: return none;
  }
}

std::vector<CatalogEntry> featureCatalog(const ClassRegistry& registry) {
  std::vector<CatalogEntry> out;
  for (ObjectKind kind :
       {ObjectKind::Joint, ObjectKind::Body, ObjectKind::Contact, ObjectKind::Robot, ObjectKind::Experiment,
        ObjectKind::Controller, ObjectKind::Perturbation})
    for (const FeatureInfo& f : modelFeatures(kind)) out.push_back({kind, "", f});
  for (const std::string& name : registry.sensorNames()) {
    const SensorClass& c = *registry.findSensor(name);
    appendClassFeatures(out, ObjectKind::Sensor, name, c.outputs);
    appendParameters(out, ObjectKind::Sensor, name, c.parameters);
  }
  for (const std::string& name : registry.actuatorNames()) {
    const ActuatorClass& c = *registry.findActuator(name);
    appendClassFeatures(out, ObjectKind::Actuator, name, c.inputs);
    appendClassFeatures(out, ObjectKind::Actuator, name, c.outputs);
    appendParameters(out, ObjectKind::Actuator, name, c.parameters);
  }
  return out;
}

std::vector<CatalogEntry> featureCatalog() { return featureCatalog(ClassRegistry::builtin()); }

std::optional<FeatureRef> resolveModelFeature(const Model& model, ObjectKind kind, int id, std::string_view name,
                                              std::string* error) {
  auto fail = [&](const std::string& message) -> std::optional<FeatureRef> {
    if (error) *error = message;
    return std::nullopt;
  };
  std::string object;
  std::vector<const std::vector<ModelFeature>*> tables;
  if (kind == ObjectKind::Joint || kind == ObjectKind::Body) {
    if (id < 0 || id >= model.nbody) return fail("no body with id " + std::to_string(id));
    const bool has_joint = model.body_dof_count[id] == 1;
    object = std::string(has_joint ? "link '" : "body '") + model.body_name[id] + "'";
    if (kind == ObjectKind::Joint && !has_joint) return fail(object + " has no 1-dof joint");
    if (has_joint) tables.push_back(&jointTable());
    if (kind == ObjectKind::Body) tables.push_back(&bodyTable());
  } else if (kind == ObjectKind::Contact) {
    if (id < 0 || id >= model.ncontact) return fail("no contact with id " + std::to_string(id));
    object = "contact '" + model.contact_name[id] + "'";
    tables.push_back(&contactTable());
  } else if (kind == ObjectKind::Robot) {
    if (id < 0 || id >= model.nrobot) return fail("no robot with id " + std::to_string(id));
    object = "robot '" + model.robot_name[id] + "'";
    tables.push_back(&robotTable());
  } else if (kind == ObjectKind::Experiment) {
    object = "the experiment";
    tables.push_back(&experimentTable());
  } else if (kind == ObjectKind::Controller || kind == ObjectKind::Perturbation) {
    if (id < 0) return fail(std::string("no ") + objectKindName(kind) + " with id " + std::to_string(id));
    object = std::string(objectKindName(kind)) + " " + std::to_string(id);
    tables.push_back(kind == ObjectKind::Controller ? &controllerTable() : &perturbationTable());
  } else {
    return fail("resolveModelFeature handles joints, bodies, contacts, robots, controllers, perturbations and the "
                "experiment only");
  }
  std::vector<std::string> names;
  for (const auto* table : tables) {
    for (const ModelFeature& f : *table) {
      if (f.info.name == name) {
        FeatureRef ref;
        ref.source = f.source;
        ref.index = id;
        ref.type = f.info.type;
        ref.access = f.info.access;
        return ref;
      }
      names.push_back(f.info.name);
    }
  }
  std::string message = object + " has no feature '" + std::string(name) + "'";
  const std::string nearest = nearestName(name, names);
  if (!nearest.empty()) message += "; did you mean '" + nearest + "'?";
  message += " (features:";
  for (const std::string& n : names) message += " " + n;
  return fail(message + ")");
}

std::optional<FeatureRef> resolveFrameFeature(const Model& model, int frame, std::string_view name,
                                              std::string* error) {
  if (frame < 0 || frame >= model.nframe) {
    if (error) *error = "no frame with id " + std::to_string(frame);
    return std::nullopt;
  }
  std::optional<FeatureRef> ref = resolveModelFeature(model, ObjectKind::Body, model.frame_body[frame], name, error);
  const FeatureSource body_sources[] = {FeatureSource::BodyPosition, FeatureSource::BodyOrientation,
                                        FeatureSource::BodyVelocity, FeatureSource::BodyAngularVelocity,
                                        FeatureSource::BodyAcceleration};
  const FeatureSource frame_sources[] = {FeatureSource::FramePosition, FeatureSource::FrameOrientation,
                                         FeatureSource::FrameVelocity, FeatureSource::FrameAngularVelocity,
                                         FeatureSource::FrameAcceleration};
  if (ref)
    for (int k = 0; k < 5; ++k)
      if (ref->source == body_sources[k]) {
        ref->source = frame_sources[k];
        ref->index = frame;
        return ref;
      }
  if (error) *error = "frame '" + model.frame_name[frame] + "' (a fixed link) has no feature '" + std::string(name) + "'";
  return std::nullopt;
}

namespace {

void storeQuaternion(double* out, const Mat3& rotation) {
  Eigen::Quaterniond quat(rotation);
  if (quat.w() < 0) quat.coeffs() = -quat.coeffs();  // one sign, so logged curves are continuous near identity
  out[0] = quat.w();
  out[1] = quat.x();
  out[2] = quat.y();
  out[3] = quat.z();
}

/// A fixed frame's Body* quantity: the frame rides on its body at
/// r = placement.translation (body coordinates).
void readFrame(const Model& model, const Data& data, FeatureSource source, int frame, double* out) {
  const int b = model.frame_body[static_cast<std::size_t>(frame)];
  const Transform& placement = model.frame_placement[static_cast<std::size_t>(frame)];
  const Transform& pose = data.body_pose_world[b];
  const Vec6& vel = data.body_velocity[b];
  const Vec3 w = vel.head<3>(), r = placement.translation;
  switch (source) {
    case FeatureSource::FramePosition: store3(out, pose.actPoint(r)); return;
    case FeatureSource::FrameOrientation: storeQuaternion(out, pose.rotation * placement.rotation); return;
    case FeatureSource::FrameVelocity: store3(out, pose.rotation * (vel.tail<3>() + w.cross(r))); return;
    case FeatureSource::FrameAngularVelocity: store3(out, pose.rotation * w); return;
    case FeatureSource::FrameAcceleration: {
      // Classical acceleration of the origin, then of the point r: + alpha x r + w x (w x r).
      const Vec6& acc = data.body_acceleration[b];
      const Vec3 origin = acc.tail<3>() + w.cross(vel.tail<3>());
      const Vec3 point = origin + acc.head<3>().cross(r) + w.cross(w.cross(r));
      store3(out, pose.rotation * point + model.gravity);
      return;
    }
    default: throw std::logic_error("readFrame: not a frame feature");
  }
}

// The address of element `component` of a feature whose value is stored as
// plain doubles (what sim::readFeature copies and sim::writeFeature
// overwrites), or nullptr for computed features (poses, orientations, flags).
const double* elementOf(const Model& model, const Data& data, const SimState& state, const FeatureRef& ref,
                        int component) {
  using S = FeatureSource;
  const int i = ref.index;
  if (i < 0 || !storedAsPlainDoubles(ref.source)) return nullptr;
  const std::size_t at = static_cast<std::size_t>(i);
  switch (ref.source) {
    case S::JointAngle: return data.q.data() + model.body_q_address[at];
    case S::JointVelocity: return data.v.data() + model.body_v_address[at];
    case S::JointAcceleration: return data.qacc.data() + model.body_v_address[at];
    case S::JointTorque: return state.joint_command_torque.data() + model.body_v_address[at];
    case S::JointAppliedTorque: return data.applied_force.data() + model.body_v_address[at];
    case S::JointGoalAngle: return state.joint_goal_angle.data() + model.body_v_address[at];
    case S::JointGoalVelocity: return state.joint_goal_velocity.data() + model.body_v_address[at];
    case S::ContactForce: return data.contact_force[at].data() + component;
    case S::SensorOutput: return state.sensor_output.data() + state.sensor_output_address[at] + ref.offset + component;
    case S::SensorParameter: return state.sensor_param.data() + state.sensor_param_address[at] + ref.offset + component;
    case S::ActuatorInput: return state.actuator_input.data() + state.actuator_input_address[at] + ref.offset + component;
    case S::ActuatorOutput:
      return state.actuator_output.data() + state.actuator_output_address[at] + ref.offset + component;
    case S::ActuatorParameter:
      return state.actuator_param.data() + state.actuator_param_address[at] + ref.offset + component;
    case S::ControllerPort: return at < state.controller_port.size() ? state.controller_port[at] : nullptr;
    default: return nullptr;
  }
}

}  // namespace

namespace {

// The features of a robot (i its id), computed over its bodies.
void readRobot(const Model& model, const Data& data, const FeatureRef& ref, double* out) {
  const int i = ref.index;
  switch (ref.source) {
    case FeatureSource::RobotCenterOfMass: store3(out, centerOfMass(model, data, i)); return;
    case FeatureSource::RobotMomentum: store3(out, spatialMomentum(model, data, i).tail<3>()); return;
    case FeatureSource::RobotAngularMomentum: store3(out, centroidalAngularMomentum(model, data, i)); return;
    case FeatureSource::RobotKineticEnergy: out[0] = kineticEnergy(model, data, i); return;
    case FeatureSource::RobotPotentialEnergy: out[0] = potentialEnergy(model, data, i); return;
    case FeatureSource::RobotEnergy: out[0] = kineticEnergy(model, data, i) + potentialEnergy(model, data, i); return;
    default: throw std::logic_error("readRobot: not a robot feature");
  }
}

// Where contact i acts: the surface point while touching, else the sphere's
// lowest point along gravity (its centre without gravity), which is where a
// flat ground is first touched.
Vec3 contactPosition(const Model& model, const Data& data, int i) {
  if (data.contact_touching[i]) return data.contact_point[i];
  const Vec3 centre = data.body_pose_world[model.contact_body[i]].actPoint(model.contact_position[i]);
  const double g = model.gravity.norm();
  return g > 0 ? Vec3(centre + model.contact_radius[i] * model.gravity / g) : centre;
}

}  // namespace

void readFeature(const Model& model, const Data& data, const SimState& state, const FeatureRef& ref, double* out) {
  const int i = ref.index;
  if (ref.component != kWholeValue) {
    double whole[4];
    readFeature(model, data, state, wholeValue(ref), whole);
    out[0] = ref.component == kNormComponent ? std::sqrt(whole[0] * whole[0] + whole[1] * whole[1] + whole[2] * whole[2])
                                             : whole[ref.component];
    return;
  }
  switch (ref.source) {
    case FeatureSource::JointAngle: out[0] = data.q[model.body_q_address[i]]; return;
    case FeatureSource::JointVelocity: out[0] = data.v[model.body_v_address[i]]; return;
    case FeatureSource::JointAcceleration: out[0] = data.qacc[model.body_v_address[i]]; return;
    case FeatureSource::JointTorque: out[0] = state.joint_command_torque[model.body_v_address[i]]; return;
    case FeatureSource::JointAppliedTorque: out[0] = data.applied_force[model.body_v_address[i]]; return;
    case FeatureSource::JointGoalAngle: out[0] = state.joint_goal_angle[model.body_v_address[i]]; return;
    case FeatureSource::JointGoalVelocity: out[0] = state.joint_goal_velocity[model.body_v_address[i]]; return;
    case FeatureSource::JointReactionForce:
      store3(out, data.joint_wrench[i].tail<3>());
      return;
    case FeatureSource::JointReactionMoment:
      store3(out, data.joint_wrench[i].head<3>());
      return;
    case FeatureSource::BodyPosition:
      store3(out, data.body_pose_world[i].translation);
      return;
    case FeatureSource::BodyOrientation: storeQuaternion(out, data.body_pose_world[i].rotation); return;
    case FeatureSource::FramePosition:
    case FeatureSource::FrameOrientation:
    case FeatureSource::FrameVelocity:
    case FeatureSource::FrameAngularVelocity:
    case FeatureSource::FrameAcceleration: readFrame(model, data, ref.source, i, out); return;
    case FeatureSource::BodyVelocity:
      store3(out, data.body_pose_world[i].rotation * data.body_velocity[i].tail<3>());
      return;
    case FeatureSource::BodyAngularVelocity:
      store3(out, data.body_pose_world[i].rotation * data.body_velocity[i].head<3>());
      return;
    case FeatureSource::BodyAcceleration: {
      // Spatial -> classical acceleration of the origin (add omega x v), then
      // remove the fictitious -g that the recursions carry.
      const Vec6& vel = data.body_velocity[i];
      const Vec3 classical = data.body_acceleration[i].tail<3>() + vel.head<3>().cross(vel.tail<3>());
      store3(out, data.body_pose_world[i].rotation * classical + model.gravity);
      return;
    }
    case FeatureSource::BodyAngularAcceleration:
      // The angular part of the spatial acceleration is d(omega)/dt in body axes.
      store3(out, data.body_pose_world[i].rotation * data.body_acceleration[i].head<3>());
      return;
    case FeatureSource::BodyExternalForce:  // body_external_force: [moment about the origin; force], body axes
      store3(out, data.body_pose_world[i].rotation * data.body_external_force[i].tail<3>());
      return;
    case FeatureSource::BodyExternalTorque:
      store3(out, data.body_pose_world[i].rotation * data.body_external_force[i].head<3>());
      return;
    case FeatureSource::ContactForce: store3(out, data.contact_force[i]); return;
    case FeatureSource::ContactActive: out[0] = data.contact_touching[i] ? 1.0 : 0.0; return;
    case FeatureSource::ContactPosition: store3(out, contactPosition(model, data, i)); return;
    case FeatureSource::ContactDepth: out[0] = data.contact_touching[i] ? data.contact_depth[i] : 0.0; return;
    case FeatureSource::RobotCenterOfMass:
    case FeatureSource::RobotMomentum:
    case FeatureSource::RobotAngularMomentum:
    case FeatureSource::RobotKineticEnergy:
    case FeatureSource::RobotPotentialEnergy:
    case FeatureSource::RobotEnergy: readRobot(model, data, ref, out); return;
    case FeatureSource::ExperimentTime: out[0] = data.time; return;
    case FeatureSource::ControllerSteps: {
      const std::size_t at = static_cast<std::size_t>(i);
      if (at >= state.controller_steps.size() || state.controller_steps[at] == nullptr)
        throw std::logic_error("readFeature: Controller_Steps of a controller the simulation does not run");
      out[0] = static_cast<double>(*state.controller_steps[at]);
      return;
    }
    case FeatureSource::PerturbActive:
      // The tick starting now, as applyPerturbations sees it: 1 exactly when it adds a wrench.
      out[0] = pulseCoverage(state.perturbations.at(static_cast<std::size_t>(i)), data.time, model.opt.timestep) > 0
                   ? 1.0
                   : 0.0;
      return;
    case FeatureSource::SensorOutput: {
      const double* src = &state.sensor_output[state.sensor_output_address[i] + ref.offset];
      for (int k = 0; k < ref.width(); ++k) out[k] = src[k];
      return;
    }
    case FeatureSource::SensorParameter: {
      const double* src = &state.sensor_param[state.sensor_param_address[i] + ref.offset];
      for (int k = 0; k < ref.width(); ++k) out[k] = src[k];
      return;
    }
    case FeatureSource::ActuatorInput: {
      const double* src = &state.actuator_input[state.actuator_input_address[i] + ref.offset];
      for (int k = 0; k < ref.width(); ++k) out[k] = src[k];
      return;
    }
    case FeatureSource::ActuatorOutput: {
      const double* src = &state.actuator_output[state.actuator_output_address[i] + ref.offset];
      for (int k = 0; k < ref.width(); ++k) out[k] = src[k];
      return;
    }
    case FeatureSource::ActuatorParameter: {
      const double* src = &state.actuator_param[state.actuator_param_address[i] + ref.offset];
      for (int k = 0; k < ref.width(); ++k) out[k] = src[k];
      return;
    }
    case FeatureSource::ControllerPort: {
      const double* src = i >= 0 && i < static_cast<int>(state.controller_port.size())
                              ? state.controller_port[static_cast<std::size_t>(i)]
                              : nullptr;
      if (src == nullptr) throw std::logic_error("readFeature: controller port slot is not bound");
      out[0] = *src;
      return;
    }
    case FeatureSource::None: break;
  }
  throw std::logic_error("readFeature: unresolved feature reference");
}

void writeFeature(const Model& model, SimState& state, const FeatureRef& ref, const double* values) {
  const int i = ref.index;
  double* dst = nullptr;
  switch (ref.source) {
    case FeatureSource::JointTorque: dst = &state.joint_command_torque[model.body_v_address[i]]; break;
    case FeatureSource::JointGoalAngle: dst = &state.joint_goal_angle[model.body_v_address[i]]; break;
    case FeatureSource::JointGoalVelocity: dst = &state.joint_goal_velocity[model.body_v_address[i]]; break;
    case FeatureSource::SensorParameter:
      dst = &state.sensor_param[state.sensor_param_address[i] + ref.offset];
      break;
    case FeatureSource::ActuatorInput:
      dst = &state.actuator_input[state.actuator_input_address[i] + ref.offset];
      break;
    case FeatureSource::ActuatorParameter:
      dst = &state.actuator_param[state.actuator_param_address[i] + ref.offset];
      break;
    case FeatureSource::ControllerPort:
      if (ref.access == FeatureAccess::ReadOnly || i < 0 || i >= static_cast<int>(state.controller_port.size()) ||
          state.controller_port[static_cast<std::size_t>(i)] == nullptr)
        throw std::logic_error("writeFeature: controller port is read-only or not bound");
      dst = state.controller_port[static_cast<std::size_t>(i)];
      break;
    default:
      throw std::logic_error("writeFeature: feature is read-only (the compiler should have rejected the write)");
  }
  if (ref.component == kWholeValue) {
    for (int k = 0; k < ref.width(); ++k) dst[k] = values[k];
  } else if (ref.component == kNormComponent || ref.access == FeatureAccess::ReadOnly) {
    throw std::logic_error("writeFeature: the norm of a vector is read-only");
  } else {
    dst[ref.component] = values[0];
  }
}

bool storedAsPlainDoubles(FeatureSource source) {
  using S = FeatureSource;
  switch (source) {
    case S::JointAngle:
    case S::JointVelocity:
    case S::JointAcceleration:
    case S::JointTorque:
    case S::JointAppliedTorque:
    case S::JointGoalAngle:
    case S::JointGoalVelocity:
    case S::ContactForce:
    case S::SensorOutput:
    case S::SensorParameter:
    case S::ActuatorInput:
    case S::ActuatorOutput:
    case S::ActuatorParameter:
    case S::ControllerPort: return true;
    default: return false;
  }
}

const double* featureElement(const Model& model, const Data& data, const SimState& state, const FeatureRef& ref,
                             int component) {
  if (component < 0 || component >= ref.width() || ref.component == kNormComponent) return nullptr;
  const double* p = ref.component == kWholeValue ? elementOf(model, data, state, ref, component)
                                                 : elementOf(model, data, state, wholeValue(ref), ref.component);
  if (p == nullptr) return nullptr;
  double element[4];
  readFeature(model, data, state, ref, element);
  return std::memcmp(p, &element[component], sizeof(double)) == 0 ? p : nullptr;
}

const double* featureStorage(const Model& model, const Data& data, const SimState& state, const FeatureRef& ref) {
  const double* first = featureElement(model, data, state, ref, 0);
  for (int c = 1; first != nullptr && c < ref.width(); ++c)
    if (featureElement(model, data, state, ref, c) != first + c) return nullptr;
  return first;
}

std::vector<std::string> componentNames(FeatureType type) {
  switch (type) {
    case FeatureType::Scalar: return {};
    case FeatureType::Vec3: return {"x", "y", "z", "norm"};
    case FeatureType::Quaternion: return {"w", "x", "y", "z"};
  }
  return {};
}

std::optional<FeatureRef> selectComponent(const FeatureRef& whole, std::string_view name) {
  if (whole.component != kWholeValue) return std::nullopt;
  const std::vector<std::string> names = componentNames(whole.type);
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (names[k] != name) continue;
    FeatureRef ref = whole;
    ref.whole_type = whole.type;
    ref.type = FeatureType::Scalar;
    ref.component = names[k] == "norm" ? kNormComponent : static_cast<int>(k);
    if (ref.component == kNormComponent) ref.access = FeatureAccess::ReadOnly;
    return ref;
  }
  return std::nullopt;
}

FeatureRef wholeValue(const FeatureRef& ref) {
  if (ref.component == kWholeValue) return ref;
  FeatureRef whole = ref;
  whole.type = ref.whole_type;
  whole.component = kWholeValue;
  return whole;
}

}  // namespace chitin::sim
