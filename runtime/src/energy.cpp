#include "chitin/energy.h"

namespace chitin {
namespace {

template <typename Scalar>
bool selected(const ModelTpl<Scalar>& model, int body, int robot) {
  return robot == kAllRobots || model.body_robot[body] == robot;
}

}  // namespace

template <typename Scalar>
Scalar kineticEnergy(const ModelTpl<Scalar>& model, const DataTpl<Scalar>& data, int robot) {
  Scalar energy(0);
  for (int i = 0; i < model.nbody; ++i)
    if (selected(model, i, robot))
      energy += Scalar(0.5) * data.body_velocity[i].dot(model.body_spatial_inertia[i] * data.body_velocity[i]);
  return energy;
}

template <typename Scalar>
Scalar potentialEnergy(const ModelTpl<Scalar>& model, const DataTpl<Scalar>& data, int robot) {
  Scalar energy(0);
  for (int i = 0; i < model.nbody; ++i)
    if (selected(model, i, robot))
      energy -= model.body_mass[i] * model.gravity.dot(data.body_pose_world[i].actPoint(model.body_com[i]));
  return energy;
}

template <typename Scalar>
Vec6Tpl<Scalar> spatialMomentum(const ModelTpl<Scalar>& model, const DataTpl<Scalar>& data, int robot) {
  Vec6Tpl<Scalar> momentum = Vec6Tpl<Scalar>::Zero();
  for (int i = 0; i < model.nbody; ++i)
    if (selected(model, i, robot))
      momentum += data.body_pose_world[i].actForce(model.body_spatial_inertia[i] * data.body_velocity[i]);
  return momentum;
}

template <typename Scalar>
Scalar totalMass(const ModelTpl<Scalar>& model, int robot) {
  Scalar mass(0);
  for (int i = 0; i < model.nbody; ++i)
    if (selected(model, i, robot)) mass += model.body_mass[i];
  return mass;
}

template <typename Scalar>
Vec3Tpl<Scalar> centerOfMass(const ModelTpl<Scalar>& model, const DataTpl<Scalar>& data, int robot) {
  Vec3Tpl<Scalar> weighted = Vec3Tpl<Scalar>::Zero();
  Scalar mass(0);
  for (int i = 0; i < model.nbody; ++i) {
    if (!selected(model, i, robot)) continue;
    weighted += model.body_mass[i] * data.body_pose_world[i].actPoint(model.body_com[i]);
    mass += model.body_mass[i];
  }
  return mass > Scalar(0) ? Vec3Tpl<Scalar>(weighted / mass) : Vec3Tpl<Scalar>::Zero();
}

template <typename Scalar>
Vec3Tpl<Scalar> centroidalAngularMomentum(const ModelTpl<Scalar>& model, const DataTpl<Scalar>& data, int robot) {
  const Vec6Tpl<Scalar> h = spatialMomentum(model, data, robot);
  const Vec3Tpl<Scalar> c = centerOfMass(model, data, robot);
  return h.template head<3>() - c.cross(h.template tail<3>());
}

template double kineticEnergy(const Model&, const Data&, int);
template double potentialEnergy(const Model&, const Data&, int);
template Vec6 spatialMomentum(const Model&, const Data&, int);
template double totalMass(const Model&, int);
template Vec3 centerOfMass(const Model&, const Data&, int);
template Vec3 centroidalAngularMomentum(const Model&, const Data&, int);

}  // namespace chitin
