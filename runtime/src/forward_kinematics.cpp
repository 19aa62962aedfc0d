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

namespace {

// x cross (s e_k) for a 3-vector x, k in 0..2.
template <typename Scalar, typename In, typename Out>
inline void crossUnit(const In& x, int k, Scalar s, Out&& out) {
  switch (k) {
    case 0: out[0] = Scalar(0); out[1] = s * x[2]; out[2] = -s * x[1]; break;
    case 1: out[0] = -s * x[2]; out[1] = Scalar(0); out[2] = s * x[0]; break;
    default: out[0] = s * x[1]; out[1] = -s * x[0]; out[2] = Scalar(0); break;
  }
}

// World pose of a body from its parent's world pose: parent * pose (in place).
template <typename Scalar>
inline void composeWorld(const TransformTpl<Scalar>& parent, const TransformTpl<Scalar>& pose,
                         TransformTpl<Scalar>& out) {
  out.rotation.noalias() = parent.rotation * pose.rotation;
  out.translation = parent.translation;
  out.translation.noalias() += parent.rotation * pose.translation;
}

}  // namespace

template <typename Scalar>
void forwardKinematics(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                       const typename ModelTpl<Scalar>::ConstVectorRef& q,
                       const typename ModelTpl<Scalar>::ConstVectorRef& v) {
  using Vec6 = Vec6Tpl<Scalar>;
  for (int i = 0; i < model.nbody; ++i) {
    const int parent = model.body_parent[i];
    auto& pose = data.body_pose_parent[i];
    const int dof = model.body_v_address[i];
    const JointType joint = model.body_joint[i];
    if (joint == JointType::Revolute) {
      // Same as jointPoseInParent, written in place: placement * RotZ(q).
      using std::cos;
      using std::sin;
      const auto& placement = model.body_joint_placement[i];
      const Scalar qi = q[model.body_q_address[i]];
      const Scalar c = cos(qi), s = sin(qi);
      const auto& r = placement.rotation;
      pose.rotation.col(0) = c * r.col(0) + s * r.col(1);
      pose.rotation.col(1) = -s * r.col(0) + c * r.col(1);
      pose.rotation.col(2) = r.col(2);
      pose.translation = placement.translation;
    } else {
      pose = jointPoseInParent(model, i, q);
    }
    if (parent < 0)
      data.body_pose_world[i] = pose;
    else
      composeWorld(data.body_pose_world[parent], pose, data.body_pose_world[i]);
    Vec6& vel = data.body_velocity[i];
    Vec6& bias = data.body_bias_acceleration[i];
    switch (joint) {
      case JointType::Free:
        // Body-frame velocity: S = identity and v x v = 0.
        vel = v.template segment<6>(dof);
        bias.setZero();
        break;
      case JointType::Fixed:
        vel.setZero();
        bias.setZero();
        break;
      default: {
        // v_i = X v_parent + qd e_axis;  c_i = v_i x (qd e_axis).
        const int axis = model.dof_axis[dof];
        const Scalar qd = v[dof];
        const Vec6& vp = data.body_velocity[parent];
        const auto rt = pose.rotation.transpose();
        vel.template head<3>().noalias() = rt * vp.template head<3>();
        vel.template tail<3>().noalias() = rt * (vp.template tail<3>() - pose.translation.cross(vp.template head<3>()));
        vel[axis] += qd;
        if (axis < 3) {
          crossUnit(vel.template head<3>(), axis, qd, bias.template head<3>());
          crossUnit(vel.template tail<3>(), axis, qd, bias.template tail<3>());
        } else {
          bias.template head<3>().setZero();
          crossUnit(vel.template head<3>(), axis - 3, qd, bias.template tail<3>());
        }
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
