#include "chitin/model.h"

namespace chitin {

template <typename Scalar>
int ModelTpl<Scalar>::bodyId(const std::string& name) const {
  for (int i = 0; i < nbody; ++i)
    if (body_name[i] == name) return i;
  return -1;
}

template <typename Scalar>
std::string ModelTpl<Scalar>::dofDescription(int dof) const {
  if (dof < 0 || dof >= nv) return "dof #" + std::to_string(dof);
  const int body = dof_body[dof];
  if (body_joint[body] == JointType::Free) {
    static const char* component[6] = {"angular x", "angular y", "angular z", "linear x", "linear y", "linear z"};
    return "free base of robot '" + robot_name[body_robot[body]] + "' (" + component[dof - body_v_address[body]] + ")";
  }
  return "joint '" + body_name[body] + "' of robot '" + robot_name[body_robot[body]] + "'";
}

template struct ModelTpl<double>;

}  // namespace chitin
