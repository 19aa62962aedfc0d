#include "chitin/contact_forces.h"

namespace chitin {

template <typename Scalar>
void computeContactForces(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data, AnchorUpdate anchors) {
  using Vec3 = Vec3Tpl<Scalar>;
  using Vec6 = Vec6Tpl<Scalar>;
  for (int i = 0; i < model.nbody; ++i) {
    const Vec6& w = data.body_applied_wrench[i];
    if (w.isZero(Scalar(0))) {
      data.body_external_force[i].setZero();
    } else {
      const auto rt = data.body_pose_world[i].rotation.transpose();
      data.body_external_force[i] << rt * w.template head<3>(), rt * w.template tail<3>();
    }
  }
  for (int c = 0; c < model.ncontact; ++c) {
    const int body = model.contact_body[c];
    const auto& pose = data.body_pose_world[body];
    const Vec3 centre = pose.actPoint(model.contact_position[c]);
    const contact::SurfaceHitTpl<Scalar> hit = contact::querySurface(model.terrain, centre, model.contact_radius[c], model.contact_parts[c]);
    if (!hit.touching) {
      data.contact_force[c].setZero();
      data.contact_depth[c] = Scalar(0);
      data.contact_touching[c] = 0;
      data.contact_sliding[c] = 0;
      if (anchors == AnchorUpdate::Commit) data.contact_anchor[c] = contact::AnchorTpl<Scalar>();  // lift-off
      continue;
    }
    // Velocity of the body-fixed material point that coincides with hit.point.
    const Vec3 arm = pose.rotation.transpose() * (hit.point - pose.translation);  // body coordinates
    const Vec6& vel = data.body_velocity[body];
    const Vec3 point_velocity =
        pose.rotation * (vel.template tail<3>() + vel.template head<3>().cross(arm));
    const int material = model.contact_surface_material.empty()
                             ? hit.material
                             : model.contact_surface_material[c * model.nmaterial + hit.material];
    const contact::ContactResultTpl<Scalar> result =
        contact::contactForce(model.terrain.materials[material], hit, point_velocity, data.contact_anchor[c]);
    if (anchors == AnchorUpdate::Commit) data.contact_anchor[c] = result.anchor;
    data.contact_force[c] = result.force;
    data.contact_point[c] = hit.point;
    data.contact_depth[c] = hit.depth;
    data.contact_touching[c] = 1;
    data.contact_sliding[c] = result.sliding ? 1 : 0;
    // Spatial force in body coordinates about the body origin.
    const Vec3 force_body = pose.rotation.transpose() * result.force;
    data.body_external_force[body].template head<3>() += arm.cross(force_body);
    data.body_external_force[body].template tail<3>() += force_body;
  }
}

template <typename Scalar>
void addPointForce(const ModelTpl<Scalar>&, DataTpl<Scalar>& data, int body, const Vec3Tpl<Scalar>& local_point,
                   const Vec3Tpl<Scalar>& world_force) {
  const auto& pose = data.body_pose_world[body];
  data.body_applied_wrench[body].template head<3>() += (pose.rotation * local_point).cross(world_force);
  data.body_applied_wrench[body].template tail<3>() += world_force;
}

template void computeContactForces(const Model&, Data&, AnchorUpdate);
template void addPointForce(const Model&, Data&, int, const Vec3&, const Vec3&);

}  // namespace chitin
