#include "chitin/forward_kinematics.h"

#include "chitin/joint.h"

namespace chitin {

template <typename Scalar>
void forwardKinematics(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                       const typename ModelTpl<Scalar>::ConstVectorRef& q) {
  for (int i = 0; i < model.nbody; ++i) {
    data.body_pose_parent[i] = jointPoseInParent(model, i, q);
    const int parent = model.body_parent[i];
    data.body_pose_world[i] =
        parent < 0 ? data.body_pose_parent[i] : data.body_pose_world[parent] * data.body_pose_parent[i];
  }
}

template <typename Scalar>
void forwardKinematics(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                       const typename ModelTpl<Scalar>::ConstVectorRef& q,
                       const typename ModelTpl<Scalar>::ConstVectorRef& v) {
  using Vec6 = Vec6Tpl<Scalar>;
  for (int i = 0; i < model.nbody; ++i) {
    data.body_pose_parent[i] = jointPoseInParent(model, i, q);
    const int parent = model.body_parent[i];
    const auto& pose = data.body_pose_parent[i];
    data.body_pose_world[i] = parent < 0 ? pose : data.body_pose_world[parent] * pose;
    const int dof = model.body_v_address[i];
    switch (model.body_joint[i]) {
      case JointType::Free:
        // Body-frame velocity: S = identity and v x v = 0.
        data.body_velocity[i] = v.template segment<6>(dof);
        data.body_bias_acceleration[i].setZero();
        break;
      case JointType::Fixed:
        data.body_velocity[i].setZero();
        data.body_bias_acceleration[i].setZero();
        break;
      default: {
        const int axis = model.dof_axis[dof];
        Vec6 joint_velocity = Vec6::Zero();
        joint_velocity[axis] = v[dof];
        data.body_velocity[i] = pose.invActMotion(data.body_velocity[parent]) + joint_velocity;
        data.body_bias_acceleration[i] = crossMotion<Scalar>(data.body_velocity[i], joint_velocity);
      }
    }
  }
}

template <typename Scalar>
Vec3Tpl<Scalar> pointPosition(const ModelTpl<Scalar>&, const DataTpl<Scalar>& data, int body,
                              const Vec3Tpl<Scalar>& local_point) {
  return data.body_pose_world[body].actPoint(local_point);
}

template <typename Scalar>
Vec3Tpl<Scalar> pointVelocity(const ModelTpl<Scalar>&, const DataTpl<Scalar>& data, int body,
                              const Vec3Tpl<Scalar>& local_point) {
  const auto& vel = data.body_velocity[body];
  const Vec3Tpl<Scalar> local_velocity = vel.template tail<3>() + vel.template head<3>().cross(local_point);
  return data.body_pose_world[body].rotation * local_velocity;
}

template void forwardKinematics(const Model&, Data&, const Model::ConstVectorRef&);
template void forwardKinematics(const Model&, Data&, const Model::ConstVectorRef&, const Model::ConstVectorRef&);
template Vec3 pointPosition(const Model&, const Data&, int, const Vec3&);
template Vec3 pointVelocity(const Model&, const Data&, int, const Vec3&);

}  // namespace chitin
