// Static environment geometry for sphere contact: half-space planes (flat or
// sloped ground), oriented boxes (obstacles, steps) and heightfields (rough
// terrain). All quantities are in the world frame, SI units; z is up.
#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "chitin/contact/material.h"

namespace chitin::contact {

/// Solid half-space {x : normal . x <= offset}. The surface is normal . x = offset.
template <typename Scalar>
struct PlaneTpl {
  using Vec3 = Eigen::Matrix<Scalar, 3, 1>;
  Vec3 normal = Vec3::UnitZ();  ///< unit, world, pointing out of the solid
  Scalar offset = Scalar(0);    ///< [m]
  int material = 0;             ///< index into TerrainTpl::materials
};

/// Plane through `point` [m, world] with unit outward `normal` [world].
template <typename Scalar = double>
PlaneTpl<Scalar> makePlane(const typename PlaneTpl<Scalar>::Vec3& normal,
                           const typename PlaneTpl<Scalar>::Vec3& point, int material);

/// Ground tilted by `angle` [rad] about the unit `axis` [world], passing
/// through `point`: its normal is the world z axis rotated by that rotation.
/// E.g. angle a about +x gives normal (0, -sin a, cos a): ground rising along +y.
template <typename Scalar = double>
PlaneTpl<Scalar> makeSlope(Scalar angle, const typename PlaneTpl<Scalar>::Vec3& axis,
                           const typename PlaneTpl<Scalar>::Vec3& point, int material);

/// Solid oriented box.
template <typename Scalar>
struct BoxTpl {
  using Vec3 = Eigen::Matrix<Scalar, 3, 1>;
  using Mat3 = Eigen::Matrix<Scalar, 3, 3>;
  Vec3 centre = Vec3::Zero();           ///< [m, world]
  Mat3 rotation = Mat3::Identity();     ///< box axes -> world (columns: box axes in world)
  Vec3 half_sizes = Vec3::Constant(Scalar(0.5));  ///< [m, box frame], all > 0
  int material = 0;                     ///< index into TerrainTpl::materials
};

/// Terrain z = h(x, y) over the rectangle [x0, x0 + (nx-1) dx] x [y0, y0 + (ny-1) dy],
/// bilinear between grid points; solid below. Outside the rectangle it is absent.
template <typename Scalar>
struct HeightfieldTpl {
  Scalar x0 = Scalar(0), y0 = Scalar(0);  ///< world position of grid point (0, 0) [m]
  Scalar dx = Scalar(1), dy = Scalar(1);  ///< grid spacing [m], > 0
  int nx = 0, ny = 0;                     ///< grid points per axis, each >= 2
  std::vector<Scalar> heights;            ///< nx*ny heights [m, world z], index ix + nx*iy
  int material = 0;                       ///< index into TerrainTpl::materials

  Scalar height(int ix, int iy) const { return heights[static_cast<std::size_t>(ix + nx * iy)]; }
};

/// Height and slope of a heightfield at world (x, y).
template <typename Scalar>
struct HeightSampleTpl {
  bool inside = false;        ///< (x, y) lies over the grid rectangle
  Scalar height = Scalar(0);  ///< h [m]
  Scalar dhdx = Scalar(0);    ///< dh/dx [-] (within the cell; cells meet with a kink)
  Scalar dhdy = Scalar(0);    ///< dh/dy [-]
};

/// Bilinear sample of the heightfield at world (x, y) [m].
template <typename Scalar>
HeightSampleTpl<Scalar> sampleHeightfield(const HeightfieldTpl<Scalar>& field, Scalar x, Scalar y);

/// Everything a sphere can touch. Built once before the run (it owns vectors);
/// the queries below only read it and never allocate.
template <typename Scalar>
struct TerrainTpl {
  std::vector<MaterialTpl<Scalar>> materials;  ///< referenced by index from each part
  std::vector<PlaneTpl<Scalar>> planes;
  std::vector<BoxTpl<Scalar>> boxes;
  std::vector<HeightfieldTpl<Scalar>> heightfields;

  /// Appends a material and returns its index.
  int addMaterial(const MaterialTpl<Scalar>& m) {
    materials.push_back(m);
    return static_cast<int>(materials.size()) - 1;
  }
};

/// Result of a sphere-vs-surface query.
template <typename Scalar>
struct SurfaceHitTpl {
  using Vec3 = Eigen::Matrix<Scalar, 3, 1>;
  bool touching = false;        ///< depth > 0
  Scalar depth = Scalar(0);     ///< penetration [m] (radius minus centre-to-surface distance)
  Vec3 normal = Vec3::UnitZ();  ///< unit [world], out of the surface, towards the sphere centre
  Vec3 point = Vec3::Zero();    ///< surface point nearest the centre [m, world] = centre - (radius - depth) normal
  int material = -1;            ///< index into TerrainTpl::materials; -1 if not touching
};

/// Sphere (centre [m, world], radius [m]) against one part. `touching` is false
/// when the sphere does not reach it; the other fields are then unspecified.
template <typename Scalar>
SurfaceHitTpl<Scalar> queryPlane(const PlaneTpl<Scalar>& plane,
                                 const typename SurfaceHitTpl<Scalar>::Vec3& centre, Scalar radius);
template <typename Scalar>
SurfaceHitTpl<Scalar> queryBox(const BoxTpl<Scalar>& box,
                               const typename SurfaceHitTpl<Scalar>::Vec3& centre, Scalar radius);
/// Uses the tangent plane of h at the centre's (x, y): exact on planar cells,
/// a first-order approximation where the terrain curves within the sphere.
template <typename Scalar>
SurfaceHitTpl<Scalar> queryHeightfield(const HeightfieldTpl<Scalar>& field,
                                       const typename SurfaceHitTpl<Scalar>::Vec3& centre, Scalar radius);

/// Kinds of terrain part, as bits of a mask: which parts a contact sphere can
/// touch. Shape sampling points that are only needed against obstacles and
/// heightfields skip the planes (docs/contact.md, "Shapes").
enum SurfaceParts : unsigned char {
  kPlaneParts = 1,
  kBoxParts = 2,
  kHeightfieldParts = 4,
  kAllParts = kPlaneParts | kBoxParts | kHeightfieldParts,
};

/// Deepest penetration of the sphere over the terrain parts in `parts` (one
/// contact per sphere: at a step edge the deeper of ground and box wins).
template <typename Scalar>
SurfaceHitTpl<Scalar> querySurface(const TerrainTpl<Scalar>& terrain,
                                   const typename SurfaceHitTpl<Scalar>::Vec3& centre, Scalar radius,
                                   unsigned parts = kAllParts);

using Plane = PlaneTpl<double>;
using Box = BoxTpl<double>;
using Heightfield = HeightfieldTpl<double>;
using HeightSample = HeightSampleTpl<double>;
using Terrain = TerrainTpl<double>;
using SurfaceHit = SurfaceHitTpl<double>;

}  // namespace chitin::contact

#include "chitin/contact/terrain.hxx"
