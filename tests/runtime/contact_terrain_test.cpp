// Sphere queries against planes, sloped planes, oriented boxes and
// heightfields, and the deepest-hit selection over a whole terrain.
#include <cmath>

#include <gtest/gtest.h>

#include "chitin/contact/contact.h"

namespace chitin::contact {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

void expectNear(const Vector3d& actual, const Vector3d& expected, double tol = 1e-12) {
  EXPECT_LT((actual - expected).norm(), tol) << "actual " << actual.transpose() << " expected "
                                             << expected.transpose();
}

TEST(ContactTerrain, GroundPlane) {
  const Plane ground = makePlane<double>(Vector3d::UnitZ(), Vector3d(0, 0, 0.5), 3);
  EXPECT_NEAR(ground.offset, 0.5, 1e-15);
  // Centre 0.07 m above the surface, radius 0.1: 0.03 m deep.
  const SurfaceHit hit = queryPlane(ground, Vector3d(1, 2, 0.57), 0.1);
  EXPECT_TRUE(hit.touching);
  EXPECT_NEAR(hit.depth, 0.03, 1e-12);
  expectNear(hit.normal, Vector3d::UnitZ());
  expectNear(hit.point, Vector3d(1, 2, 0.5));
  EXPECT_EQ(hit.material, 3);
  const SurfaceHit clear = queryPlane(ground, Vector3d(1, 2, 0.61), 0.1);
  EXPECT_FALSE(clear.touching);
  EXPECT_EQ(clear.material, -1);
}

TEST(ContactTerrain, SlopedPlane) {
  // 0.3 rad about +x: normal (0, -sin 0.3, cos 0.3), ground rising along +y.
  const double a = 0.3;
  const Plane slope = makeSlope<double>(a, Vector3d::UnitX(), Vector3d::Zero(), 0);
  expectNear(slope.normal, Vector3d(0, -std::sin(a), std::cos(a)));
  // A point straight up by 1 m is cos(a) m from the slope.
  const SurfaceHit up = queryPlane(slope, Vector3d(0, 0, 1), 1.0);
  EXPECT_NEAR(up.depth, 1.0 - std::cos(a), 1e-12);
  // The ground height at y is y tan(a); a centre 0.04 m along the normal above
  // (2, 1, tan a) with radius 0.05 is 0.01 m deep, touching at that point.
  const Vector3d on_slope(2, 1, std::tan(a));
  const SurfaceHit hit = queryPlane(slope, Vector3d(on_slope + 0.04 * slope.normal), 0.05);
  EXPECT_TRUE(hit.touching);
  EXPECT_NEAR(hit.depth, 0.01, 1e-12);
  expectNear(hit.point, on_slope);
}

class ContactBox : public ::testing::Test {
 protected:
  Box box_ = [] {
    Box b;
    b.centre = Vector3d(1, 0, 0);
    b.half_sizes = Vector3d(0.5, 0.25, 0.1);
    b.material = 2;
    return b;
  }();
};

TEST_F(ContactBox, Face) {
  const SurfaceHit hit = queryBox(box_, Vector3d(1, 0, 0.13), 0.05);
  EXPECT_TRUE(hit.touching);
  EXPECT_NEAR(hit.depth, 0.02, 1e-12);
  expectNear(hit.normal, Vector3d::UnitZ());
  expectNear(hit.point, Vector3d(1, 0, 0.1));
  EXPECT_EQ(hit.material, 2);
}

TEST_F(ContactBox, Edge) {
  // Beyond the +x/+z edge by (0.03, 0, 0.04): 0.05 m away, radius 0.06.
  const SurfaceHit hit = queryBox(box_, Vector3d(1.53, 0.1, 0.14), 0.06);
  EXPECT_TRUE(hit.touching);
  EXPECT_NEAR(hit.depth, 0.01, 1e-12);
  expectNear(hit.normal, Vector3d(0.6, 0, 0.8));
  expectNear(hit.point, Vector3d(1.5, 0.1, 0.1));
}

TEST_F(ContactBox, Corner) {
  // Beyond the (+,+,+) corner by (0.02, 0.02, 0.01): 0.03 m away, radius 0.05.
  const SurfaceHit hit = queryBox(box_, Vector3d(1.52, 0.27, 0.11), 0.05);
  EXPECT_TRUE(hit.touching);
  EXPECT_NEAR(hit.depth, 0.02, 1e-12);
  expectNear(hit.normal, Vector3d(2, 2, 1) / 3.0);
  expectNear(hit.point, Vector3d(1.5, 0.25, 0.1));
  EXPECT_FALSE(queryBox(box_, Vector3d(1.52, 0.27, 0.11), 0.029).touching);
}

TEST_F(ContactBox, CentreInside) {
  // Local (0.45, 0, 0.02): gaps to faces x 0.05, y 0.25, z 0.08 -> leave via +x.
  const SurfaceHit hit = queryBox(box_, Vector3d(1.45, 0, 0.02), 0.01);
  EXPECT_TRUE(hit.touching);
  EXPECT_NEAR(hit.depth, 0.06, 1e-12);
  expectNear(hit.normal, Vector3d::UnitX());
  expectNear(hit.point, Vector3d(1.5, 0, 0.02));
  // Nearest face -y.
  const SurfaceHit low = queryBox(box_, Vector3d(1.0, -0.2, 0.0), 0.01);
  EXPECT_NEAR(low.depth, 0.06, 1e-12);
  expectNear(low.normal, -Vector3d::UnitY());
}

TEST_F(ContactBox, Rotated) {
  // 90 degrees about z: the box's long x axis now lies along world y, so its
  // +x world face is the box's -y face, 0.25 m from the centre.
  box_.rotation = Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitZ()).toRotationMatrix();
  const SurfaceHit hit = queryBox(box_, Vector3d(1.28, 0.3, 0), 0.05);
  EXPECT_TRUE(hit.touching);
  EXPECT_NEAR(hit.depth, 0.02, 1e-12);
  expectNear(hit.normal, Vector3d::UnitX());
  expectNear(hit.point, Vector3d(1.25, 0.3, 0));
  // 0.45 m along world y is still inside the rotated box's reach (0.5).
  EXPECT_TRUE(queryBox(box_, Vector3d(1.0, 0.54, 0), 0.05).touching);
  EXPECT_FALSE(queryBox(box_, Vector3d(1.0, 0.56, 0), 0.05).touching);
}

Heightfield smallField() {
  Heightfield f;
  f.x0 = 1.0;
  f.y0 = 2.0;
  f.dx = 0.5;
  f.dy = 0.25;
  f.nx = 3;
  f.ny = 3;
  // Index ix + 3 iy.
  f.heights = {0.0, 0.1, 0.3,    // iy = 0
               0.2, 0.4, 0.0,    // iy = 1
               -0.1, 0.5, 0.2};  // iy = 2
  f.material = 1;
  return f;
}

TEST(ContactHeightfield, HeightsAtGridPoints) {
  const Heightfield f = smallField();
  for (int iy = 0; iy < 3; ++iy)
    for (int ix = 0; ix < 3; ++ix) {
      const HeightSample s = sampleHeightfield(f, 1.0 + 0.5 * ix, 2.0 + 0.25 * iy);
      EXPECT_TRUE(s.inside);
      EXPECT_NEAR(s.height, f.height(ix, iy), 1e-12) << ix << " " << iy;
    }
}

TEST(ContactHeightfield, BilinearBetweenGridPoints) {
  const Heightfield f = smallField();
  // Centre of cell (0,0): mean of 0, 0.1, 0.2, 0.4.
  EXPECT_NEAR(sampleHeightfield(f, 1.25, 2.125).height, 0.175, 1e-12);
  // Quarter along the x edge of cell (1,1) at iy = 1: 0.4 + 0.25 (0 - 0.4).
  EXPECT_NEAR(sampleHeightfield(f, 1.625, 2.25).height, 0.3, 1e-12);
  // u = 0.2, v = 0.6 in cell (1,0): h00 0.1, h10 0.3, h01 0.4, h11 0.0.
  // 0.8*0.4*0.1 + 0.2*0.4*0.3 + 0.8*0.6*0.4 + 0.2*0.6*0 = 0.032 + 0.024 + 0.192.
  const HeightSample s = sampleHeightfield(f, 1.6, 2.15);
  EXPECT_NEAR(s.height, 0.248, 1e-12);
  // Slopes: dh/dx = (0.4 (0.3-0.1) + 0.6 (0-0.4)) / 0.5 = -0.32;
  //         dh/dy = (0.8 (0.4-0.1) + 0.2 (0-0.3)) / 0.25 = 0.72.
  EXPECT_NEAR(s.dhdx, -0.32, 1e-12);
  EXPECT_NEAR(s.dhdy, 0.72, 1e-12);
  // ...and they agree with finite differences of the height.
  const double e = 1e-6;
  EXPECT_NEAR((sampleHeightfield(f, 1.6 + e, 2.15).height - sampleHeightfield(f, 1.6 - e, 2.15).height) /
                  (2 * e), s.dhdx, 1e-8);
  EXPECT_NEAR((sampleHeightfield(f, 1.6, 2.15 + e).height - sampleHeightfield(f, 1.6, 2.15 - e).height) /
                  (2 * e), s.dhdy, 1e-8);
}

TEST(ContactHeightfield, OutsideTheGridIsAbsent) {
  const Heightfield f = smallField();
  EXPECT_FALSE(sampleHeightfield(f, 0.99, 2.1).inside);
  EXPECT_FALSE(sampleHeightfield(f, 1.5, 2.51).inside);
  EXPECT_TRUE(sampleHeightfield(f, 2.0, 2.5).inside);  // far corner belongs to the grid
  EXPECT_FALSE(queryHeightfield(f, Vector3d(5, 5, -1), 0.1).touching);
}

TEST(ContactHeightfield, TiltedPlaneFieldMatchesThePlane) {
  // h = 0.2 x - 0.1 y + 0.05 sampled on a 5 x 4 grid is that plane exactly.
  Heightfield f;
  f.x0 = -1.0;
  f.y0 = -0.5;
  f.dx = 0.5;
  f.dy = 0.4;
  f.nx = 5;
  f.ny = 4;
  for (int iy = 0; iy < f.ny; ++iy)
    for (int ix = 0; ix < f.nx; ++ix)
      f.heights.push_back(0.2 * (f.x0 + f.dx * ix) - 0.1 * (f.y0 + f.dy * iy) + 0.05);
  const Plane plane = makePlane<double>(Vector3d(-0.2, 0.1, 1.0), Vector3d(0, 0, 0.05), 0);
  for (const Vector3d& centre : {Vector3d(0.1, 0.2, 0.1), Vector3d(-0.8, -0.3, 0.0),
                                 Vector3d(0.9, 0.6, 0.3), Vector3d(0.26, 0.31, 0.05)}) {
    const SurfaceHit from_field = queryHeightfield(f, centre, 0.15);
    const SurfaceHit from_plane = queryPlane(plane, centre, 0.15);
    expectNear(from_field.normal, Vector3d(-0.2, 0.1, 1.0).normalized());
    EXPECT_NEAR(from_field.depth, from_plane.depth, 1e-12);
    EXPECT_EQ(from_field.touching, from_plane.touching);
    expectNear(from_field.point, from_plane.point);
  }
  // The far corner of the grid belongs to the last cell, slopes included.
  const HeightSample corner = sampleHeightfield(f, 1.0, 0.7);
  EXPECT_TRUE(corner.inside);
  EXPECT_NEAR(corner.height, 0.2 - 0.07 + 0.05, 1e-12);
  EXPECT_NEAR(corner.dhdx, 0.2, 1e-12);
  EXPECT_NEAR(corner.dhdy, -0.1, 1e-12);
}

TEST(ContactTerrain, QuerySurfaceKeepsTheDeepestHit) {
  Terrain terrain;
  const int soft = terrain.addMaterial(*findMaterial("soil"));
  const int hard = terrain.addMaterial(*findMaterial("steel"));
  terrain.planes.push_back(makePlane<double>(Vector3d::UnitZ(), Vector3d::Zero(), soft));
  Box step;
  step.centre = Vector3d(1, 0, 0.05);
  step.half_sizes = Vector3d(0.5, 0.5, 0.05);  // a 10 cm step for x in [0.5, 1.5]
  step.material = hard;
  terrain.boxes.push_back(step);

  // On the ground, away from the step.
  SurfaceHit hit = querySurface(terrain, Vector3d(0, 0, 0.018), 0.02);
  EXPECT_TRUE(hit.touching);
  EXPECT_EQ(hit.material, soft);
  EXPECT_NEAR(hit.depth, 0.002, 1e-12);
  // On top of the step (the ground below is out of reach).
  hit = querySurface(terrain, Vector3d(1, 0, 0.115), 0.02);
  EXPECT_EQ(hit.material, hard);
  EXPECT_NEAR(hit.depth, 0.005, 1e-12);
  // Against the riser while also resting on the ground: ground 1 mm deep, riser 4 mm.
  hit = querySurface(terrain, Vector3d(0.484, 0, 0.019), 0.02);
  EXPECT_EQ(hit.material, hard);
  EXPECT_NEAR(hit.depth, 0.004, 1e-12);
  expectNear(hit.normal, -Vector3d::UnitX());
  // Lower down by the riser: ground 8 mm deep beats riser 5 mm (ground listed first).
  hit = querySurface(terrain, Vector3d(0.485, 0, 0.012), 0.02);
  EXPECT_EQ(hit.material, soft);
  EXPECT_NEAR(hit.depth, 0.008, 1e-12);
  // In the air.
  hit = querySurface(terrain, Vector3d(0, 0, 0.5), 0.02);
  EXPECT_FALSE(hit.touching);
  EXPECT_EQ(hit.material, -1);
  EXPECT_EQ(hit.depth, 0.0);
}

TEST(ContactTerrain, HeightfieldInTerrain) {
  Terrain terrain;
  Heightfield f = smallField();
  f.material = terrain.addMaterial(*findMaterial("sand"));
  terrain.heightfields.push_back(f);
  // Over grid point (1,1), height 0.4. Its neighbourhood is not flat, so only
  // check that the reported point lies on the surface below the normal.
  const SurfaceHit hit = querySurface(terrain, Vector3d(1.5, 2.25, 0.41), 0.05);
  EXPECT_TRUE(hit.touching);
  EXPECT_EQ(hit.material, 0);
  EXPECT_NEAR(hit.normal.norm(), 1.0, 1e-12);
  expectNear(Vector3d(1.5, 2.25, 0.41) - (0.05 - hit.depth) * hit.normal, hit.point);
}

}  // namespace
}  // namespace chitin::contact
