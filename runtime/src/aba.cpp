#include "chitin/aba.h"

#include <Eigen/Cholesky>

#include "chitin/forward_kinematics.h"

namespace chitin {

template <typename Scalar>
const VecXTpl<Scalar>& abaAfterKinematics(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                                          const typename ModelTpl<Scalar>::ConstVectorRef& tau,
                                          const std::vector<Vec6Tpl<Scalar>>* body_force) {
  using Vec6 = Vec6Tpl<Scalar>;
  using Mat6 = Mat6Tpl<Scalar>;

  // Pass 2 (leaves to root): articulated inertias and bias forces.
  for (int i = 0; i < model.nbody; ++i) {
    const Mat6& inertia = model.body_spatial_inertia[i];
    const Vec6& vel = data.body_velocity[i];
    data.body_articulated_inertia[i] = inertia;
    data.body_articulated_bias[i] = crossForce<Scalar>(vel, inertia * vel);
    if (body_force) data.body_articulated_bias[i] -= (*body_force)[i];
  }
  for (int i = model.nbody - 1; i >= 0; --i) {
    const int parent = model.body_parent[i];
    if (parent < 0) continue;  // bases hang from the world: nothing to hand on
    const int dof = model.body_v_address[i];
    const int axis = model.dof_axis[dof];
    Mat6& inertia = data.body_articulated_inertia[i];
    const Vec6& bias = data.body_articulated_bias[i];
    const Vec6 u_vec = inertia.col(axis);  // U = IA S with S = e_axis
    const Scalar d = u_vec[axis] + model.dof_armature[dof];
    const Scalar u = tau[dof] - bias[axis];
    data.body_dof_U[i] = u_vec;
    data.body_dof_D[i] = d;
    data.body_dof_u[i] = u;
    // What the parent sees through the joint (the joint absorbs motion along S):
    // Ia = IA - U U^T / D (in place: IA is not needed afterwards, and stays symmetric),
    // pa = pA + Ia c + U u / D.
    const Vec6 u_scaled = u_vec / d;
    inertia.noalias() -= u_scaled * u_vec.transpose();
    Vec6 bias_through = bias + u_vec * (u / d);
    // c = v x (qd e_axis) has no component along e_axis nor along its angular/linear partner
    // (and no angular part for a prismatic joint): skip those columns of Ia.
    const Vec6& c = data.body_bias_acceleration[i];
    switch (axis) {
      case 2:  // revolute
        bias_through.noalias() += inertia.col(0) * c[0] + inertia.col(1) * c[1];
        bias_through.noalias() += inertia.col(3) * c[3] + inertia.col(4) * c[4];
        break;
      case 5:  // prismatic
        bias_through.noalias() += inertia.col(3) * c[3] + inertia.col(4) * c[4];
        break;
      default:
        bias_through.noalias() += inertia * c;
    }
    const auto& pose = data.body_pose_parent[i];
    pose.addInertiaToParent(inertia, data.body_articulated_inertia[parent]);
    data.body_articulated_bias[parent] += pose.actForce(bias_through);
  }

  // Pass 3 (root to leaves): accelerations.
  Vec6 world_acceleration;
  world_acceleration << Scalar(0), Scalar(0), Scalar(0), -model.gravity;
  for (int i = 0; i < model.nbody; ++i) {
    const int parent = model.body_parent[i];
    const auto& pose = data.body_pose_parent[i];
    const int dof = model.body_v_address[i];
    Vec6& a = data.body_acceleration[i];
    if (parent < 0) {
      const Vec6 gravity_acceleration = pose.invActMotion(world_acceleration);
      if (model.body_joint[i] == JointType::Free) {
        // S = identity: the base's articulated inertia is solved directly.
        const Vec6 rhs = tau.template segment<6>(dof) - data.body_articulated_bias[i];
        a = data.body_articulated_inertia[i].llt().solve(rhs);
        data.qacc.template segment<6>(dof) = a - gravity_acceleration;
      } else {
        a = gravity_acceleration;
      }
      continue;
    }
    const int axis = model.dof_axis[dof];
    a = pose.invActMotion(data.body_acceleration[parent]) + data.body_bias_acceleration[i];
    const Scalar qdd = (data.body_dof_u[i] - data.body_dof_U[i].dot(a)) / data.body_dof_D[i];
    data.qacc[dof] = qdd;
    a[axis] += qdd;
  }
  return data.qacc;
}

template <typename Scalar>
const VecXTpl<Scalar>& aba(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                           const typename ModelTpl<Scalar>::ConstVectorRef& q,
                           const typename ModelTpl<Scalar>::ConstVectorRef& v,
                           const typename ModelTpl<Scalar>::ConstVectorRef& tau,
                           const std::vector<Vec6Tpl<Scalar>>* body_force) {
  forwardKinematics(model, data, q, v);
  return abaAfterKinematics(model, data, tau, body_force);
}

template const VecX& aba(const Model&, Data&, const Model::ConstVectorRef&, const Model::ConstVectorRef&,
                         const Model::ConstVectorRef&, const std::vector<Vec6>*);
template const VecX& abaAfterKinematics(const Model&, Data&, const Model::ConstVectorRef&,
                                        const std::vector<Vec6>*);

}  // namespace chitin
