// SPDX-License-Identifier: Apache-2.0
// The kinematics and nodal forces of kLanes eight-node hexahedra at once, one element per lane
// of a vector type (GCC's vector extension: every operator acts lane by lane, in IEEE double
// arithmetic). Each lane performs the operations of the one-element functions in hex8.hpp,
// element.hpp (Element<3>) and the FEM solver's element loop, in the same order, so a lane's
// results equal theirs bit for bit (tests/unit/test_hex8_batch.cpp): batching changes no result.
#pragma once
#include <cmath>

#include "fem/hex8.hpp"

// The vectors never cross a function boundary that is not inlined: no ABI concern.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"

namespace shatter::fem::hex8 {

// One vector register of doubles: 8 with AVX-512, 4 with AVX, 2 with SSE2 (x86-64's baseline).
#if defined(__AVX512F__)
inline constexpr int kLanes = 8;
#elif defined(__AVX__)
inline constexpr int kLanes = 4;
#else
inline constexpr int kLanes = 2;
#endif
using Lanes = double __attribute__((vector_size(kLanes * sizeof(double))));
using Nodal = Lanes[8][3];  // a vector per node and lane

inline Lanes lanes(double a) {
  return Lanes{} + a;
}

// Lane-wise sqrt.
[[gnu::always_inline]] inline Lanes sqrtOf(Lanes a) {
  Lanes r;
  for (int l = 0; l < kLanes; ++l) r[l] = std::sqrt(a[l]);
  return r;
}

// dV/dx_a into B and V, as volumeGradients() lane by lane.
[[gnu::always_inline]] inline void volumeGradients(const Nodal& x, Nodal& B, Lanes& V) {
  Lanes c[24][3];
  for (int p = 0; p < 24; ++p) {
    const auto& xa = x[kPairs[p][0]];
    const auto& xb = x[kPairs[p][1]];
    c[p][0] = xa[1] * xb[2] - xa[2] * xb[1];
    c[p][1] = xa[2] * xb[0] - xa[0] * xb[2];
    c[p][2] = xa[0] * xb[1] - xa[1] * xb[0];
  }
  V = Lanes{};
  for (int a = 0; a < 8; ++a) {
    Lanes s[3] = {};
    for (int k = 0; k < 9; ++k) {
      const double sign = kTerms[a][k][1];  // +-1: an exact add or subtract
      for (int d = 0; d < 3; ++d) s[d] += sign * c[kTerms[a][k][0]][d];
    }
    for (int d = 0; d < 3; ++d) B[a][d] = s[d] * (1.0 / 12.0);
    V += x[a][0] * B[a][0] + x[a][1] * B[a][1] + x[a][2] * B[a][2];
  }
  V /= 3.0;
}

// L = sum_a v_a (x) B_a / V, as the element loop's sum.
[[gnu::always_inline]] inline void velocityGradient(const Nodal& v, const Nodal& B, const Lanes& V,
                                                    Lanes (&L)[3][3]) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) L[i][j] = Lanes{};
  for (int a = 0; a < 8; ++a)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) L[i][j] += v[a][i] * B[a][j];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) L[i][j] /= V;
}

// Element<3>::characteristicLength lane by lane: V / (half the largest facet's diagonal cross
// product).
template <class Facets>
[[gnu::always_inline]] inline void characteristicLength(const Nodal& x, const Lanes& V,
                                                        const Facets& facets, Lanes& le) {
  Lanes a = Lanes{};
  for (const auto& f : facets) {
    Lanes d1[3], d2[3];
    for (int d = 0; d < 3; ++d) d1[d] = x[f[2]][d] - x[f[0]][d], d2[d] = x[f[3]][d] - x[f[1]][d];
    const Lanes c0 = d1[1] * d2[2] - d1[2] * d2[1];
    const Lanes c1 = d1[2] * d2[0] - d1[0] * d2[2];
    const Lanes c2 = d1[0] * d2[1] - d1[1] * d2[0];
    const Lanes s = c0 * c0 + c1 * c1 + c2 * c2;
    a = a < s ? s : a;  // std::max(a, s)
  }
  le = V / (0.5 * sqrtOf(a));
}

// f_a = -sigma B_a.
[[gnu::always_inline]] inline void stressForces(const Lanes (&sigma)[3][3], const Nodal& B,
                                                Nodal& f) {
  for (int a = 0; a < 8; ++a)
    for (int i = 0; i < 3; ++i)
      f[a][i] = -(sigma[i][0] * B[a][0] + sigma[i][1] * B[a][1] + sigma[i][2] * B[a][2]);
}

// Flanagan-Belytschko hourglass forces added to f, as the element loop's: per mode the
// projected base vector gamma_a = Gamma_a - B_a . (sum_b Gamma_b x_b) / V, the mode's rate
// q = sum_a gamma_a v_a, and Q = scale q (viscous) or Q += dt scale q (stiffness, Q in and out
// through Qs[mode]); f_a -= gamma_a Q. work: per lane the work over the step; gammaMax: max
// |gamma|^2 over the modes.
[[gnu::always_inline]] inline void hourglassForces(const Nodal& x, const Nodal& v, const Nodal& B,
                                                   const Lanes& V, const Lanes& scale, double dt,
                                                   bool stiffness, Lanes (*Qs)[3], Nodal& f,
                                                   Lanes& work, Lanes& gammaMax) {
  Lanes hg[8][3] = {};
  work = Lanes{}, gammaMax = Lanes{};
  for (int al = 0; al < 4; ++al) {
    const auto& G = kGamma[al];
    Lanes gx[3] = {};
    for (int k = 0; k < 8; ++k)
      for (int d = 0; d < 3; ++d) gx[d] += G[k] * x[k][d];
    for (int d = 0; d < 3; ++d) gx[d] /= V;
    Lanes gamma[8], gamma2 = Lanes{}, qa[3] = {};
    for (int k = 0; k < 8; ++k) {
      gamma[k] = G[k] - (B[k][0] * gx[0] + B[k][1] * gx[1] + B[k][2] * gx[2]);
      for (int d = 0; d < 3; ++d) qa[d] += gamma[k] * v[k][d];
      gamma2 += gamma[k] * gamma[k];
    }
    gammaMax = gammaMax < gamma2 ? gamma2 : gammaMax;
    Lanes Q[3];
    if (stiffness) {
      Lanes old[3];
      for (int d = 0; d < 3; ++d) {
        old[d] = Qs[al][d];
        Qs[al][d] += dt * scale * qa[d];
        Q[d] = Qs[al][d];
      }
      work +=
          0.5 * dt * ((old[0] + Q[0]) * qa[0] + (old[1] + Q[1]) * qa[1] + (old[2] + Q[2]) * qa[2]);
    } else {
      for (int d = 0; d < 3; ++d) Q[d] = scale * qa[d];
      work += dt * (Q[0] * qa[0] + Q[1] * qa[1] + Q[2] * qa[2]);
    }
    for (int k = 0; k < 8; ++k)
      for (int d = 0; d < 3; ++d) hg[k][d] -= gamma[k] * Q[d];
  }
  for (int k = 0; k < 8; ++k)
    for (int d = 0; d < 3; ++d) f[k][d] += hg[k][d];
}

}  // namespace shatter::fem::hex8

#pragma GCC diagnostic pop
