// Explicit instantiation of the contact force laws for double.
#include "chitin/contact/contact_force.h"

namespace chitin::contact {

template double normalForce<double>(const MaterialTpl<double>&, double, double);
template ContactResultTpl<double> contactForce<double>(const MaterialTpl<double>&, const SurfaceHitTpl<double>&,
                                               const Eigen::Vector3d&, const AnchorTpl<double>&);

}  // namespace chitin::contact
