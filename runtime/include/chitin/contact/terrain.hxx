// Implementation of terrain.h (templated; double is instantiated in
// runtime/src/contact/terrain.cpp).
#pragma once

#include <cmath>

namespace chitin::contact {

template <typename Scalar>
PlaneTpl<Scalar> makePlane(const typename PlaneTpl<Scalar>::Vec3& normal,
                           const typename PlaneTpl<Scalar>::Vec3& point, int material) {
  PlaneTpl<Scalar> plane;
  plane.normal = normal.normalized();
  plane.offset = plane.normal.dot(point);
  plane.material = material;
  return plane;
}

template <typename Scalar>
PlaneTpl<Scalar> makeSlope(Scalar angle, const typename PlaneTpl<Scalar>::Vec3& axis,
                           const typename PlaneTpl<Scalar>::Vec3& point, int material) {
  using Vec3 = Eigen::Matrix<Scalar, 3, 1>;
  const Vec3 normal = Eigen::AngleAxis<Scalar>(angle, axis.normalized()) * Vec3::UnitZ();
  return makePlane<Scalar>(normal, point, material);
}

template <typename Scalar>
HeightSampleTpl<Scalar> sampleHeightfield(const HeightfieldTpl<Scalar>& field, Scalar x, Scalar y) {
  using std::floor;
  HeightSampleTpl<Scalar> s;
  if (field.nx < 2 || field.ny < 2) return s;
  const Scalar gx = (x - field.x0) / field.dx;  // grid coordinates
  const Scalar gy = (y - field.y0) / field.dy;
  if (!(gx >= Scalar(0) && gy >= Scalar(0) && gx <= Scalar(field.nx - 1) &&
        gy <= Scalar(field.ny - 1)))
    return s;
  // Cell (ix, iy); the far edge belongs to the last cell.
  int ix = static_cast<int>(floor(gx));
  int iy = static_cast<int>(floor(gy));
  if (ix > field.nx - 2) ix = field.nx - 2;
  if (iy > field.ny - 2) iy = field.ny - 2;
  const Scalar u = gx - Scalar(ix);
  const Scalar v = gy - Scalar(iy);
  const Scalar h00 = field.height(ix, iy), h10 = field.height(ix + 1, iy);
  const Scalar h01 = field.height(ix, iy + 1), h11 = field.height(ix + 1, iy + 1);
  s.inside = true;
  s.height = (Scalar(1) - u) * (Scalar(1) - v) * h00 + u * (Scalar(1) - v) * h10 +
             (Scalar(1) - u) * v * h01 + u * v * h11;
  s.dhdx = ((Scalar(1) - v) * (h10 - h00) + v * (h11 - h01)) / field.dx;
  s.dhdy = ((Scalar(1) - u) * (h01 - h00) + u * (h11 - h10)) / field.dy;
  return s;
}

template <typename Scalar>
SurfaceHitTpl<Scalar> queryPlane(const PlaneTpl<Scalar>& plane,
                                 const typename SurfaceHitTpl<Scalar>::Vec3& centre, Scalar radius) {
  SurfaceHitTpl<Scalar> hit;
  const Scalar distance = plane.normal.dot(centre) - plane.offset;  // signed, > 0 outside
  hit.depth = radius - distance;
  hit.touching = hit.depth > Scalar(0);
  hit.normal = plane.normal;
  hit.point = centre - distance * plane.normal;
  hit.material = hit.touching ? plane.material : -1;
  return hit;
}

template <typename Scalar>
SurfaceHitTpl<Scalar> queryBox(const BoxTpl<Scalar>& box,
                               const typename SurfaceHitTpl<Scalar>::Vec3& centre, Scalar radius) {
  using std::abs;
  using std::sqrt;
  using Vec3 = Eigen::Matrix<Scalar, 3, 1>;
  SurfaceHitTpl<Scalar> hit;
  const Vec3 local = box.rotation.transpose() * (centre - box.centre);
  const Vec3 closest = local.cwiseMax(-box.half_sizes).cwiseMin(box.half_sizes);
  const Vec3 offset = local - closest;
  const Scalar squared = offset.squaredNorm();
  Vec3 local_normal;
  Vec3 local_point;
  if (squared > Scalar(0)) {
    // Centre outside: nearest feature is a face, edge or corner.
    const Scalar distance = sqrt(squared);
    hit.depth = radius - distance;
    local_normal = offset / distance;
    local_point = closest;
  } else {
    // Centre inside: push out through the nearest face.
    int axis = 0;
    Scalar gap = box.half_sizes[0] - abs(local[0]);
    for (int i = 1; i < 3; ++i) {
      const Scalar g = box.half_sizes[i] - abs(local[i]);
      if (g < gap) {
        gap = g;
        axis = i;
      }
    }
    const Scalar side = local[axis] < Scalar(0) ? Scalar(-1) : Scalar(1);
    hit.depth = radius + gap;
    local_normal = Vec3::Zero();
    local_normal[axis] = side;
    local_point = local;
    local_point[axis] = side * box.half_sizes[axis];
  }
  hit.touching = hit.depth > Scalar(0);
  hit.normal = box.rotation * local_normal;
  hit.point = box.centre + box.rotation * local_point;
  hit.material = hit.touching ? box.material : -1;
  return hit;
}

template <typename Scalar>
SurfaceHitTpl<Scalar> queryHeightfield(const HeightfieldTpl<Scalar>& field,
                                       const typename SurfaceHitTpl<Scalar>::Vec3& centre, Scalar radius) {
  using std::sqrt;
  using Vec3 = Eigen::Matrix<Scalar, 3, 1>;
  SurfaceHitTpl<Scalar> hit;
  const HeightSampleTpl<Scalar> s = sampleHeightfield(field, centre.x(), centre.y());
  if (!s.inside) return hit;
  // Tangent plane at (x, y, h): normal (-hx, -hy, 1)/|.|; the centre lies
  // straight above its foot point, so its signed distance is (z - h) n_z.
  const Vec3 normal = Vec3(-s.dhdx, -s.dhdy, Scalar(1)) /
                      sqrt(s.dhdx * s.dhdx + s.dhdy * s.dhdy + Scalar(1));
  const Scalar distance = (centre.z() - s.height) * normal.z();
  hit.depth = radius - distance;
  hit.touching = hit.depth > Scalar(0);
  hit.normal = normal;
  hit.point = centre - distance * normal;
  hit.material = hit.touching ? field.material : -1;
  return hit;
}

template <typename Scalar>
SurfaceHitTpl<Scalar> querySurface(const TerrainTpl<Scalar>& terrain,
                                   const typename SurfaceHitTpl<Scalar>::Vec3& centre, Scalar radius,
                                   unsigned parts) {
  SurfaceHitTpl<Scalar> best;
  const auto keep_deeper = [&best](const SurfaceHitTpl<Scalar>& hit) {
    if (hit.touching && (!best.touching || hit.depth > best.depth)) best = hit;
  };
  if (parts & kPlaneParts)
    for (const auto& plane : terrain.planes) keep_deeper(queryPlane(plane, centre, radius));
  if (parts & kBoxParts)
    for (const auto& box : terrain.boxes) keep_deeper(queryBox(box, centre, radius));
  if (parts & kHeightfieldParts)
    for (const auto& field : terrain.heightfields) keep_deeper(queryHeightfield(field, centre, radius));
  if (!best.touching) best = SurfaceHitTpl<Scalar>();
  return best;
}

extern template PlaneTpl<double> makePlane<double>(const Eigen::Vector3d&, const Eigen::Vector3d&, int);
extern template PlaneTpl<double> makeSlope<double>(double, const Eigen::Vector3d&, const Eigen::Vector3d&, int);
extern template HeightSampleTpl<double> sampleHeightfield<double>(const HeightfieldTpl<double>&, double, double);
extern template SurfaceHitTpl<double> queryPlane<double>(const PlaneTpl<double>&, const Eigen::Vector3d&, double);
extern template SurfaceHitTpl<double> queryBox<double>(const BoxTpl<double>&, const Eigen::Vector3d&, double);
extern template SurfaceHitTpl<double> queryHeightfield<double>(const HeightfieldTpl<double>&,
                                                       const Eigen::Vector3d&, double);
extern template SurfaceHitTpl<double> querySurface<double>(const TerrainTpl<double>&, const Eigen::Vector3d&,
                                                   double, unsigned);

}  // namespace chitin::contact
