// Built-in named materials. Effective penalty values for a small legged robot
// (sphere feet of about 1 cm, a few N per foot): stiff enough that a foot
// sinks well under a millimetre, soft enough for millisecond time steps.
// Friction coefficients are for a hard foot tip on the named surface.
#include "chitin/contact/material.h"

namespace chitin::contact {
namespace {

Material make(double k, double damping, NormalModel model, double mu_s, double mu_d,
              double adhesion, double kt, double ct) {
  Material m;
  m.stiffness = k;
  m.damping = damping;
  m.model = model;
  m.mu_static = mu_s;
  m.mu_dynamic = mu_d;
  m.adhesion = adhesion;
  m.tangential_stiffness = kt;
  m.tangential_damping = ct;
  return m;
}

}  // namespace

const std::vector<NamedMaterial>& namedMaterials() {
  using M = NormalModel;
  //                                       k [N/m]  damping  model            mu_s  mu_d  adh [N] kt [N/m] ct [N s/m]
  static const std::vector<NamedMaterial> table = {
      {"rubber", "rubber mat: grippy, compliant, lossy (Hunt-Crossley, d in s/m)",
       make(2e4, 0.5, M::HuntCrossley, 1.0, 0.8, 0.0, 2e4, 20.0)},
      {"wood", "wooden floor or board: moderately stiff, medium friction",
       make(5e4, 50.0, M::Linear, 0.5, 0.4, 0.0, 5e4, 50.0)},
      {"steel", "steel plate: very stiff, lower friction",
       make(2e5, 200.0, M::Linear, 0.45, 0.35, 0.0, 2e5, 200.0)},
      {"soil", "firm soil: soft and dissipative (Hunt-Crossley)",
       make(5e3, 3.0, M::HuntCrossley, 0.7, 0.6, 0.0, 5e3, 20.0)},
      {"sand", "loose dry sand: very soft, strongly dissipative (Hunt-Crossley)",
       make(2e3, 10.0, M::HuntCrossley, 0.6, 0.5, 0.0, 2e3, 20.0)},
      {"ice", "smooth ice: stiff, almost frictionless",
       make(1e5, 100.0, M::Linear, 0.05, 0.02, 0.0, 1e5, 100.0)},
      {"glass_adhesive", "smooth glass under an insect-like adhesive pad: pulls up to 0.5 N",
       make(5e4, 100.0, M::Linear, 1.2, 1.0, 0.5, 5e4, 50.0)},
  };
  return table;
}

}  // namespace chitin::contact
