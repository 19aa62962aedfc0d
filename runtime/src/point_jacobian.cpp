#include "chitin/point_jacobian.h"

namespace chitin {

template <typename Scalar>
void pointJacobian(const ModelTpl<Scalar>& model, const DataTpl<Scalar>& data, int body,
                   const Vec3Tpl<Scalar>& local_point, typename ModelTpl<Scalar>::PointJacobianRef jacobian) {
  using Vec3 = Vec3Tpl<Scalar>;
  jacobian.setZero();
  const Vec3 point = data.body_pose_world[body].actPoint(local_point);
  for (int j = body; j >= 0; j = model.body_parent[j]) {
    const auto& pose = data.body_pose_world[j];
    const int first = model.body_v_address[j];
    for (int dof = first; dof < first + model.body_dof_count[j]; ++dof) {
      const int axis = model.dof_axis[dof];
      if (axis < 3) {  // unit rotation about a body axis through the body origin
        jacobian.col(dof) = pose.rotation.col(axis).cross(point - pose.translation);
      } else {         // unit translation along a body axis
        jacobian.col(dof) = pose.rotation.col(axis - 3);
      }
    }
  }
}

template void pointJacobian(const Model&, const Data&, int, const Vec3&, Model::PointJacobianRef);

}  // namespace chitin
