// Explicit instantiation of the terrain queries for double.
#include "chitin/contact/terrain.h"

namespace chitin::contact {

template PlaneTpl<double> makePlane(const Eigen::Vector3d&, const Eigen::Vector3d&, int);
template PlaneTpl<double> makeSlope(double, const Eigen::Vector3d&, const Eigen::Vector3d&, int);
template HeightSampleTpl<double> sampleHeightfield(const HeightfieldTpl<double>&, double, double);
template SurfaceHitTpl<double> queryPlane(const PlaneTpl<double>&, const Eigen::Vector3d&, double);
template SurfaceHitTpl<double> queryBox(const BoxTpl<double>&, const Eigen::Vector3d&, double);
template SurfaceHitTpl<double> queryHeightfield(const HeightfieldTpl<double>&, const Eigen::Vector3d&,
                                                double);
template SurfaceHitTpl<double> querySurface(const TerrainTpl<double>&, const Eigen::Vector3d&, double);

}  // namespace chitin::contact
