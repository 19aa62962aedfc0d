// Explicit instantiation of the terrain queries for double.
#include "chitin/contact/terrain.h"

namespace chitin::contact {

template PlaneTpl<double> makePlane<double>(const Eigen::Vector3d&, const Eigen::Vector3d&, int);
template PlaneTpl<double> makeSlope<double>(double, const Eigen::Vector3d&, const Eigen::Vector3d&, int);
template HeightSampleTpl<double> sampleHeightfield<double>(const HeightfieldTpl<double>&, double, double);
template SurfaceHitTpl<double> queryPlane<double>(const PlaneTpl<double>&, const Eigen::Vector3d&, double);
template SurfaceHitTpl<double> queryBox<double>(const BoxTpl<double>&, const Eigen::Vector3d&, double);
template SurfaceHitTpl<double> queryHeightfield<double>(const HeightfieldTpl<double>&, const Eigen::Vector3d&,
                                                double);
template SurfaceHitTpl<double> querySurface<double>(const TerrainTpl<double>&, const Eigen::Vector3d&, double,
                                                   unsigned);

}  // namespace chitin::contact
