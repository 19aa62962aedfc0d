// Modified-DH forward kinematics against independently computed values: the
// PUMA 560 in Craig's convention (closed-form T_06 from Craig's textbook,
// eq. 3.14), and plain 4x4 homogeneous matrix products written out here.
#include <cmath>

#include <gtest/gtest.h>

#include "chitin/forward_kinematics.h"
#include "chitin/model_builder.h"

namespace chitin {
namespace {

constexpr double kPi = 3.14159265358979323846;

// PUMA 560 (Craig): a2 = 431.8 mm, a3 = 20.32 mm, d3 = 124.46 mm, d4 = 431.8 mm.
constexpr double a2 = 0.4318, a3 = 0.02032, d3 = 0.12446, d4 = 0.4318;

Model puma(const Transform& base_placement = Transform()) {
  ModelBuilder builder;
  RobotSpec robot;
  robot.name = "puma";
  robot.base = BaseType::Fixed;
  robot.placement = base_placement;
  int parent = builder.addRobot(robot);
  const DhParameters table[6] = {{0, 0, 0, 0},          {-kPi / 2, 0, 0, 0}, {0, a2, d3, 0},
                                 {-kPi / 2, a3, d4, 0}, {kPi / 2, 0, 0, 0},  {-kPi / 2, 0, 0, 0}};
  for (int i = 0; i < 6; ++i) {
    LinkSpec link;
    link.name = "link" + std::to_string(i + 1);
    link.parent = parent;
    link.dh = table[i];
    parent = builder.addLink(link);
  }
  return builder.build();
}

// Craig, Introduction to Robotics, eq. 3.14: T_06 of the PUMA 560.
Eigen::Matrix4d pumaClosedForm(const double* t) {
  const double c1 = std::cos(t[0]), s1 = std::sin(t[0]), c2 = std::cos(t[1]), s2 = std::sin(t[1]);
  const double c4 = std::cos(t[3]), s4 = std::sin(t[3]), c5 = std::cos(t[4]), s5 = std::sin(t[4]);
  const double c6 = std::cos(t[5]), s6 = std::sin(t[5]);
  const double c23 = std::cos(t[1] + t[2]), s23 = std::sin(t[1] + t[2]);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m(0, 0) = c1 * (c23 * (c4 * c5 * c6 - s4 * s6) - s23 * s5 * c6) + s1 * (s4 * c5 * c6 + c4 * s6);
  m(1, 0) = s1 * (c23 * (c4 * c5 * c6 - s4 * s6) - s23 * s5 * c6) - c1 * (s4 * c5 * c6 + c4 * s6);
  m(2, 0) = -s23 * (c4 * c5 * c6 - s4 * s6) - c23 * s5 * c6;
  m(0, 1) = c1 * (c23 * (-c4 * c5 * s6 - s4 * c6) + s23 * s5 * s6) + s1 * (c4 * c6 - s4 * c5 * s6);
  m(1, 1) = s1 * (c23 * (-c4 * c5 * s6 - s4 * c6) + s23 * s5 * s6) - c1 * (c4 * c6 - s4 * c5 * s6);
  m(2, 1) = -s23 * (-c4 * c5 * s6 - s4 * c6) + c23 * s5 * s6;
  m(0, 2) = -c1 * (c23 * c4 * s5 + s23 * c5) - s1 * s4 * s5;
  m(1, 2) = -s1 * (c23 * c4 * s5 + s23 * c5) + c1 * s4 * s5;
  m(2, 2) = s23 * c4 * s5 - c23 * c5;
  m(0, 3) = c1 * (a2 * c2 + a3 * c23 - d4 * s23) - d3 * s1;
  m(1, 3) = s1 * (a2 * c2 + a3 * c23 - d4 * s23) + d3 * c1;
  m(2, 3) = -a3 * s23 - a2 * s2 - d4 * c23;
  return m;
}

Eigen::Matrix4d homogeneous(const Transform& t) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = t.rotation;
  m.topRightCorner<3, 1>() = t.translation;
  return m;
}

TEST(Puma560, ForwardKinematicsMatchesCraigClosedForm) {
  const Model model = puma();
  Data data(model);
  const double configurations[4][6] = {{0, 0, 0, 0, 0, 0},
                                       {0.3, -0.7, 1.1, 0.4, -0.9, 2.0},
                                       {-2.5, 1.3, -0.4, 3.0, 1.2, -1.7},
                                       {kPi / 2, -kPi / 2, kPi / 4, -kPi / 3, kPi / 6, kPi}};
  for (const auto& config : configurations) {
    VecX q = Eigen::Map<const VecX>(config, 6);
    forwardKinematics(model, data, q);
    const Eigen::Matrix4d expected = pumaClosedForm(config);
    EXPECT_LT((homogeneous(data.body_pose_world[6]) - expected).cwiseAbs().maxCoeff(), 1e-12);
  }
  // Spot value at q = 0: the wrist is at (a2 + a3, d3, -d4).
  VecX q = VecX::Zero(6);
  forwardKinematics(model, data, q);
  EXPECT_NEAR(data.body_pose_world[6].translation.x(), 0.45212, 1e-12);
  EXPECT_NEAR(data.body_pose_world[6].translation.y(), 0.12446, 1e-12);
  EXPECT_NEAR(data.body_pose_world[6].translation.z(), -0.4318, 1e-12);
}

// One modified-DH link transform as an explicit 4x4 matrix (Craig eq. 3.6).
Eigen::Matrix4d craigLink(double alpha, double a, double d, double theta) {
  const double ca = std::cos(alpha), sa = std::sin(alpha), ct = std::cos(theta), st = std::sin(theta);
  Eigen::Matrix4d m;
  m << ct, -st, 0, a,  //
      st * ca, ct * ca, -sa, -sa * d,  //
      st * sa, ct * sa, ca, ca * d,  //
      0, 0, 0, 1;
  return m;
}

TEST(ModifiedDh, PrismaticJointsMountsAndBasePlacementMatchMatrixProducts) {
  // Base placed in the world, a mount before the first link, one prismatic joint.
  const Transform base(Eigen::AngleAxisd(0.4, Vec3(1, 2, 3).normalized()).toRotationMatrix(), Vec3(0.5, -1, 2));
  const Transform mount(Eigen::AngleAxisd(-0.8, Vec3(0, 1, 1).normalized()).toRotationMatrix(), Vec3(0.1, 0.2, 0.3));
  ModelBuilder builder;
  RobotSpec robot;
  robot.name = "arm";
  robot.base = BaseType::Fixed;
  robot.placement = base;
  const int b = builder.addRobot(robot);
  LinkSpec l1;
  l1.name = "slide";
  l1.parent = b;
  l1.joint = JointType::Prismatic;
  l1.dh = DhParameters{0.3, 0.2, 0.15, 0.7};
  l1.mount = mount;
  const int i1 = builder.addLink(l1);
  LinkSpec l2;
  l2.name = "turn";
  l2.parent = i1;
  l2.dh = DhParameters{-1.1, 0.4, -0.05, 0.25};
  builder.addLink(l2);
  const Model model = builder.build();
  Data data(model);
  VecX q(2);
  q << 0.33, -1.4;
  forwardKinematics(model, data, q);
  const Eigen::Matrix4d expected = homogeneous(base) * homogeneous(mount) * craigLink(0.3, 0.2, 0.15 + 0.33, 0.7) *
                                   craigLink(-1.1, 0.4, -0.05, 0.25 - 1.4);
  EXPECT_LT((homogeneous(data.body_pose_world[2]) - expected).cwiseAbs().maxCoeff(), 1e-12);
}

}  // namespace
}  // namespace chitin
