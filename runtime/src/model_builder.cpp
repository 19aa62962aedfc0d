#include "chitin/model_builder.h"

#include <cmath>
#include <limits>
#include <set>
#include <sstream>

#include <Eigen/Eigenvalues>

namespace chitin {
namespace {

[[noreturn]] void fail(const std::string& what, const std::string& name, const std::string& message) {
  throw ModelError(what + " '" + name + "': " + message);
}

std::string str(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

bool finite(const Transform& t) { return t.rotation.allFinite() && t.translation.allFinite(); }

void checkRotation(const std::string& what, const std::string& name, const Mat3& r) {
  if (!r.allFinite() || (r.transpose() * r - Mat3::Identity()).norm() > 1e-9 || r.determinant() < 0)
    fail(what, name, "placement rotation is not a proper orthonormal matrix");
}

void checkInertial(const std::string& what, const std::string& name, const Inertial& in) {
  if (!(in.mass > 0) || !std::isfinite(in.mass)) fail(what, name, "mass must be positive and finite (got " + str(in.mass) + ")");
  if (!in.com.allFinite()) fail(what, name, "centre of mass is not finite");
  const Mat3& j = in.inertia;
  if (!j.allFinite()) fail(what, name, "inertia is not finite");
  const double scale = std::max(1e-300, j.cwiseAbs().maxCoeff());
  if ((j - j.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale) fail(what, name, "inertia tensor is not symmetric");
  Eigen::SelfAdjointEigenSolver<Mat3> eig(j);
  const Vec3 p = eig.eigenvalues();
  if (p.minCoeff() < -1e-12 * scale) fail(what, name, "inertia tensor is not positive semi-definite");
  const double tol = 1e-9 * scale;
  if (p[0] + p[1] < p[2] - tol || p[0] + p[2] < p[1] - tol || p[1] + p[2] < p[0] - tol)
    fail(what, name, "principal moments violate the triangle inequality (no physical body has them)");
}

}  // namespace

Transform dhTransform(const DhParameters& dh, JointType joint, double joint_value) {
  const double theta = dh.theta + (joint == JointType::Revolute ? joint_value : 0.0);
  const double d = dh.d + (joint == JointType::Prismatic ? joint_value : 0.0);
  return Transform::RotX(dh.alpha_prev) * Transform::Translation(Vec3(dh.a_prev, 0, 0)) *
         Transform::RotZ(theta) * Transform::Translation(Vec3(0, 0, d));
}

int ModelBuilder::addRobot(const RobotSpec& spec) {
  robot_names_.push_back(spec.name);
  BodyEntry body;
  body.name = spec.body_name.empty() ? spec.name : spec.body_name;
  body.robot = static_cast<int>(robot_names_.size()) - 1;
  body.parent = -1;
  body.joint = spec.base == BaseType::Free ? JointType::Free : JointType::Fixed;
  body.placement = spec.placement;
  body.inertial = spec.inertial;
  body.velocity = spec.velocity;
  body.angular_velocity = spec.angular_velocity;
  bodies_.push_back(body);
  robot_bases_.push_back(static_cast<int>(bodies_.size()) - 1);
  return robot_bases_.back();
}

int ModelBuilder::addLink(const LinkSpec& spec) {
  if (spec.parent < 0 || spec.parent >= static_cast<int>(bodies_.size()))
    fail("link", spec.name, "parent body id " + std::to_string(spec.parent) + " does not exist (add the parent first)");
  if (spec.joint != JointType::Revolute && spec.joint != JointType::Prismatic)
    fail("link", spec.name, "joint must be revolute or prismatic");
  BodyEntry body;
  body.name = spec.name;
  body.robot = bodies_[spec.parent].robot;
  body.parent = spec.parent;
  body.joint = spec.joint;
  body.dh = spec.dh;
  // Frame i at joint value 0; the joint then rotates about / slides along its z axis.
  body.placement = spec.mount * dhTransform(spec.dh, spec.joint, 0.0);
  // cos(90 deg) is 6e-17 in double, not 0: such entries are rounding noise of an
  // exact zero. Snapping them makes right-angle frames exact, so generated code
  // can drop their products and still match the general runtime bit for bit.
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      if (std::abs(body.placement.rotation(r, c)) < 4 * std::numeric_limits<double>::epsilon())
        body.placement.rotation(r, c) = 0.0;
  body.inertial = spec.inertial;
  body.lower = spec.lower;
  body.upper = spec.upper;
  body.damping = spec.damping;
  body.friction = spec.friction;
  body.armature = spec.armature;
  body.initial = spec.initial_position;
  body.initial_velocity = spec.initial_velocity;
  bodies_.push_back(body);
  return static_cast<int>(bodies_.size()) - 1;
}

int ModelBuilder::addContactSphere(const std::string& name, int body, const Vec3& local_position, double radius) {
  contacts_.push_back(ContactEntry{name, body, local_position, radius, contact::kAllParts, false});
  return static_cast<int>(contacts_.size()) - 1;
}

int ModelBuilder::addShapeContact(const std::string& name, int body, const Vec3& local_position, double radius,
                                  unsigned parts) {
  contacts_.push_back(ContactEntry{name, body, local_position, radius, parts & contact::kAllParts, true});
  return static_cast<int>(contacts_.size()) - 1;
}

int ModelBuilder::addFrame(const std::string& name, int body, const Transform& placement) {
  frames_.push_back(FrameEntry{name, body, placement});
  return static_cast<int>(frames_.size()) - 1;
}

void ModelBuilder::buildFrames(Model& m, std::set<std::string>& names) const {
  for (const FrameEntry& f : frames_) {
    if (f.name.empty() || !names.insert(f.name).second) fail("frame", f.name, "name is empty or already used");
    if (f.body < 0 || f.body >= m.nbody) fail("frame", f.name, "body id " + std::to_string(f.body) + " does not exist");
    if (!finite(f.placement)) fail("frame", f.name, "placement is not finite");
    checkRotation("frame", f.name, f.placement.rotation);
    m.frame_name.push_back(f.name);
    m.frame_body.push_back(f.body);
    m.frame_placement.push_back(f.placement);
  }
  m.nframe = static_cast<int>(frames_.size());
}

int ModelBuilder::addMaterial(const std::string& name, const contact::Material& material) {
  material_names_.push_back(name);
  return terrain_.addMaterial(material);
}

int ModelBuilder::materialId(const std::string& name) const {
  for (std::size_t i = 0; i < material_names_.size(); ++i)
    if (material_names_[i] == name) return static_cast<int>(i);
  fail("material", name, "no material of that name was added");
}

void ModelBuilder::setContactMaterial(int contact, int surface, int material) {
  contact_materials_.push_back({contact, surface, material});
}

void ModelBuilder::addGround(int material, double slope_angle, const Vec3& slope_axis, double height) {
  terrain_.planes.push_back(contact::makeSlope<double>(slope_angle, slope_axis.normalized(), Vec3(0, 0, height), material));
}
void ModelBuilder::addPlane(const contact::Plane& plane) { terrain_.planes.push_back(plane); }
void ModelBuilder::addBox(const contact::Box& box) { terrain_.boxes.push_back(box); }
void ModelBuilder::addHeightfield(const contact::Heightfield& field) { terrain_.heightfields.push_back(field); }

// Free bases: the velocity coordinates are the body-frame angular and linear
// velocity of the body origin, so the world-frame values given are rotated by R^T.
void ModelBuilder::buildInitialVelocity(Model& m) const {
  m.qvel0.setZero(m.nv);
  for (int i = 0; i < m.nbody; ++i) {
    const BodyEntry& b = bodies_[i];
    const int a = m.body_v_address[i];
    const bool moving = !b.velocity.isZero(0) || !b.angular_velocity.isZero(0);
    if (!b.velocity.allFinite() || !b.angular_velocity.allFinite()) fail("robot", b.name, "initial velocity is not finite");
    if (b.joint == JointType::Fixed && moving) fail("robot", b.name, "a fixed base cannot have an initial velocity");
    if (b.joint == JointType::Free) {
      const Mat3 rt = b.placement.rotation.transpose();
      m.qvel0.segment<3>(a) = rt * b.angular_velocity;
      m.qvel0.segment<3>(a + 3) = rt * b.velocity;
    } else if (a >= 0) {
      m.qvel0[a] = b.initial_velocity;
    }
  }
}

// Runaway bounds from the model's scale L = max(1 m, the largest distance from
// the world origin of a body origin at qpos0, a contact sphere's surface or a
// terrain part's extent). Heights: the span [z_low, z_high] of those points,
// widened by 100 L on each side. Speed: 100 L/s, plus twice the speed of a fall
// through the whole height band, plus twice a bound of the initial speeds.
void ModelBuilder::buildRunawayBounds(Model& m) const {
  std::vector<Transform> world(bodies_.size());
  double extent = 0, z_low = std::numeric_limits<double>::infinity(), z_high = -z_low;
  const auto include = [&](const Vec3& p, double r) {
    extent = std::max(extent, p.norm() + r);
    z_low = std::min(z_low, p.z() - r);
    z_high = std::max(z_high, p.z() + r);
  };
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    const BodyEntry& b = bodies_[i];
    const Transform joint = b.joint == JointType::Revolute    ? Transform::RotZ(b.initial)
                            : b.joint == JointType::Prismatic ? Transform::Translation(Vec3(0, 0, b.initial))
                                                              : Transform();
    world[i] = (b.parent < 0 ? Transform() : world[static_cast<std::size_t>(b.parent)]) * b.placement * joint;
    include(world[i].translation, 0);
  }
  for (const ContactEntry& c : contacts_) include(world[static_cast<std::size_t>(c.body)].actPoint(c.position), c.radius);
  for (const auto& plane : terrain_.planes) include(plane.offset * plane.normal, 0);
  for (const auto& box : terrain_.boxes) include(box.centre, box.half_sizes.norm());
  for (const auto& field : terrain_.heightfields)
    for (double h : field.heights) include(Vec3(field.x0, field.y0, h), std::hypot((field.nx - 1) * field.dx, (field.ny - 1) * field.dy));
  const double scale = std::max(1.0, extent);
  m.opt.min_height = z_low - 100 * scale;
  m.opt.max_height = z_high + 100 * scale;
  double initial_speed = 0;
  for (const BodyEntry& b : bodies_) {
    initial_speed += b.velocity.norm() + b.angular_velocity.norm() * scale;
    initial_speed += std::abs(b.initial_velocity) * (b.joint == JointType::Revolute ? scale : 1.0);
  }
  const double fall = std::sqrt(2 * gravity_.norm() * (m.opt.max_height - m.opt.min_height));
  m.opt.max_body_speed = 100 * scale + 2 * fall + 2 * initial_speed;
}

Model ModelBuilder::build() const {
  Model m;
  m.opt = options_;
  m.gravity = gravity_;
  if (!gravity_.allFinite()) throw ModelError("environment: gravity is not finite");
  if (!(options_.timestep > 0)) throw ModelError("options: timestep must be positive (got " + str(options_.timestep) + ")");

  std::set<std::string> names;
  for (std::size_t r = 0; r < robot_names_.size(); ++r) {
    if (robot_names_[r].empty()) throw ModelError("robot #" + std::to_string(r) + ": name is empty");
  }
  m.nrobot = static_cast<int>(robot_names_.size());
  m.robot_name = robot_names_;
  m.robot_base_body = robot_bases_;
  {
    std::set<std::string> robot_set;
    for (const auto& n : robot_names_)
      if (!robot_set.insert(n).second) fail("robot", n, "name is used twice");
  }

  m.nbody = static_cast<int>(bodies_.size());
  for (int i = 0; i < m.nbody; ++i) {
    const BodyEntry& b = bodies_[i];
    const bool is_base = b.parent < 0;
    const std::string what = is_base ? "robot" : "link";
    if (b.name.empty()) throw ModelError(what + " #" + std::to_string(i) + ": name is empty");
    if (!names.insert(b.name).second && !is_base) fail(what, b.name, "name is already used by another body");
    if (!finite(b.placement)) fail(what, b.name, "placement or DH parameters are not finite");
    checkRotation(what, b.name, b.placement.rotation);
    checkInertial(what, b.name, b.inertial);
    if (!is_base) {
      if (std::isnan(b.lower) || std::isnan(b.upper) || b.lower > b.upper)
        fail("joint", b.name, "lower limit " + str(b.lower) + " exceeds upper limit " + str(b.upper));
      if (!(b.damping >= 0) || !std::isfinite(b.damping)) fail("joint", b.name, "damping must be >= 0 (got " + str(b.damping) + ")");
      if (!(b.friction >= 0) || !std::isfinite(b.friction)) fail("joint", b.name, "friction must be >= 0 (got " + str(b.friction) + ")");
      if (!(b.armature >= 0) || !std::isfinite(b.armature)) fail("joint", b.name, "armature must be >= 0 (got " + str(b.armature) + ")");
      if (!std::isfinite(b.initial)) fail("joint", b.name, "initial position is not finite");
      if (!std::isfinite(b.initial_velocity)) fail("joint", b.name, "initial velocity is not finite");
      // A link with no rotational inertia about its own axis and none from the
      // chain beyond would make the articulated inertia singular.
    }
    m.body_name.push_back(b.name);
    m.body_robot.push_back(b.robot);
    m.body_parent.push_back(b.parent);
    m.body_joint.push_back(b.joint);
    m.body_joint_placement.push_back(b.placement);
    m.body_dh.push_back(Vec4Tpl<double>(b.dh.alpha_prev, b.dh.a_prev, b.dh.d, b.dh.theta));
    m.body_mass.push_back(b.inertial.mass);
    m.body_com.push_back(b.inertial.com);
    m.body_inertia.push_back(b.inertial.inertia);
    m.body_spatial_inertia.push_back(spatialInertia<double>(b.inertial.mass, b.inertial.com, b.inertial.inertia));

    const int nq = b.joint == JointType::Free ? 7 : b.joint == JointType::Fixed ? 0 : 1;
    const int nv = b.joint == JointType::Free ? 6 : b.joint == JointType::Fixed ? 0 : 1;
    m.body_q_address.push_back(nq > 0 ? m.nq : -1);
    m.body_v_address.push_back(nv > 0 ? m.nv : -1);
    m.body_dof_count.push_back(nv);
    m.nq += nq;
    m.nv += nv;
    for (int k = 0; k < nv; ++k) {
      m.dof_body.push_back(i);
      // Free base: e_0..e_5 (body-frame angular then linear velocity);
      // revolute: angular z (e_2); prismatic: linear z (e_5).
      m.dof_axis.push_back(b.joint == JointType::Free ? k : b.joint == JointType::Revolute ? 2 : 5);
      m.dof_damping.push_back(is_base ? 0.0 : b.damping);
      m.dof_friction.push_back(is_base ? 0.0 : b.friction);
      m.dof_armature.push_back(is_base ? 0.0 : b.armature);
      m.dof_lower.push_back(is_base ? -std::numeric_limits<double>::infinity() : b.lower);
      m.dof_upper.push_back(is_base ? std::numeric_limits<double>::infinity() : b.upper);
    }
  }

  buildFrames(m, names);
  m.qpos0.setZero(m.nq);
  for (int i = 0; i < m.nbody; ++i) {
    const BodyEntry& b = bodies_[i];
    const int a = m.body_q_address[i];
    if (b.joint == JointType::Free) {
      const Eigen::Quaterniond quat(b.placement.rotation);
      m.qpos0.segment<3>(a) = b.placement.translation;
      m.qpos0.segment<4>(a + 3) << quat.w(), quat.x(), quat.y(), quat.z();
    } else if (a >= 0) {
      m.qpos0[a] = b.initial;
    }
  }

  m.ncontact = static_cast<int>(contacts_.size());
  std::set<std::string> contact_names;
  for (const ContactEntry& c : contacts_) {
    if (c.name.empty()) throw ModelError("contact sphere #" + std::to_string(m.contact_name.size()) + ": name is empty");
    if (!contact_names.insert(c.name).second) fail("contact sphere", c.name, "name is used twice");
    if (c.body < 0 || c.body >= m.nbody) fail("contact sphere", c.name, "body id " + std::to_string(c.body) + " does not exist");
    const bool radius_ok = c.from_shape ? c.radius >= 0 : c.radius > 0;
    if (!radius_ok || !std::isfinite(c.radius)) fail("contact sphere", c.name, "radius must be positive (got " + str(c.radius) + ")");
    if (!c.position.allFinite()) fail("contact sphere", c.name, "position is not finite");
    m.contact_name.push_back(c.name);
    m.contact_body.push_back(c.body);
    m.contact_position.push_back(c.position);
    m.contact_radius.push_back(c.radius);
    m.contact_parts.push_back(static_cast<unsigned char>(c.parts));
  }
  buildInitialVelocity(m);

  m.terrain = terrain_;
  m.material_name = material_names_;
  m.nmaterial = static_cast<int>(material_names_.size());
  {
    std::set<std::string> material_set;
    for (const auto& n : material_names_) {
      if (n.empty()) throw ModelError("material: name is empty");
      if (!material_set.insert(n).second) fail("material", n, "name is used twice");
    }
  }
  for (int k = 0; k < m.nmaterial; ++k) {
    const contact::Material& mat = terrain_.materials[k];
    const std::string& n = material_names_[k];
    if (!(mat.stiffness >= 0) || !(mat.damping >= 0) || !(mat.tangential_stiffness >= 0) || !(mat.tangential_damping >= 0))
      fail("material", n, "stiffness and damping values must be >= 0");
    if (!(mat.mu_static >= 0) || !(mat.mu_dynamic >= 0) || mat.mu_dynamic > mat.mu_static)
      fail("material", n, "friction needs 0 <= mu_dynamic <= mu_static (got mu_static " + str(mat.mu_static) +
                              ", mu_dynamic " + str(mat.mu_dynamic) + ")");
    if (!(mat.adhesion >= 0)) fail("material", n, "adhesion must be >= 0");
  }
  auto check_material = [&](const std::string& part, int id) {
    if (id < 0 || id >= m.nmaterial)
      throw ModelError("terrain " + part + ": material id " + std::to_string(id) + " does not exist");
  };
  for (std::size_t k = 0; k < terrain_.planes.size(); ++k) {
    check_material("plane #" + std::to_string(k), terrain_.planes[k].material);
    if (std::abs(terrain_.planes[k].normal.norm() - 1) > 1e-9)
      throw ModelError("terrain plane #" + std::to_string(k) + ": normal is not a unit vector");
  }
  for (std::size_t k = 0; k < terrain_.boxes.size(); ++k) {
    check_material("box #" + std::to_string(k), terrain_.boxes[k].material);
    if (!(terrain_.boxes[k].half_sizes.minCoeff() > 0))
      throw ModelError("terrain box #" + std::to_string(k) + ": half sizes must be positive");
  }
  for (std::size_t k = 0; k < terrain_.heightfields.size(); ++k) {
    const auto& h = terrain_.heightfields[k];
    check_material("heightfield #" + std::to_string(k), h.material);
    if (h.nx < 2 || h.ny < 2 || static_cast<int>(h.heights.size()) != h.nx * h.ny || !(h.dx > 0) || !(h.dy > 0))
      throw ModelError("terrain heightfield #" + std::to_string(k) +
                       ": needs nx, ny >= 2, nx*ny heights and positive spacing");
  }
  if (!contact_materials_.empty()) {  // identity, then the pairs given
    m.contact_surface_material.resize(static_cast<std::size_t>(m.ncontact) * m.nmaterial);
    for (int c = 0; c < m.ncontact; ++c)
      for (int s = 0; s < m.nmaterial; ++s) m.contact_surface_material[c * m.nmaterial + s] = s;
    for (const ContactMaterial& p : contact_materials_) {
      if (p.contact < 0 || p.contact >= m.ncontact)
        throw ModelError("contact material: contact id " + std::to_string(p.contact) + " does not exist");
      check_material("contact '" + m.contact_name[p.contact] + "'", p.surface);
      check_material("contact '" + m.contact_name[p.contact] + "'", p.material);
      m.contact_surface_material[p.contact * m.nmaterial + p.surface] = p.material;
    }
  }
  buildRunawayBounds(m);
  return m;
}

}  // namespace chitin
