// `joint = fixed` links: merged into their parent at compile time. A chain
// with a fixed link must equal the same chain with that link's mass lumped
// into its parent by hand (the inertia combination written out here).
#include <cmath>
#include <cstdio>

#include "model_test_support.h"

namespace chitin::model::test {
namespace {

std::string num(double x) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", x);
  return buffer;
}

// The bracket's DH: alpha 30 deg, a 0.4 m, d 0.05 m, theta 20 deg.
const double kAlpha = 30 * M_PI / 180, kA = 0.4, kD = 0.05, kTheta = 20 * M_PI / 180;

const std::string kHead = R"(
ROBOT arm {
  base = fixed;
  BODY pivot { mass = 0.1 kg; sphere = 1 cm; position = (0, 0, 1 m); }
  CHAIN links {
)";
const std::string kUpperDh = "dh = (alpha = 90 deg, a = 0, d = 0, theta = -90 deg); initial = 40 deg;";
const std::string kLowerBody =
    "mass = 0.4 kg; com = (0.15 m, 0.01 m, 0); inertia = (ixx = 1e-4, iyy = 3e-3, izz = 3e-3, ixy = 0, ixz = 0, "
    "iyz = 0); initial = -30 deg; damping = 0.01;";
const std::string kTail = R"(
  }
}
EXPERIMENT swing { duration = 0.5 s; timestep = 0.1 ms; integrator = rk4; }
)";

std::string withFixedLink() {
  return kHead + "    LINK upper { " + kUpperDh +
         " mass = 0.5 kg; com = (0.2 m, 0, 0); inertia = (ixx = 2e-4, iyy = 6e-3, izz = 6e-3, ixy = 0, ixz = 0, "
         "iyz = 0); }\n"
         "    LINK bracket { joint = fixed; dh = (alpha = 30 deg, a = 0.4 m, d = 0.05 m, theta = 20 deg);\n"
         "                   mass = 0.3 kg; com = (0.02 m, 0.01 m, -0.01 m);\n"
         "                   inertia = (ixx = 1e-3, iyy = 2e-3, izz = 2.5e-3, ixy = 1e-4, ixz = 0, iyz = -2e-4);\n"
         "                   CONTACT knob { at = (0.03 m, 0, 0); radius = 1 cm; } }\n"
         "    LINK lower { dh = (alpha = 0, a = 0.1 m, d = 0, theta = 0); " +
         kLowerBody + " }\n" + kTail;
}

/// The same arm written by hand: the bracket's mass lumped into `upper`, and
/// `lower` hung from `upper` through the bracket's frame (a CHAIN mount).
std::string lumpedByHand() {
  // Bracket frame in upper's frame: RotX(alpha) TransX(a) RotZ(theta) TransZ(d).
  const Mat3 r = (Eigen::AngleAxisd(kAlpha, Vec3::UnitX()) * Eigen::AngleAxisd(kTheta, Vec3::UnitZ())).toRotationMatrix();
  const Vec3 p = Vec3(kA, 0, 0) + r * Vec3(0, 0, kD);
  // Two parts: upper (m1, c1, I1) and the bracket (m2, c2, I2 in its axes).
  const double m1 = 0.5, m2 = 0.3, m = m1 + m2;
  const Vec3 c1(0.2, 0, 0), c2 = r * Vec3(0.02, 0.01, -0.01) + p;
  Mat3 i1 = Mat3::Zero(), i2;
  i1.diagonal() << 2e-4, 6e-3, 6e-3;
  i2 << 1e-3, 1e-4, 0, 1e-4, 2e-3, -2e-4, 0, -2e-4, 2.5e-3;
  const Vec3 c = (m1 * c1 + m2 * c2) / m;
  const Vec3 d1 = c1 - c, d2 = c2 - c;
  const Mat3 inertia = i1 + m1 * (d1.dot(d1) * Mat3::Identity() - d1 * d1.transpose()) + r * i2 * r.transpose() +
                       m2 * (d2.dot(d2) * Mat3::Identity() - d2 * d2.transpose());
  const Eigen::Quaterniond q(r);
  return kHead + "    LINK upper { " + kUpperDh + " mass = " + num(m) + " kg; com = (" + num(c.x()) + ", " +
         num(c.y()) + ", " + num(c.z()) + "); inertia = (ixx = " + num(inertia(0, 0)) + ", iyy = " +
         num(inertia(1, 1)) + ", izz = " + num(inertia(2, 2)) + ", ixy = " + num(inertia(0, 1)) + ", ixz = " +
         num(inertia(0, 2)) + ", iyz = " + num(inertia(1, 2)) + ");\n" +
         "      CONTACT knob { at = (" + num((r * Vec3(0.03, 0, 0) + p).x()) + ", " +
         num((r * Vec3(0.03, 0, 0) + p).y()) + ", " + num((r * Vec3(0.03, 0, 0) + p).z()) +
         "); radius = 1 cm; } }\n  }\n  CHAIN rest {\n    parent = links.upper; attach = (" + num(p.x()) + ", " +
         num(p.y()) + ", " + num(p.z()) + "); orient = (" + num(q.w()) + ", " + num(q.x()) + ", " + num(q.y()) +
         ", " + num(q.z()) + ");\n" + "    LINK lower { dh = (alpha = 0, a = 0.1 m, d = 0, theta = 0); " +
         kLowerBody + " }\n" + kTail;
}

TEST(FixedLink, EqualsTheChainWithItsMassLumpedByHand) {
  auto fixed = compileText(withFixedLink());
  auto lumped = compileText(lumpedByHand());
  ASSERT_TRUE(fixed->experiment) << fixed->messages();
  ASSERT_TRUE(lumped->experiment) << lumped->messages();
  const Model& a = fixed->experiment->model;
  const Model& b = lumped->experiment->model;
  ASSERT_EQ(a.nbody, 3);  // pivot, upper (with the bracket), lower
  ASSERT_EQ(b.nbody, 3);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(a.body_mass[i], b.body_mass[i], 1e-12) << i;
    EXPECT_LT((a.body_com[i] - b.body_com[i]).norm(), 1e-12) << i;
    EXPECT_LT((a.body_inertia[i] - b.body_inertia[i]).norm(), 1e-12) << i;
    EXPECT_LT((a.body_joint_placement[i].rotation - b.body_joint_placement[i].rotation).norm(), 1e-12) << i;
    EXPECT_LT((a.body_joint_placement[i].translation - b.body_joint_placement[i].translation).norm(), 1e-12) << i;
  }
  ASSERT_EQ(a.ncontact, 1);
  EXPECT_EQ(a.contact_body[0], 1);  // the bracket's contact rides on upper
  EXPECT_LT((a.contact_position[0] - b.contact_position[0]).norm(), 1e-12);

  auto sa = makeSimulation(*fixed->experiment);
  auto sb = makeSimulation(*lumped->experiment);
  for (int k = 0; k < 5000; ++k) {
    ASSERT_TRUE(sa->tick());
    ASSERT_TRUE(sb->tick());
  }
  EXPECT_LT((sa->data().q - sb->data().q).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((sa->data().v - sb->data().v).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_GT(std::abs(sa->data().q[0] - 40 * M_PI / 180), 0.1);  // it did swing
}

TEST(FixedLink, ItsLinkFeaturesReadItsOwnFrame) {
  auto c = compileText(withFixedLink());
  ASSERT_TRUE(c->experiment) << c->messages();
  auto simulation = makeSimulation(*c->experiment);
  for (int k = 0; k < 1000; ++k) ASSERT_TRUE(simulation->tick());
  const auto feature = [&](const std::string& path) {
    const FeatureEntry* e = c->experiment->features.find(path);
    EXPECT_TRUE(e != nullptr && e->ref) << path;
    Eigen::Vector4d out = Eigen::Vector4d::Zero();
    if (e != nullptr && e->ref) simulation->read(*e->ref, out.data());
    return out;
  };
  // The bracket's frame on upper: p and r as in lumpedByHand.
  const Mat3 r = (Eigen::AngleAxisd(kAlpha, Vec3::UnitX()) * Eigen::AngleAxisd(kTheta, Vec3::UnitZ())).toRotationMatrix();
  const Vec3 p = Vec3(kA, 0, 0) + r * Vec3(0, 0, kD);
  const Vec3 origin = feature("arm.links.upper.Link_Position").head<3>();
  const Eigen::Vector4d q = feature("arm.links.upper.Link_Orientation");
  const Mat3 upper = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).toRotationMatrix();
  const Vec3 w = feature("arm.links.upper.Link_AngularVelocity").head<3>();
  const Vec3 v = feature("arm.links.upper.Link_Velocity").head<3>();
  EXPECT_LT((feature("arm.links.bracket.Link_Position").head<3>() - (origin + upper * p)).norm(), 1e-12);
  EXPECT_LT((feature("arm.links.bracket.Link_Velocity").head<3>() - (v + w.cross(upper * p))).norm(), 1e-12);
  EXPECT_LT((feature("arm.links.bracket.Link_AngularVelocity").head<3>() - w).norm(), 1e-12);
  const Eigen::Vector4d qb = feature("arm.links.bracket.Link_Orientation");
  const Mat3 bracket = Eigen::Quaterniond(qb[0], qb[1], qb[2], qb[3]).toRotationMatrix();
  EXPECT_LT((bracket - upper * r).norm(), 1e-12);
  EXPECT_GT(w.norm(), 0.1);  // moving, so the velocity check means something
}

TEST(FixedLink, ItsJointFeaturesAreErrors) {
  std::string text = withFixedLink();
  text.replace(text.find("EXPERIMENT swing {") + 18, 0,
               " LOG l { file = \"x.csv\"; record = arm.links.bracket.Joint_Angle; } ");
  CompileOptions o;
  o.output_dir = freshDir("fixed_joint_log");
  auto c = compileText(text, o);
  EXPECT_FALSE(c->experiment);
  EXPECT_TRUE(c->hasMessage("'arm.links.bracket.Joint_Angle' has no value during the run: the joint of LINK "
                            "'arm.links.bracket' is fixed (the link is merged into LINK 'arm.links.upper')"))
      << c->messages();
}

TEST(FixedLink, AContactSensorOnItReadsItsContact) {
  std::string text = withFixedLink();
  text.replace(text.find(kTail), kTail.size(), R"(
  }
  SENSOR touch { class = "FootContactSensor"; link = links.bracket; }
}
EXPERIMENT swing { duration = 0.5 s; }
)");
  auto c = compileText(text);
  ASSERT_TRUE(c->experiment) << c->messages();
  ASSERT_EQ(c->experiment->spec.sensors.size(), 1u);
  EXPECT_EQ(c->experiment->spec.sensors[0].object, c->experiment->ids.contacts.at("arm.links.bracket.knob"));
}

TEST(FixedLink, SensorsAndActuatorsOnItAreErrors) {
  std::string text = withFixedLink();
  text.replace(text.find(kTail), kTail.size(), R"(
  }
  ACTUATOR motor { class = "TorqueMotor"; joint = links.bracket; }
  SENSOR enc { class = "JointEncoder"; link = links.bracket; }
}
EXPERIMENT swing { duration = 0.5 s; }
)");
  auto c = compileText(text);
  EXPECT_FALSE(c->experiment);
  EXPECT_TRUE(c->hasMessage("whose joint is fixed: there is nothing to drive")) << c->messages();
  EXPECT_TRUE(c->hasMessage("whose joint is fixed: the link is merged into LINK 'arm.links.upper' and has no joint or body of "
                            "its own")) << c->messages();
}

}  // namespace
}  // namespace chitin::model::test
