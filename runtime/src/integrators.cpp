#include "chitin/integrators.h"

namespace chitin {

template <typename Scalar>
void configurationRate(const ModelTpl<Scalar>& model, const typename ModelTpl<Scalar>::ConstVectorRef& q,
                       const typename ModelTpl<Scalar>::ConstVectorRef& v,
                       typename ModelTpl<Scalar>::VectorRef q_rate) {
  for (int i = 0; i < model.nbody; ++i) {
    const int qa = model.body_q_address[i];
    const int va = model.body_v_address[i];
    switch (model.body_joint[i]) {
      case JointType::Free: {
        const auto quat = q.template segment<4>(qa + 3);
        const auto w = v.template segment<3>(va);
        q_rate.template segment<3>(qa) = quaternionToRotation<Scalar>(quat) * v.template segment<3>(va + 3);
        const Scalar half(0.5);
        q_rate[qa + 3] = half * (-quat[1] * w[0] - quat[2] * w[1] - quat[3] * w[2]);
        q_rate[qa + 4] = half * (quat[0] * w[0] + quat[2] * w[2] - quat[3] * w[1]);
        q_rate[qa + 5] = half * (quat[0] * w[1] + quat[3] * w[0] - quat[1] * w[2]);
        q_rate[qa + 6] = half * (quat[0] * w[2] + quat[1] * w[1] - quat[2] * w[0]);
        break;
      }
      case JointType::Fixed:
        break;
      default:
        q_rate[qa] = v[va];
    }
  }
}

template <typename Scalar>
void integrateConfiguration(const ModelTpl<Scalar>& model, const typename ModelTpl<Scalar>::ConstVectorRef& q,
                            const typename ModelTpl<Scalar>::ConstVectorRef& v, Scalar h,
                            typename ModelTpl<Scalar>::VectorRef q_out) {
  using Vec3 = Vec3Tpl<Scalar>;
  for (int i = 0; i < model.nbody; ++i) {
    const int qa = model.body_q_address[i];
    const int va = model.body_v_address[i];
    switch (model.body_joint[i]) {
      case JointType::Free: {
        Eigen::Quaternion<Scalar> quat(q[qa + 3], q[qa + 4], q[qa + 5], q[qa + 6]);
        quat.normalize();
        q_out.template segment<3>(qa) = q.template segment<3>(qa) + h * (quat * Vec3(v.template segment<3>(va + 3)));
        const Vec3 rotation_vector = h * v.template segment<3>(va);
        const Scalar angle = rotation_vector.norm();
        if (angle > Scalar(0)) quat = quat * Eigen::Quaternion<Scalar>(Eigen::AngleAxis<Scalar>(angle, rotation_vector / angle));
        quat.normalize();
        q_out.template segment<4>(qa + 3) << quat.w(), quat.x(), quat.y(), quat.z();
        break;
      }
      case JointType::Fixed:
        break;
      default:
        q_out[qa] = q[qa] + h * v[va];
    }
  }
}

template <typename Scalar>
void normalizeQuaternions(const ModelTpl<Scalar>& model, typename ModelTpl<Scalar>::VectorRef q) {
  for (int i = 0; i < model.nbody; ++i)
    if (model.body_joint[i] == JointType::Free) q.template segment<4>(model.body_q_address[i] + 3).normalize();
}

template void configurationRate(const Model&, const Model::ConstVectorRef&, const Model::ConstVectorRef&,
                                Model::VectorRef);
template void integrateConfiguration(const Model&, const Model::ConstVectorRef&, const Model::ConstVectorRef&, double,
                                     Model::VectorRef);
template void normalizeQuaternions(const Model&, Model::VectorRef);

}  // namespace chitin
