#include "chitin/rnea.h"

#include "chitin/forward_kinematics.h"

namespace chitin {

template <typename Scalar>
const VecXTpl<Scalar>& rnea(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                            const typename ModelTpl<Scalar>::ConstVectorRef& q,
                            const typename ModelTpl<Scalar>::ConstVectorRef& v,
                            const typename ModelTpl<Scalar>::ConstVectorRef& qacc,
                            const std::vector<Vec6Tpl<Scalar>>* body_force) {
  using Vec6 = Vec6Tpl<Scalar>;
  forwardKinematics(model, data, q, v);
  // Gravity enters as a fictitious upward acceleration of the world.
  Vec6 world_acceleration;
  world_acceleration << Scalar(0), Scalar(0), Scalar(0), -model.gravity;

  for (int i = 0; i < model.nbody; ++i) {
    const int parent = model.body_parent[i];
    const auto& pose = data.body_pose_parent[i];
    const Vec6 parent_acceleration =
        pose.invActMotion(parent < 0 ? world_acceleration : data.body_acceleration[parent]);
    const int dof = model.body_v_address[i];
    Vec6& a = data.body_acceleration[i];
    switch (model.body_joint[i]) {
      case JointType::Free:
        a = parent_acceleration + qacc.template segment<6>(dof);
        break;
      case JointType::Fixed:
        a = parent_acceleration;
        break;
      default:
        a = parent_acceleration + data.body_bias_acceleration[i];
        a[model.dof_axis[dof]] += qacc[dof];
    }
    const auto& inertia = model.body_spatial_inertia[i];
    const Vec6& vel = data.body_velocity[i];
    data.joint_wrench[i] = inertia * a + crossForce<Scalar>(vel, inertia * vel);
    if (body_force) data.joint_wrench[i] -= (*body_force)[i];
  }

  for (int i = model.nbody - 1; i >= 0; --i) {
    const int dof = model.body_v_address[i];
    const Vec6& f = data.joint_wrench[i];
    if (model.body_joint[i] == JointType::Free) {
      data.rnea_force.template segment<6>(dof) = f;
    } else if (dof >= 0) {
      data.rnea_force[dof] = f[model.dof_axis[dof]] + model.dof_armature[dof] * qacc[dof];
    }
    const int parent = model.body_parent[i];
    if (parent >= 0) data.joint_wrench[parent] += data.body_pose_parent[i].actForce(f);
  }
  return data.rnea_force;
}

template const VecX& rnea(const Model&, Data&, const Model::ConstVectorRef&, const Model::ConstVectorRef&,
                          const Model::ConstVectorRef&, const std::vector<Vec6>*);

}  // namespace chitin
