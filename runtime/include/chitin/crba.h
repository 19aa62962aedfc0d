// Composite-rigid-body algorithm: the joint-space mass matrix.
#pragma once

#include "chitin/data.h"

namespace chitin {

/// Input q (nq). Output data.mass_matrix (nv x nv, symmetric, both triangles
/// filled, armature on the diagonal), returned. Also sets body poses.
template <typename Scalar>
const MatXTpl<Scalar>& crba(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                            const typename ModelTpl<Scalar>::ConstVectorRef& q);

extern template const MatX& crba(const Model&, Data&, const Model::ConstVectorRef&);

}  // namespace chitin
