// Implementation of contact_force.h (templated; double is instantiated in
// runtime/src/contact/contact_force.cpp).
#pragma once

#include <cmath>

namespace chitin::contact {

template <typename Scalar>
Scalar normalForce(const MaterialTpl<Scalar>& material, Scalar depth, Scalar depth_rate) {
  if (!(depth > Scalar(0))) return Scalar(0);
  Scalar force;
  if (material.model == NormalModel::HuntCrossley)
    force = material.stiffness * depth * (Scalar(1) + material.damping * depth_rate);
  else
    force = material.stiffness * depth + material.damping * depth_rate;
  // Pull only up to the adhesion limit (0: never pull).
  const Scalar least = -material.adhesion;
  return force < least ? least : force;
}

template <typename Scalar>
ContactResultTpl<Scalar> contactForce(const MaterialTpl<Scalar>& material,
                                      const SurfaceHitTpl<Scalar>& hit,
                                      const typename SurfaceHitTpl<Scalar>::Vec3& point_velocity,
                                      const AnchorTpl<Scalar>& anchor) {
  using std::sqrt;
  using Vec3 = Eigen::Matrix<Scalar, 3, 1>;
  ContactResultTpl<Scalar> result;  // zero force, inactive anchor
  if (!hit.touching) return result;

  const Vec3& n = hit.normal;
  const Scalar normal_speed = n.dot(point_velocity);  // > 0 separating
  result.normal_force = normalForce(material, hit.depth, -normal_speed);
  // An adhesive pull gives no friction capacity.
  const Scalar pressing = result.normal_force > Scalar(0) ? result.normal_force : Scalar(0);

  AnchorTpl<Scalar> next = anchor;
  if (!next.active) {  // touch-down: tie the spring here, start sticking
    next.active = true;
    next.sliding = false;
    next.position = hit.point;
  }
  Vec3 stretch = hit.point - next.position;
  stretch -= n.dot(stretch) * n;
  const Vec3 tangential_velocity = point_velocity - normal_speed * n;
  const Vec3 trial = -material.tangential_stiffness * stretch -
                     material.tangential_damping * tangential_velocity;
  const Scalar trial_norm = trial.norm();

  // Stick -> slip when the trial force leaves the static cone; slip -> stick
  // once it falls back inside the (smaller) dynamic cone.
  const Scalar limit = next.sliding ? material.mu_dynamic * pressing : material.mu_static * pressing;
  next.sliding = trial_norm > limit;
  if (next.sliding) {
    result.friction_force = (material.mu_dynamic * pressing / trial_norm) * trial;
    // Drag the anchor so that the spring alone carries the sliding force.
    next.position = hit.point;
    if (material.tangential_stiffness > Scalar(0))
      next.position += result.friction_force / material.tangential_stiffness;
  } else {
    result.friction_force = trial;
  }
  result.sliding = next.sliding;
  result.anchor = next;
  result.force = result.normal_force * n + result.friction_force;
  return result;
}

extern template double normalForce<double>(const MaterialTpl<double>&, double, double);
extern template ContactResultTpl<double> contactForce<double>(const MaterialTpl<double>&,
                                                      const SurfaceHitTpl<double>&,
                                                      const Eigen::Vector3d&, const AnchorTpl<double>&);

}  // namespace chitin::contact
