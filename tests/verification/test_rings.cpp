// SPDX-License-Identifier: Apache-2.0
// Rings and tubes: the structured meshes of a ring (quad4) and a tube (hex8), the polar particle
// lattice of a disc or a cylinder, the radial initial velocity, and an elastic ring's breathing
// mode against its period 2 pi R / c (c^2 = E / (rho (1 - nu^2)), a thin ring in plane strain:
// Love 1927, A Treatise on the Mathematical Theory of Elasticity, 4th ed., sect. 293; Graff
// 1975, Wave Motion in Elastic Solids, sect. 4.3 for the extensional mode of a ring).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "fem/element.hpp"
#include "fem/solver.hpp"
#include "geometry/shapes.hpp"
#include "geometry/velocity_field.hpp"
#include "mesh/fe_mesh.hpp"
#include "support/fem_helpers.hpp"

namespace shatter {
namespace {

using test::elastic;
using test::step;
constexpr double kPi = std::numbers::pi;

template <int Dim>
double meshMeasure(const FeMesh<Dim>& mesh) {
  double total = 0;
  for (const auto& h : mesh.elements) {
    Vec<Dim> x[1 << Dim], B[1 << Dim];
    for (int k = 0; k < (1 << Dim); ++k) x[k] = mesh.nodes[h[k]];
    total += fem::Element<Dim>::gradients(x, B);
  }
  return total;
}

// The polygon's area between n chords of a circle of radius r: n r^2 sin(2 pi / n) / 2.
double polygonArea(double r, std::size_t n) {
  return 0.5 * static_cast<double>(n) * r * r * std::sin(2 * kPi / static_cast<double>(n));
}

TEST(Rings, AnnulusMeshTilesThePolygonRingAndCutsAlongTheAxes) {
  const double ri = 10e-3, ro = 12.5e-3, h = 0.25e-3;
  const Vec2 c(1e-3, -2e-3);
  QuadMesh ring = annulusMesh(c, ri, ro, h);
  EXPECT_NO_THROW(checkMesh<2>(ring, "ring", {}));
  const std::size_t nr = 10, nt = ring.elements.size() / nr;
  ASSERT_EQ(ring.elements.size() % nr, 0u);
  EXPECT_EQ(nt % 4, 0u);
  EXPECT_EQ(ring.nodes.size(), (nr + 1) * nt);  // closed: no seam of doubled nodes
  // Around the mean radius the elements are about h long.
  EXPECT_NEAR(2 * kPi * 0.5 * (ri + ro) / static_cast<double>(nt) / h, 1.0, 0.02);
  // Exactly the ring between two regular polygons; within the chords' (1 - cos) of the circles.
  EXPECT_NEAR(meshMeasure(ring) / (polygonArea(ro, nt) - polygonArea(ri, nt)), 1.0, 1e-12);
  EXPECT_NEAR(meshMeasure(ring) / (kPi * (ro * ro - ri * ri)), 1.0,
              2 * kPi * kPi / (3.0 * nt * nt));
  // The planes through the centre normal to x and y run along element edges: a quarter ring.
  clipMesh<2>(ring, 0, c.x(), 1, h, "ring", {});
  clipMesh<2>(ring, 1, c.y(), 1, h, "ring", {});
  EXPECT_EQ(ring.elements.size(), nr * nt / 4);
  EXPECT_NO_THROW(checkMesh<2>(ring, "quarter ring", {}));
}

TEST(Rings, TubeMeshHasTheRingSectionAlongAnyAxis) {
  const double ri = 10e-3, ro = 12.5e-3, L = 6e-3, h = 0.5e-3;
  for (const Vec3& axis : {Vec3(0, 0, 1), Vec3(1, 0, 0), Vec3(1, 2, -2).normalized().eval()}) {
    HexMesh tube = tubeMesh(Vec3(0.5e-3, 0, -1e-3), axis, ri, ro, L, h);
    EXPECT_NO_THROW(checkMesh<3>(tube, "tube", {})) << axis.transpose();
    const std::size_t nr = 5, nz = 12, nt = tube.elements.size() / (nr * nz);
    ASSERT_EQ(tube.elements.size(), nr * nz * nt);
    EXPECT_EQ(nt % 4, 0u);
    EXPECT_EQ(tube.nodes.size(), (nr + 1) * nt * (nz + 1));
    // A prism on the polygon ring: its volume is the ring's area times the length (to
    // round-off: the one-point hexahedron's volume is exact for these straight-sided cells).
    EXPECT_NEAR(meshMeasure(tube) / ((polygonArea(ro, nt) - polygonArea(ri, nt)) * L), 1.0, 1e-12)
        << axis.transpose();
  }
  // A quarter model along z: the symmetry planes x = 0 and y = 0 cut along element faces.
  HexMesh tube = tubeMesh(Vec3::Zero(), Vec3::UnitZ(), ri, ro, L, h);
  const std::size_t all = tube.elements.size();
  clipMesh<3>(tube, 0, 0.0, 1, h, "tube", {});
  clipMesh<3>(tube, 1, 0.0, 1, h, "tube", {});
  EXPECT_EQ(tube.elements.size(), all / 4);
}

TEST(Rings, PolarLatticeFillsTheExactAreaSymmetricallyOffThePlanes) {
  const double dx = 0.25e-3;
  for (const double inner : {0.0, 8e-3}) {
    const Sphere<2> disc{Vec2(0, 0), 10e-3, inner};
    const Lattice<2> l = polarLattice<2>(Shape<2>(disc), dx);
    ASSERT_EQ(l.volumes.size(), l.points.size());
    double area = 0;
    for (const double v : l.volumes) area += v;
    EXPECT_NEAR(area / (kPi * (100e-6 - inner * inner)), 1.0, 1e-12);
    // Every cell about dx^2; every point inside the shape and none on the axes' planes.
    for (std::size_t k = 0; k < l.points.size(); ++k) {
      EXPECT_NEAR(l.volumes[k] / (dx * dx), 1.0, 0.3) << k;
      EXPECT_TRUE(disc.contains(l.points[k])) << k;
      EXPECT_GT(l.points[k].cwiseAbs().minCoeff(), 0.1 * dx) << k;
    }
    // Mirror-symmetric about x = 0 and y = 0: the mirrored set is the set.
    for (int axis = 0; axis < 2; ++axis) {
      std::vector<Vec2> mirrored = l.points;
      for (auto& p : mirrored) p[axis] = -p[axis];
      for (const auto& p : mirrored) {
        double nearest = 1;
        for (const auto& q : l.points) nearest = std::min(nearest, (p - q).norm());
        EXPECT_LT(nearest, 1e-12 * dx + 1e-15);
      }
    }
  }
  const Cylinder<3> tube{Vec3(0, 0, 1e-3), Vec3(0, 0, 1), 10e-3, 3e-3, 8e-3};
  const Lattice<3> l = polarLattice<3>(Shape<3>(tube), 0.5e-3);
  double volume = 0;
  for (const double v : l.volumes) volume += v;
  EXPECT_NEAR(volume / (kPi * (100e-6 - 64e-6) * 3e-3), 1.0, 1e-12);
  for (const auto& p : l.points) EXPECT_TRUE(tube.contains(p));
}

TEST(Rings, RadialVelocityPointsAwayFromTheCentreOrTheAxis) {
  RadialVelocitySpec spec;
  spec.speed = 150, spec.center = Vec3(1, 2, 3), spec.axis = Vec3(0, 0, 1);
  const VelocityField<3> v3(Vec3(0, 0, 10), spec, false);
  // Off the axis by (3, 4): radial (0.6, 0.8) 150 m/s, plus the uniform part; on it, uniform.
  EXPECT_LT((v3.at(Vec3(4, 6, -7)) - Vec3(90, 120, 10)).norm(), 1e-12);
  EXPECT_LT((v3.at(Vec3(1, 2, 9)) - Vec3(0, 0, 10)).norm(), 1e-12);
  const VelocityField<2> v2(Vec3::Zero(), spec, false);
  EXPECT_LT((v2.at(Vec2(1, 7)) - Vec2(0, 150)).norm(), 1e-12);
  const VelocityField<2> axi(Vec3::Zero(), spec, true);  // along r, wherever the point
  EXPECT_LT((axi.at(Vec2(0.3, -5)) - Vec2(150, 0)).norm(), 1e-12);
  const VelocityField<2> uniform(Vec2(3, 4));  // a uniform velocity converts
  EXPECT_LT((uniform.at(Vec2(9, 9)) - Vec2(3, 4)).norm(), 1e-15);
}

// A thin elastic ring given a uniform outward speed v0 breathes: its radius oscillates as
// R + (v0 / w) sin(w t), w = c / R. Measured: the time of the first return of the mean radial
// velocity through zero from above (a quarter period) and of its minimum (half a period), and
// the largest outward excursion. In 3D a slice of the tube between two symmetry planes (plane
// strain, as in 2D).
template <int Dim>
void breathingRing() {
  const double rho = 7850, E = 200e9, nu = 0.29, v0 = 20;
  const double ri = 49e-3, ro = 51e-3, R = 0.5 * (ri + ro), h = 0.5e-3;
  fem::Options o;
  fem::Solver<Dim> s(o, {elastic(rho, E, nu)}, {"ring"});
  RadialVelocitySpec spec;
  spec.speed = v0;
  if constexpr (Dim == 3) {
    s.addBody(tubeMesh(Vec3::Zero(), Vec3::UnitZ(), ri, ro, 2 * h, h), 0, 0,
              VelocityField<3>(Vec3::Zero(), spec, false), 0, h);
    s.addPlane(2, 0.0, false), s.addPlane(2, 2 * h, false);
  } else {
    s.addBody(annulusMesh(Vec2::Zero(), ri, ro, h), 0, 0,
              VelocityField<2>(Vec3::Zero(), spec, false), 0, h);
  }
  s.finalise(0);
  s.initialise();
  const double c = std::sqrt(E / (rho * (1 - nu * nu))), w = c / R, period = 2 * kPi / w;
  auto radialSpeed = [&] {
    double sum = 0;
    for (std::size_t n = 0; n < s.nodeCount(); ++n)
      sum += s.velocities()[n].template head<2>().dot(
          s.positions()[n].template head<2>().normalized());
    return sum / static_cast<double>(s.nodeCount());
  };
  auto meanRadius = [&] {
    double sum = 0;
    for (std::size_t n = 0; n < s.nodeCount(); ++n)
      sum += s.positions()[n].template head<2>().norm();
    return sum / static_cast<double>(s.nodeCount());
  };
  double t = 0, quarter = -1, half = -1, slowest = v0, widest = 0, last = radialSpeed();
  while (t < 0.6 * period) {
    const double before = t;
    step(s, t, s.stableStep());
    const double u = radialSpeed();
    if (quarter < 0 && last > 0 && u <= 0)  // linear interpolation of the crossing
      quarter = before + (t - before) * last / (last - u);
    if (u < slowest) slowest = u, half = t;
    widest = std::max(widest, meanRadius() - R);
    last = u;
  }
  // Thin-ring theory holds to O((t/R)^2) = 4e-4; the explicit step is a few hundredths of w^-1
  // (phase error O((w dt)^2)); the polygon of 2 pi R / h sides stiffens the ring by O((h/R)^2).
  EXPECT_NEAR(quarter / (0.25 * period), 1.0, 0.01);
  EXPECT_NEAR(half / (0.5 * period), 1.0, 0.01);
  EXPECT_NEAR(slowest / -v0, 1.0, 0.01);
  EXPECT_NEAR(widest / (v0 / w), 1.0, 0.01);
}

TEST(Rings, ElasticRingBreathesAtItsPeriodInPlaneStrain) {
  breathingRing<2>();
}

TEST(Rings, ElasticTubeSliceBreathesAtItsPeriodInPlaneStrain) {
  breathingRing<3>();
}

}  // namespace
}  // namespace shatter
