// Contact materials: the parameters of the penalty normal law and of the
// stick-slip friction law, plus a small table of named defaults.
#pragma once

#include <optional>
#include <string_view>
#include <vector>

namespace chitin::contact {

/// Which law gives the normal force from penetration depth x >= 0 [m] and
/// penetration rate xdot [m/s] (positive while sinking in).
enum class NormalModel {
  /// F = k x + c xdot                 (c = damping in N s/m)
  Linear,
  /// F = k x (1 + d xdot) = k x + k d x xdot   (d = damping in s/m)
  /// The damping term vanishes with the depth, so the force is continuous at
  /// touch-down and lift-off (no impulsive "sticky" pull when separating).
  HuntCrossley,
};

/// Surface material, SI units: the material of the terrain part that is hit,
/// or the compiler's combination of it with a sphere's own material
/// (Model::contact_surface_material, docs/contact.md "Materials").
template <typename Scalar>
struct MaterialTpl {
  Scalar stiffness = Scalar(1e4);  ///< k: normal spring [N/m]
  /// Linear: c [N s/m]; HuntCrossley: d [s/m] (force multiplier per m/s of rate).
  Scalar damping = Scalar(0);
  NormalModel model = NormalModel::Linear;
  Scalar mu_static = Scalar(0.5);   ///< stiction limit |Ft| <= mu_s N [-]
  Scalar mu_dynamic = Scalar(0.4);  ///< while sliding |Ft| = mu_d N [-], mu_d <= mu_s
  /// Largest pull [N] the normal law may exert while the sphere penetrates.
  /// 0 = the surface only ever pushes.
  Scalar adhesion = Scalar(0);
  Scalar tangential_stiffness = Scalar(1e4);  ///< kt: anchor spring [N/m]
  Scalar tangential_damping = Scalar(0);      ///< ct: tangential damper [N s/m]

  template <typename NewScalar>
  MaterialTpl<NewScalar> cast() const {
    MaterialTpl<NewScalar> m;
    m.stiffness = NewScalar(stiffness);
    m.damping = NewScalar(damping);
    m.model = model;
    m.mu_static = NewScalar(mu_static);
    m.mu_dynamic = NewScalar(mu_dynamic);
    m.adhesion = NewScalar(adhesion);
    m.tangential_stiffness = NewScalar(tangential_stiffness);
    m.tangential_damping = NewScalar(tangential_damping);
    return m;
  }
};
using Material = MaterialTpl<double>;

/// One entry of the built-in table.
struct NamedMaterial {
  std::string_view name;         ///< lower case, e.g. "rubber"
  std::string_view description;  ///< one line: what it stands for
  Material material;
};

/// The built-in materials in a fixed order (rubber, wood, steel, soil, sand,
/// ice, glass_adhesive). Values are effective penalty parameters for a small
/// legged robot (feet of about 1 cm, loads up to tens of N), not bulk moduli.
const std::vector<NamedMaterial>& namedMaterials();

/// The named material, or std::nullopt if no built-in material has that name.
template <typename Scalar = double>
std::optional<MaterialTpl<Scalar>> findMaterial(std::string_view name) {
  for (const NamedMaterial& entry : namedMaterials())
    if (entry.name == name) return entry.material.template cast<Scalar>();
  return std::nullopt;
}

}  // namespace chitin::contact
