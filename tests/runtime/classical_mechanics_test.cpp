// Textbook mechanics against analytic results: pendulum period, the two-link
// planar arm's closed-form M, C, G, energy conservation of a double pendulum
// under RK4, and torque-free rigid-body motion.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "chitin/crba.h"
#include "chitin/energy.h"
#include "chitin/forward_kinematics.h"
#include "chitin/model_builder.h"
#include "chitin/rnea.h"
#include "chitin/step.h"

namespace chitin {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kG = 9.81;

// Planar chain in the base x-y plane, joints about z; gravity along +x so that
// q = 0 hangs straight down.
Model planarChain(const std::vector<double>& lengths, const std::vector<double>& masses,
                  const std::vector<double>& com_offsets, const std::vector<double>& inertia_zz,
                  const Vec3& gravity, Integrator integrator) {
  ModelBuilder builder;
  builder.setGravity(gravity);
  builder.options().integrator = integrator;
  builder.options().timestep = 1e-3;
  RobotSpec robot;
  robot.name = "chain";
  robot.base = BaseType::Fixed;
  int parent = builder.addRobot(robot);
  double previous_length = 0;
  for (std::size_t i = 0; i < lengths.size(); ++i) {
    LinkSpec link;
    link.name = "link" + std::to_string(i);
    link.parent = parent;
    link.dh.a_prev = previous_length;
    link.inertial.mass = masses[i];
    link.inertial.com = Vec3(com_offsets[i], 0, 0);
    link.inertial.inertia = Vec3(1e-9, inertia_zz[i], inertia_zz[i]).asDiagonal();  // thin rod along x
    parent = builder.addLink(link);
    previous_length = lengths[i];
  }
  return builder.build();
}

TEST(Pendulum, SmallAnglePeriodMatchesAnalytic) {
  const double length = 0.8, mass = 0.3, izz = 1e-4;
  const Model model = planarChain({length}, {mass}, {length}, {izz}, Vec3(kG, 0, 0), Integrator::RungeKutta4);
  Data data(model);
  data.q[0] = 0.01;
  // Physical pendulum: T = 2 pi sqrt(I_pivot / (m g L)).
  const double expected = 2 * kPi * std::sqrt((izz + mass * length * length) / (mass * kG * length));
  // Times of upward zero crossings, linearly interpolated.
  std::vector<double> crossings;
  double previous = data.q[0];
  while (data.time < 6 * expected) {
    ASSERT_TRUE(step(model, data));
    if (previous < 0 && data.q[0] >= 0)
      crossings.push_back(data.time - model.opt.timestep * data.q[0] / (data.q[0] - previous));
    previous = data.q[0];
  }
  ASSERT_GE(crossings.size(), 5u);
  const double period = (crossings.back() - crossings.front()) / (crossings.size() - 1);
  // Finite amplitude lengthens T by about theta^2 / 16 = 6e-6.
  EXPECT_NEAR(period / expected, 1.0, 5e-5);
}

TEST(TwoLinkArm, MatchesClosedFormMassCoriolisGravity) {
  const double l1 = 0.7, lc1 = 0.3, lc2 = 0.25, m1 = 1.3, m2 = 0.8, i1 = 0.05, i2 = 0.02;
  // Gravity along -y: the arm's "up" is +y; q measured from the x axis.
  const Model model =
      planarChain({l1, 0.6}, {m1, m2}, {lc1, lc2}, {i1, i2}, Vec3(0, -kG, 0), Integrator::RungeKutta4);
  Data data(model);
  const double q1 = 0.4, q2 = -1.1, qd1 = 0.9, qd2 = -1.7;
  VecX q(2), qd(2);
  q << q1, q2;
  qd << qd1, qd2;
  const double c1 = std::cos(q1), c2 = std::cos(q2), s2 = std::sin(q2), c12 = std::cos(q1 + q2);
  Eigen::Matrix2d mass;
  mass(0, 0) = m1 * lc1 * lc1 + m2 * (l1 * l1 + lc2 * lc2 + 2 * l1 * lc2 * c2) + i1 + i2;
  mass(0, 1) = mass(1, 0) = m2 * (lc2 * lc2 + l1 * lc2 * c2) + i2;
  mass(1, 1) = m2 * lc2 * lc2 + i2;
  const double h = -m2 * l1 * lc2 * s2;
  const Eigen::Vector2d coriolis(h * (2 * qd1 * qd2 + qd2 * qd2), -h * qd1 * qd1);
  const Eigen::Vector2d gravity((m1 * lc1 + m2 * l1) * kG * c1 + m2 * lc2 * kG * c12, m2 * lc2 * kG * c12);

  EXPECT_LT((crba(model, data, q) - mass).cwiseAbs().maxCoeff(), 1e-12);
  const VecX zero = VecX::Zero(2);
  const VecX g = rnea(model, data, q, zero, zero);
  EXPECT_LT((g - gravity).cwiseAbs().maxCoeff(), 1e-12);
  const VecX cg = rnea(model, data, q, qd, zero);
  EXPECT_LT((cg - g - coriolis).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(DoublePendulum, Rk4EnergyDriftBelow1e7Over10s) {
  const Model model = planarChain({1.0, 1.0}, {1.0, 1.0}, {0.5, 0.5}, {1.0 / 12, 1.0 / 12}, Vec3(kG, 0, 0),
                                  Integrator::RungeKutta4);
  Data data(model);
  data.q << kPi / 2, kPi / 2;
  auto energy = [&] {
    forwardKinematics(model, data, data.q, data.v);
    return kineticEnergy(model, data) + potentialEnergy(model, data);
  };
  const double initial = energy();
  ASSERT_GT(std::abs(initial), 1.0);
  double worst = 0, travelled = 0;
  for (int i = 0; i < 10000; ++i) {
    const double before = data.q[1];
    ASSERT_TRUE(step(model, data));
    travelled += std::abs(data.q[1] - before);
    worst = std::max(worst, std::abs(energy() - initial) / std::abs(initial));
  }
  EXPECT_NEAR(data.time, 10.0, 1e-9);
  EXPECT_GT(travelled, 10.0);  // it really swung (chaotically)
  EXPECT_LT(worst, 1e-7);
  std::printf("double pendulum RK4 1 ms, 10 s: max relative energy drift %.3g\n", worst);
}

Model freeBody(Integrator integrator) {
  ModelBuilder builder;
  builder.setGravity(Vec3::Zero());
  builder.options().integrator = integrator;
  builder.options().timestep = 1e-3;
  RobotSpec robot;
  robot.name = "tumbler";
  robot.placement = Transform(Eigen::AngleAxisd(0.3, Vec3(1, 1, 0).normalized()).toRotationMatrix(), Vec3(1, 2, 3));
  robot.inertial.mass = 2.0;
  robot.inertial.com = Vec3(0.1, -0.2, 0.05);  // origin off the com couples rotation and translation
  const Mat3 r = Eigen::AngleAxisd(0.7, Vec3(0.2, -1, 0.4).normalized()).toRotationMatrix();
  robot.inertial.inertia = r * Vec3(0.1, 0.2, 0.25).asDiagonal() * r.transpose();
  builder.addRobot(robot);
  return builder.build();
}

class TorqueFreeBody : public ::testing::TestWithParam<Integrator> {};

TEST_P(TorqueFreeBody, ConservesMomentumEnergyAndUnitQuaternion) {
  const Model model = freeBody(GetParam());
  Data data(model);
  data.v << 1.0, 0.5, -2.0, 0.3, -0.2, 0.1;  // intermediate-axis tumbling
  forwardKinematics(model, data, data.q, data.v);
  const Vec6 momentum0 = spatialMomentum(model, data);
  const double energy0 = kineticEnergy(model, data);
  const Vec3 com0 = pointPosition(model, data, 0, model.body_com[0]);
  const Vec3 com_velocity = momentum0.tail<3>() / model.body_mass[0];
  double worst_norm = 0;
  for (int i = 0; i < 3000; ++i) {
    ASSERT_TRUE(step(model, data));
    worst_norm = std::max(worst_norm, std::abs(data.q.segment<4>(3).norm() - 1));
  }
  forwardKinematics(model, data, data.q, data.v);
  const Vec6 momentum = spatialMomentum(model, data);
  const double tolerance = GetParam() == Integrator::SemiImplicitEuler ? 2e-2 : 1e-7;
  EXPECT_LT((momentum - momentum0).norm() / momentum0.norm(), tolerance);
  EXPECT_LT(std::abs(kineticEnergy(model, data) - energy0) / energy0, tolerance);
  // The centre of mass drifts in a straight line at constant speed (independent of the dynamics).
  EXPECT_LT((pointPosition(model, data, 0, model.body_com[0]) - (com0 + data.time * com_velocity)).norm(),
            tolerance);
  EXPECT_LT(worst_norm, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Integrators, TorqueFreeBody,
                         ::testing::Values(Integrator::SemiImplicitEuler, Integrator::RungeKutta4,
                                           Integrator::DormandPrince54));

}  // namespace
}  // namespace chitin
