// Kernel normalisation and the exactness of the corrected velocity gradient.
#include <gtest/gtest.h>

#include "geometry/shapes.hpp"
#include "sph/kernel.hpp"
#include "support/deck.hpp"

using namespace shatter;

namespace {

// Sum of W V at the lattice point nearest the centre of a cube of side 20 dx.
template <int Dim>
double normalisation(sph::KernelType type, double hFactor) {
  const double dx = 0.1;
  Box<Dim> box{Vec<Dim>::Zero(), Vec<Dim>::Constant(2.0)};
  const auto lattice = fillLattice<Dim>(box, dx);
  sph::Kernel<Dim> k{type};
  const Vec<Dim> centre = Vec<Dim>::Constant(1.0 + 0.5 * dx);
  double sum = 0;
  for (const auto& x : lattice.points)
    sum += k.value((x - centre).norm(), hFactor * dx) * lattice.cellVolume;
  return sum;
}

}  // namespace

// The lattice sum approaches the integral (= 1) as h/dx grows; at h = 2.5 dx both kernels are
// within 1e-3 in 1, 2 and 3D. (At the working h = 1.3 dx the sum is off by up to 0.4 % for the
// cubic spline and 1 % for Wendland C2: a discretisation error of the lattice, not of the
// normalisation constants.)
TEST(Kernel, NormalisedInsideALattice) {
  for (auto type : {sph::KernelType::CubicSpline, sph::KernelType::WendlandC2}) {
    EXPECT_NEAR(normalisation<1>(type, 2.5), 1.0, 1e-3);
    EXPECT_NEAR(normalisation<2>(type, 2.5), 1.0, 1e-3);
    EXPECT_NEAR(normalisation<3>(type, 2.5), 1.0, 1e-3);
  }
}

TEST(Kernel, DerivativeMatchesFiniteDifference) {
  for (auto type : {sph::KernelType::CubicSpline, sph::KernelType::WendlandC2}) {
    sph::Kernel<3> k{type};
    for (double r : {0.1, 0.5, 0.9, 1.2, 1.7, 1.95}) {
      const double d = 1e-6;
      const double fd = (k.value(r + d, 1.0) - k.value(r - d, 1.0)) / (2 * d);
      EXPECT_NEAR(k.derivative(r, 1.0), fd, 1e-7) << "r = " << r;
    }
  }
}

namespace {

// Velocity gradient of the field v = A x over a box, at every particle including the surface.
template <int Dim>
double correctedGradientError(bool correction) {
  const char* deck1 = R"(
problem: gradient
dimension: 1
end_time: 1 s
sph: {gradient_correction: CORR}
bodies:
  block: {material: {density: 1000 kg/m^3, elastic: {bulk_modulus: 1 GPa, shear_modulus: 1 GPa}, eos: {type: linear}, strength: {type: elastic}}, resolution: 0.1, box: {min: [0], max: [1]}}
)";
  const char* deck2 = R"(
problem: gradient
dimension: 2
end_time: 1 s
sph: {gradient_correction: CORR}
bodies:
  block: {material: {density: 1000 kg/m^3, elastic: {bulk_modulus: 1 GPa, shear_modulus: 1 GPa}, eos: {type: linear}, strength: {type: elastic}}, resolution: 0.1, box: {min: [0, 0], max: [1, 0.7]}}
)";
  const char* deck3 = R"(
problem: gradient
dimension: 3
end_time: 1 s
sph: {gradient_correction: CORR}
bodies:
  block: {material: {density: 1000 kg/m^3, elastic: {bulk_modulus: 1 GPa, shear_modulus: 1 GPa}, eos: {type: linear}, strength: {type: elastic}}, resolution: 0.1, box: {min: [0, 0, 0], max: [0.6, 0.5, 0.7]}}
)";
  std::string text = Dim == 1 ? deck1 : Dim == 2 ? deck2 : deck3;
  text.replace(text.find("CORR"), 4, correction ? "true" : "false");
  auto solver = buildSolver<Dim>(test::deckFromText(text));
  Mat<Dim> A;
  for (int a = 0; a < Dim; ++a)
    for (int b = 0; b < Dim; ++b) A(a, b) = 0.3 * (a + 1) - 0.7 * b + 0.1 * a * b;
  auto& p = solver.particles();
  for (std::size_t i = 0; i < p.x.size(); ++i) p.v[i] = A * p.x[i];
  solver.initialise();
  double worst = 0;
  for (std::size_t i = 0; i < p.nReal; ++i)
    worst = std::max(worst, (p.gradV[i] - A).norm() / A.norm());
  return worst;
}

}  // namespace

TEST(Kernel, CorrectedGradientIsExactForLinearFields) {
  EXPECT_LT(correctedGradientError<1>(true), 1e-10);
  EXPECT_LT(correctedGradientError<2>(true), 1e-10);
  EXPECT_LT(correctedGradientError<3>(true), 1e-10);
  // Without the correction the surface particles see a truncated kernel: the test can fail.
  EXPECT_GT(correctedGradientError<2>(false), 0.1);
}
