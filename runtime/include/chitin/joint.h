// Joint motion models shared by the algorithms: the pose of a body in its
// parent's frame as a function of q. Every dof's motion subspace is a unit
// vector e_k in body coordinates (Model::dof_axis), which the algorithms
// exploit instead of multiplying by S.
#pragma once

#include "chitin/model.h"

namespace chitin {

/// Pose of `body` in its parent frame (or in the world for a base).
///   q: configuration (nq); a free base's quaternion is normalised here.
template <typename Scalar, typename QVector>
inline TransformTpl<Scalar> jointPoseInParent(const ModelTpl<Scalar>& model, int body, const QVector& q) {
  const TransformTpl<Scalar>& placement = model.body_joint_placement[body];
  const int a = model.body_q_address[body];
  switch (model.body_joint[body]) {
    case JointType::Free:
      return TransformTpl<Scalar>(quaternionToRotation<Scalar>(q.template segment<4>(a + 3)), q.template segment<3>(a));
    case JointType::Fixed:
      return placement;
    case JointType::Revolute: {
      using std::cos;
      using std::sin;
      const Scalar c = cos(q[a]), s = sin(q[a]);
      TransformTpl<Scalar> out;
      const auto& r = placement.rotation;
      // R * RotZ(q): mixes the first two columns only.
      out.rotation.col(0) = c * r.col(0) + s * r.col(1);
      out.rotation.col(1) = -s * r.col(0) + c * r.col(1);
      out.rotation.col(2) = r.col(2);
      out.translation = placement.translation;
      return out;
    }
    case JointType::Prismatic:
      return TransformTpl<Scalar>(placement.rotation, placement.translation + placement.rotation.col(2) * q[a]);
  }
  return placement;
}

}  // namespace chitin
