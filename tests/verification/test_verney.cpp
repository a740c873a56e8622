// SPDX-License-Identifier: Apache-2.0
// The Verney implosion (Verney 1968; Howell & Ball 2002, J. Comput. Phys. 175, 128, sect. 5.3;
// Kamm et al. 2008, LA-14379): a thick shell of rigid-perfectly-plastic, incompressible material
// collapses under its own inward velocity until plastic work has taken all its kinetic energy.
// Here the cylindrical shell in plane strain, a quarter of it in SPH.
//
// Incompressible radial flow with inner radius a(t): v = a a' / r, and b^2 - a^2 = b0^2 - a0^2
// for the outer radius b. Per unit length the kinetic energy is K = pi rho a^2 a'^2 ln(b / a).
// The strain rates are -+a a' / r^2 (radial, hoop) and 0 (axial), so the von Mises equivalent
// rate is (2 / sqrt 3) |a a'| / r^2 and the plastic power (2 pi / sqrt 3) ... integrates to
// (4 pi / sqrt 3) Y |a a'| ln(b / a). dK / da = (4 pi / sqrt 3) Y a ln(b / a), so the shell
// stops at the a_f with
//   rho a0^2 u0^2 ln(b0 / a0) = (4 / sqrt 3) Y [G(a0^2) - G(a_f^2)],
//   G(s) = (s ln(1 + C / s) + C ln(s + C)) / 4,  C = b0^2 - a0^2,
// u0 the initial inward speed of the inner surface (the integral of a ln(b / a) da, with s = a^2).
// Steel-like elasticity (K = 160 GPa, G = 80 GPa) makes the shell nearly rigid and
// incompressible: its elastic energy at yield, Y^2 / (6 G) per volume, is 0.2 % of the kinetic.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "support/deck.hpp"

using namespace shatter;

namespace {

constexpr double kRho = 7850, kYield = 300e6, kA0 = 10e-3, kB0 = 15e-3, kU0 = 180;

// The analytic final inner radius, by bisection of the energy balance above.
double verneyFinalRadius() {
  const double C = kB0 * kB0 - kA0 * kA0;
  const auto G = [&](double s) { return 0.25 * (s * std::log1p(C / s) + C * std::log(s + C)); };
  const double kinetic = kRho * kA0 * kA0 * kU0 * kU0 * std::log(kB0 / kA0);
  const auto residual = [&](double a) {
    return 4 / std::sqrt(3.0) * kYield * (G(kA0 * kA0) - G(a * a)) - kinetic;
  };
  double lo = 1e-6 * kA0, hi = kA0;  // residual(lo) > 0 > residual(hi) when the shell stops
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (residual(mid) > 0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

struct Collapse {
  double finalRadius = 0;     // least inner radius reached, m
  double energyError = 0;     // of kinetic + internal at the end
  double plasticShare = 0;    // plastic work over the initial kinetic energy
  double viscousShare = 0;    // viscous heating over the initial kinetic energy
  double hourglassShare = 0;  // total-Lagrangian: hourglass work over the initial kinetic energy
  std::size_t particles = 0;
};

Collapse collapse(const std::string& resolution, const std::string& sph) {
  Config cfg = test::deckFromText(R"(
problem: verney-cylinder
dimension: 2
end_time: 80 us
bodies:
  shell:
    material:
      density: 7850 kg/m^3
      elastic: {bulk_modulus: 160 GPa, shear_modulus: 80 GPa}
      eos: {type: linear}
      strength: {type: von-mises, yield_stress: 300 MPa}
    resolution: )" + resolution + R"(
    sphere: {center: [0, 0], radius: 15 mm, inner_radius: 10 mm}
boundaries:
  - {type: symmetry, plane: x = 0}
  - {type: symmetry, plane: y = 0}
sph: )" + sph + "\n");
  auto solver = buildSolver<2>(cfg);
  auto& p = solver.particles();
  // The incompressible initial field v = -u0 a0 / r (radial), and the inner layer of particles
  // (within a spacing of the inner surface), by id (the solver reorders its particles), whose
  // motion measures the inner radius.
  const double dx = p.spacing[0];
  std::vector<double> r0Squared;  // by particle id; < 0: not in the inner layer
  for (std::size_t i = 0; i < p.nReal; ++i) {
    const double r2 = p.x[i].squaredNorm();
    p.v[i] = p.vStar[i] = -kU0 * kA0 / r2 * p.x[i];
    const auto id = static_cast<std::size_t>(p.id[i]);
    if (r0Squared.size() <= id) r0Squared.resize(id + 1, -1.0);
    if (std::sqrt(r2) < kA0 + dx) r0Squared[id] = r2;
  }
  solver.initialise();
  // In incompressible radial flow a particle that started at r0 is at r with
  // r^2 - a^2 = r0^2 - a0^2: each inner particle gives the inner radius.
  const auto innerRadius = [&] {
    double sum = 0;
    int n = 0;
    for (std::size_t i = 0; i < p.nReal; ++i) {
      const double r0 = r0Squared[static_cast<std::size_t>(p.id[i])];
      if (r0 < 0) continue;
      sum += std::sqrt(std::max(p.x[i].squaredNorm() - r0 + kA0 * kA0, 0.0));
      ++n;
    }
    return sum / n;
  };
  const auto t0 = solver.totals();
  const double e0 = t0.kinetic + t0.internal;
  Collapse c;
  c.finalRadius = kA0;
  c.particles = p.nReal;
  while (solver.time() < 80e-6) {
    solver.step();
    c.finalRadius = std::min(c.finalRadius, innerRadius());
    if (solver.totals().kinetic < 1e-3 * t0.kinetic) break;  // stopped
  }
  const auto t = solver.totals();
  const double hourglass = solver.budgets().hourglassWork;
  c.energyError = std::abs(t.kinetic + t.internal + hourglass - e0) / e0;
  c.hourglassShare = hourglass / t0.kinetic;
  c.plasticShare = solver.budgets().plasticWork / t0.kinetic;
  c.viscousShare = solver.budgets().viscousWork / t0.kinetic;
  return c;
}

}  // namespace

// With Balsara's limiter and the corrected gradient the shell stops within 2 % of the analytic
// radius. The plain viscosity acts on this shear flow (closing pairs, no compression) and stops
// the shell short; its error falls with the spacing. Without the gradient correction the free
// surfaces' truncated kernels under-read the strain rate where the plastic work concentrates
// (half of it at the inner surface), and both miss: plain +2.9 %, Balsara -2.3 % at 0.25 mm.
// At 0.125 mm (not run here: 25 s each) the plain series goes on converging (+6.1, +3.6, +2.1 %
// at 0.5, 0.25, 0.125 mm), while the limited one turns back (-1.0, -0.6, -1.9 %): with little
// viscosity the plastic flow localises in bands along the lattice's diagonals, and the shell's
// inner surface no longer moves as one (README, the Verney implosion).
TEST(Verney, CylindricalShellStopsWithinTwoPercentOfTheAnalyticRadius) {
  const double exact = verneyFinalRadius();
  const auto run = [&](const char* res, const char* sph) {
    const Collapse c = collapse(res, sph);
    std::printf(
        "Verney cylinder, sph %s, dx %s (%zu particles): a_f %.4f mm (exact %.4f, %+.2f %%), "
        "plastic work %.1f %%, viscous heating %.1f %% of the kinetic energy, energy error "
        "%.1e\n",
        sph, res, c.particles, 1e3 * c.finalRadius, 1e3 * exact, 100 * (c.finalRadius / exact - 1),
        100 * c.plasticShare, 100 * c.viscousShare, c.energyError);
    EXPECT_LT(c.energyError, 1e-4);
    // The kinetic energy went into plastic work and viscous heating (the elastic energy,
    // Y^2 / (6 G) per volume, is 0.2 %), up to the gradient correction's own error: its rate
    // is not the dual of the pair forces, so the plastic work it gives and the work the forces
    // did differ by O(dx).
    return std::pair{c.finalRadius / exact - 1, c.plasticShare + c.viscousShare - 1};
  };
  const char* limited = "{shear_limiter: balsara, gradient_correction: true}";
  const auto [coarse, coarseBudget] = run("0.5 mm", limited);
  const auto [fine, fineBudget] = run("0.25 mm", limited);
  EXPECT_NEAR(fine, 0.0, 0.02);
  EXPECT_NEAR(coarse, 0.0, 0.02);
  EXPECT_LT(std::abs(fineBudget), 0.5 * std::abs(coarseBudget));
  EXPECT_LT(std::abs(fineBudget), 0.01);
  const double plainCoarse = run("0.5 mm", "{gradient_correction: true}").first;
  const double plainFine = run("0.25 mm", "{gradient_correction: true}").first;
  EXPECT_GT(plainFine, 0.0);                 // stopped short by the viscosity
  EXPECT_LT(plainFine, 0.75 * plainCoarse);  // and closer at the finer spacing (first order: 0.5)
}

// The total-Lagrangian formulation (sph: {formulation: total-lagrangian}) keeps its reference
// neighbours, so the flow cannot band along the lattice, and with Balsara's limiter it converges
// to the analytic radius: +1.91, +0.74, +0.20 % at 0.5, 0.25, 0.125 mm (the last not run here:
// a minute). The hourglass control takes 1.6 % and 0.6 % of the energy at the two spacings run
// here, the viscosity 3.3 % and 1.4 %. Without hourglass control (hourglass: 0) the series is
// -1.37, -0.81, -0.70 %; with hourglass: 1, +5.65, +2.31, +0.68 % (README, the Verney
// implosion).
TEST(Verney, TotalLagrangianShellConvergesToTheAnalyticRadius) {
  const double exact = verneyFinalRadius();
  const auto run = [&](const char* res) {
    const char* sph = "{formulation: total-lagrangian, shear_limiter: balsara}";
    const Collapse c = collapse(res, sph);
    std::printf(
        "Verney cylinder, sph %s, dx %s (%zu particles): a_f %.4f mm (exact %.4f, %+.2f %%), "
        "plastic work %.1f %%, viscous heating %.1f %%, hourglass work %.1f %% of the kinetic "
        "energy, energy error %.1e\n",
        sph, res, c.particles, 1e3 * c.finalRadius, 1e3 * exact, 100 * (c.finalRadius / exact - 1),
        100 * c.plasticShare, 100 * c.viscousShare, 100 * c.hourglassShare, c.energyError);
    EXPECT_LT(c.energyError, 1e-4);  // kinetic + internal + hourglass work
    return c.finalRadius / exact - 1;
  };
  const double coarse = run("0.5 mm"), fine = run("0.25 mm");
  EXPECT_NEAR(coarse, 0.0, 0.02);
  EXPECT_NEAR(fine, 0.0, 0.02);
  EXPECT_LT(std::abs(fine), 0.5 * std::abs(coarse));  // first order or better
}
