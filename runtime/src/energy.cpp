#include "chitin/energy.h"

namespace chitin {

template <typename Scalar>
Scalar kineticEnergy(const ModelTpl<Scalar>& model, const DataTpl<Scalar>& data) {
  Scalar energy(0);
  for (int i = 0; i < model.nbody; ++i)
    energy += Scalar(0.5) * data.body_velocity[i].dot(model.body_spatial_inertia[i] * data.body_velocity[i]);
  return energy;
}

template <typename Scalar>
Scalar potentialEnergy(const ModelTpl<Scalar>& model, const DataTpl<Scalar>& data) {
  Scalar energy(0);
  for (int i = 0; i < model.nbody; ++i)
    energy -= model.body_mass[i] * model.gravity.dot(data.body_pose_world[i].actPoint(model.body_com[i]));
  return energy;
}

template <typename Scalar>
Vec6Tpl<Scalar> spatialMomentum(const ModelTpl<Scalar>& model, const DataTpl<Scalar>& data) {
  Vec6Tpl<Scalar> momentum = Vec6Tpl<Scalar>::Zero();
  for (int i = 0; i < model.nbody; ++i)
    momentum += data.body_pose_world[i].actForce(model.body_spatial_inertia[i] * data.body_velocity[i]);
  return momentum;
}

template double kineticEnergy(const Model&, const Data&);
template double potentialEnergy(const Model&, const Data&);
template Vec6 spatialMomentum(const Model&, const Data&);

}  // namespace chitin
