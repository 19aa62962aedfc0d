#include "chitin/crba.h"

#include "chitin/forward_kinematics.h"

namespace chitin {

template <typename Scalar>
const MatXTpl<Scalar>& crba(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                            const typename ModelTpl<Scalar>::ConstVectorRef& q) {
  using Vec6 = Vec6Tpl<Scalar>;
  forwardKinematics(model, data, q);
  for (int i = 0; i < model.nbody; ++i) data.body_composite_inertia[i] = model.body_spatial_inertia[i];
  for (int i = model.nbody - 1; i >= 0; --i) {
    const int parent = model.body_parent[i];
    if (parent >= 0)
      data.body_composite_inertia[parent] += data.body_pose_parent[i].inertiaToParent(data.body_composite_inertia[i]);
  }

  auto& mass = data.mass_matrix;
  mass.setZero();
  for (int i = 0; i < model.nbody; ++i) {
    const int first = model.body_v_address[i];
    for (int col = first; col < first + model.body_dof_count[i]; ++col) {
      // Force needed to accelerate the composite body beyond joint i along this dof.
      Vec6 force = data.body_composite_inertia[i].col(model.dof_axis[col]);
      for (int row = first; row < first + model.body_dof_count[i]; ++row) mass(row, col) = force[model.dof_axis[row]];
      // Carry it towards the root; each ancestor dof feels its projection.
      for (int j = i; model.body_parent[j] >= 0;) {
        force = data.body_pose_parent[j].actForce(force);
        j = model.body_parent[j];
        const int first_j = model.body_v_address[j];
        for (int row = first_j; row < first_j + model.body_dof_count[j]; ++row) {
          mass(row, col) = force[model.dof_axis[row]];
          mass(col, row) = mass(row, col);
        }
      }
      mass(col, col) += model.dof_armature[col];
    }
  }
  return mass;
}

template const MatX& crba(const Model&, Data&, const Model::ConstVectorRef&);

}  // namespace chitin
