// SPDX-License-Identifier: Apache-2.0
// Penalty contact of the FEM solver (fem/solver.hpp): node to surface between bodies.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "fem/solver.hpp"

namespace shatter::fem {

namespace {

// The faces of a hexahedron with outward normals (counter-clockwise seen from outside).
constexpr int kFace[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                             {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};

// Cell key of a point: 21 bits per axis, offset to unsigned and clamped (a body that far out is
// not in contact with anything near the others anyway).
inline std::uint64_t cellKey(long ix, long iy, long iz) {
  auto c = [](long i) {
    return static_cast<std::uint64_t>(std::clamp(i, -(1L << 20), (1L << 20) - 1) + (1L << 20));
  };
  return c(ix) << 42 | c(iy) << 21 | c(iz);
}

}  // namespace

void Solver::refreshSurface() {
  // A face of a live element that no other live element shares is a surface face; each quad
  // becomes two triangles (a, b, c) and (a, c, d) with its outward orientation.
  std::map<std::array<int, 4>, std::pair<int, std::array<int, 4>>> faces;  // sorted -> count, quad
  for (std::size_t e = 0; e < hex_.size(); ++e) {
    if (eroded_[e]) continue;
    for (const auto& f : kFace) {
      std::array<int, 4> q{hex_[e][f[0]], hex_[e][f[1]], hex_[e][f[2]], hex_[e][f[3]]};
      std::array<int, 4> key = q;
      std::sort(key.begin(), key.end());
      auto [it, fresh] = faces.try_emplace(key, 0, q);
      ++it->second.first;
    }
  }
  surfaceTri_.clear();
  std::fill(surfaceNode_.begin(), surfaceNode_.end(), 0);
  for (const auto& [key, entry] : faces) {
    if (entry.first != 1) continue;
    const auto& q = entry.second;
    surfaceTri_.push_back({q[0], q[1], q[2]});
    surfaceTri_.push_back({q[0], q[2], q[3]});
    for (const int n : q) surfaceNode_[n] = 1;
  }
  surfaceNodes_.clear();
  for (std::size_t n = 0; n < x_.size(); ++n)
    if (surfaceNode_[n]) surfaceNodes_.push_back(static_cast<std::int32_t>(n));
  surfaceDirty_ = false;
}

void Solver::findContacts(double dt) {
  if (!contactActive_) return;
  if (surfaceDirty_) refreshSurface();
  // Cells as large as the largest surface triangle plus the deepest penetration looked for, so
  // a node's 27 cells hold every triangle it can be inside of.
  double extent = 0;
  for (const auto& t : surfaceTri_) {
    const Vec3 c = (x_[t[0]] + x_[t[1]] + x_[t[2]]) / 3.0;
    for (const int a : t) extent = std::max(extent, (x_[a] - c).norm());
  }
  const double depthMax = 0.5 * maxSize_;
  const double cell = extent + depthMax;
  cellTris_.resize(surfaceTri_.size());
  for (std::size_t k = 0; k < surfaceTri_.size(); ++k) {
    const auto& t = surfaceTri_[k];
    const Vec3 c = (x_[t[0]] + x_[t[1]] + x_[t[2]]) / 3.0;
    cellTris_[k] = {
        cellKey(std::lround(std::floor(c.x() / cell)), std::lround(std::floor(c.y() / cell)),
                std::lround(std::floor(c.z() / cell))),
        static_cast<std::int32_t>(k)};
  }
  std::sort(cellTris_.begin(), cellTris_.end());
  const auto ns = static_cast<std::int64_t>(surfaceNodes_.size());
  nodeContact_.assign(surfaceNodes_.size(), Contact{});
#pragma omp parallel for schedule(static)
  for (std::int64_t k = 0; k < ns; ++k) {
    const int n = surfaceNodes_[k];
    const Vec3& p = x_[n];
    const long ix = std::lround(std::floor(p.x() / cell)),
               iy = std::lround(std::floor(p.y() / cell)),
               iz = std::lround(std::floor(p.z() / cell));
    Contact best;
    double bestDepth = std::numeric_limits<double>::infinity();
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy)
        for (long dz = -1; dz <= 1; ++dz) {
          const std::uint64_t key = cellKey(ix + dx, iy + dy, iz + dz);
          auto it = std::lower_bound(cellTris_.begin(), cellTris_.end(),
                                     std::pair<std::uint64_t, std::int32_t>{key, -1});
          for (; it != cellTris_.end() && it->first == key; ++it) {
            const auto& t = surfaceTri_[it->second];
            if (nodeBody_[t[0]] == nodeBody_[n]) continue;  // no self-contact yet
            const Vec3 &a = x_[t[0]], &b = x_[t[1]], &c = x_[t[2]];
            Vec3 normal = (b - a).cross(c - a);
            const double twiceArea = normal.norm();
            if (!(twiceArea > 0)) continue;
            normal /= twiceArea;
            const double d = (p - a).dot(normal);  // < 0: behind the face, inside its body
            if (!(d < 0) || -d > depthMax || -d >= bestDepth) continue;
            // The node must have come through this face: at the start of the step it was in
            // front of it, or no deeper than its contact then (to 1 % of an element). Else a
            // node beside a body, behind the plane of one of its side faces, would be taken for
            // deep inside.
            const double before = ((p - dx_[n]) - (a - dx_[t[0]])).dot(normal);
            if (before < -(previousDepth_[n] + 0.01 * nodeSize_[n])) continue;
            // Barycentric coordinates of the projection.
            const Vec3 q = p - d * normal;
            const double wa = (b - q).cross(c - q).dot(normal) / twiceArea;
            const double wb = (c - q).cross(a - q).dot(normal) / twiceArea;
            const double wc = 1 - wa - wb;
            constexpr double kTol = -1e-9;
            if (wa < kTol || wb < kTol || wc < kTol) continue;
            bestDepth = -d;
            best = {n, it->second, Vec3(wa, wb, wc), normal, -d};
          }
        }
    nodeContact_[k] = best;
  }
  std::fill(previousDepth_.begin(), previousDepth_.end(), 0.0);
  for (const Contact& c : nodeContact_)
    if (c.node >= 0) previousDepth_[c.node] = c.depth;
  // Forces in node order (a fixed order on any number of threads).
  std::swap(fContact_, fContactOld_);
  std::fill(fContact_.begin(), fContact_.end(), Vec3::Zero());
  contacts_ = 0;
  // Gershgorin row sums of the springs' stiffness: a contact k (1, -w_a, -w_b, -w_c) (x) (...)
  // adds 2 k to its node's row and 2 k w to each face node's (sum w = 1); the time step uses them.
  std::fill(contactRow_.begin(), contactRow_.end(), 0.0);
  for (const Contact& c : nodeContact_) {
    if (c.node < 0) continue;
    const auto& t = surfaceTri_[c.tri];
    const double k = contactStiffness_[c.node] * contactSoftening_[nodeBody_[c.node]];
    Vec3 f = k * c.depth * c.normal;
    // Coulomb friction against the node's sliding over the face (the relative velocity at the
    // projection), no more than stops that sliding within the step: the force f on the node
    // and -w f on the face change the sliding speed by dt f (1 / m_n + sum w_j^2 / m_j).
    if (options_.contactFriction > 0) {
      Vec3 rel = v_[c.node];
      for (int j = 0; j < 3; ++j) rel -= c.weight[j] * v_[t[j]];
      const Vec3 slide = rel - rel.dot(c.normal) * c.normal;
      const double speed = slide.norm();
      if (speed > 0) {
        double ft = options_.contactFriction * k * c.depth;
        if (dt > 0) {
          double compliance = 1 / m_[c.node];
          for (int j = 0; j < 3; ++j) compliance += c.weight[j] * c.weight[j] / m_[t[j]];
          ft = std::min(ft, speed / (dt * compliance));
        }
        f -= ft / speed * slide;
      }
    }
    fContact_[c.node] += f;
    contactRow_[c.node] += 2 * k;
    for (int j = 0; j < 3; ++j) {
      fContact_[t[j]] -= c.weight[j] * f;
      contactRow_[t[j]] += 2 * k * c.weight[j];
    }
    ++contacts_;
  }
}

void Solver::findWalls(double time, double dt) {
  if (walls_.empty()) return;
  // Node order, one thread: the same forces and sums on any number of threads.
  std::swap(fWall_, fWallOld_);
  std::fill(wallForceNow_.begin(), wallForceNow_.end(), 0.0);
  for (std::size_t n = 0; n < x_.size(); ++n) {
    fWall_[n].setZero();
    wallRow_[n] = 0;
    for (std::size_t w = 0; w < walls_.size(); ++w) {
      const Wall& wall = walls_[w];
      // Height above the wall on the material's side; < 0 behind it.
      const double height = wall.side * (x_[n][wall.axis] - (wall.position + wall.velocity * time));
      // The spring enters the time step within an element of the wall: a node may reach it in
      // the coming step.
      if (height < nodeSize_[n]) wallRow_[n] += contactStiffness_[n];
      if (height >= 0) continue;
      const double push = -contactStiffness_[n] * height;  // N, along the material's side
      fWall_[n][wall.axis] += wall.side * push;
      wallForceNow_[w] += push;
      if (wall.friction > 0) {
        Vec3 slide = v_[n];  // the wall moves along its normal only
        slide[wall.axis] = 0;
        const double speed = slide.norm();
        if (speed == 0) continue;
        double f = wall.friction * push;
        if (dt > 0) f = std::min(f, m_[n] * speed / dt);
        fWall_[n] -= f / speed * slide;
      }
    }
  }
}

}  // namespace shatter::fem
