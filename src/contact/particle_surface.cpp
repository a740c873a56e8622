// SPDX-License-Identifier: Apache-2.0
#include "contact/particle_surface.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/phase_timer.hpp"
#include "geometry/cell_key.hpp"
#include "solver/friction.hpp"

namespace shatter {

namespace {

// perp(a, b) = (b, -a): the outward normal of an FEM boundary segment (fem/element.hpp).
inline Vec2 facetNormal(const std::array<Vec2, 2>& x) {
  const Vec2 e = x[1] - x[0];
  return Vec2(e[1], -e[0]);
}
inline Vec3 facetNormal(const std::array<Vec3, 3>& x) {
  return (x[1] - x[0]).cross(x[2] - x[0]);
}

// Barycentric weights of the point of a segment nearest to p.
inline Vec2 closestPoint(const Vec2& p, const std::array<Vec2, 2>& x) {
  const Vec2 e = x[1] - x[0];
  const double t = std::clamp((p - x[0]).dot(e) / e.squaredNorm(), 0.0, 1.0);
  return Vec2(1 - t, t);
}

// Barycentric weights of the point of a triangle nearest to p, by the Voronoi regions of its
// corners, edges and face (Ericson 2005, Real-Time Collision Detection, section 5.1.5).
inline Vec3 closestPoint(const Vec3& p, const std::array<Vec3, 3>& x) {
  const Vec3 ab = x[1] - x[0], ac = x[2] - x[0];
  const Vec3 ap = p - x[0];
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return Vec3(1, 0, 0);
  const Vec3 bp = p - x[1];
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return Vec3(0, 1, 0);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double v = d1 / (d1 - d3);
    return Vec3(1 - v, v, 0);
  }
  const Vec3 cp = p - x[2];
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return Vec3(0, 0, 1);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double w = d2 / (d2 - d6);
    return Vec3(1 - w, 0, w);
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return Vec3(0, 1 - w, w);
  }
  const double denom = 1 / (va + vb + vc);
  const double v = vb * denom, w = vc * denom;
  return Vec3(1 - v - w, v, w);
}

}  // namespace

template <int Dim>
ParticleSurfaceContact<Dim>::ParticleSurfaceContact(std::vector<int> particles,
                                                    std::vector<int> surfaces,
                                                    std::vector<double> bodyYoungs,
                                                    std::vector<double> bodyDensity,
                                                    Options options)
    : particles_(std::move(particles)),
      surfaces_(std::move(surfaces)),
      bodyYoungs_(std::move(bodyYoungs)),
      bodyDensity_(std::move(bodyDensity)),
      options_(options) {}

// The facets of every surface solver with their normals now (nodes[s]: solver s's points),
// the largest distance from a facet's centre to its nodes, and the facets' bounding box.
template <int Dim>
typename ParticleSurfaceContact<Dim>::FacetExtent ParticleSurfaceContact<Dim>::gatherFacets(
    const std::vector<BodySolver<Dim>*>& solvers, std::vector<PointView<Dim>>& nodes) {
  using V = Vec<Dim>;
  facets_.clear();
  nodeForce_.resize(surfaces_.size()), nodeRow_.resize(surfaces_.size());
  double extent = 0;  // the largest distance from a facet's centre to its nodes
  V lo = V::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (std::size_t s = 0; s < surfaces_.size(); ++s) {
    BodySolver<Dim>& solver = *solvers[surfaces_[s]];
    nodes[s] = solver.points();
    nodeForce_[s].assign(nodes[s].count, V::Zero());
    nodeRow_[s].assign(nodes[s].count, 0.0);
    const SurfaceView<Dim> surface = solver.surface();
    for (std::size_t f = 0; f < surface.count; ++f) {
      Facet facet;
      facet.solver = static_cast<int>(s);
      facet.node = surface.facet[f];
      std::array<V, Dim> x;
      V centre = V::Zero();
      for (int j = 0; j < Dim; ++j) centre += (x[j] = nodes[s].position(facet.node[j])) / Dim;
      const V normal = facetNormal(x);
      facet.measure = normal.norm();
      if (!(facet.measure > 0)) continue;  // degenerate: no plane to push out of
      facet.normal = normal / facet.measure;
      for (int j = 0; j < Dim; ++j) {
        extent = std::max(extent, (x[j] - centre).norm());
        lo = lo.cwiseMin(x[j]), hi = hi.cwiseMax(x[j]);
      }
      facets_.push_back(facet);
    }
  }
  return {extent, lo, hi};
}

// The facet that pushes particle i, if any: the nearest one whose plane it is in front of (the
// distance to its closest point) or behind within `behind` while over it (the depth), that it
// came through, with its spring; a released particle's radius shrunk so that its penetration
// grows by no more than its approach.
template <int Dim>
typename ParticleSurfaceContact<Dim>::Hit ParticleSurfaceContact<Dim>::nearestHit(
    const PointView<Dim>& p, std::size_t i, const std::vector<PointView<Dim>>& nodes, const Grid& g,
    double dt) const {
  using V = Vec<Dim>;
  const V x = p.position(i);
  if ((x.array() < g.boxLo.array()).any() || (x.array() > g.boxHi.array()).any()) return {};
  const double s = p.cellSize(i);
  const bool released = p.id[i] >= kReleasedIdBase;
  double r = 0.5 * s;
  if (released && !radius_.empty()) {
    const auto it = std::lower_bound(radius_.begin(), radius_.end(),
                                     std::pair<std::int64_t, double>{p.id[i], -1.0});
    if (it != radius_.end() && it->first == p.id[i]) r = it->second;
  }
  const V before = x - dt * p.velocity(i);  // the centre at the start of the step
  // How far behind its facet's plane its contact held it last step (0 if none), m.
  double held = 0;
  {
    const auto it = std::lower_bound(behind_.begin(), behind_.end(),
                                     std::pair<std::int64_t, double>{p.id[i], -1.0});
    if (it != behind_.end() && it->first == p.id[i]) held = it->second;
  }
  const auto [ix, iy, iz] = cellOf<Dim>(x, g.cell);
  // The facet nearest to the centre: the distance to its closest point in front of it, or
  // the depth behind its plane where the centre projects inside it.
  Hit best;
  best.d = std::numeric_limits<double>::infinity();
  double nearest = std::numeric_limits<double>::infinity();  // |best.d|
  const long zRange = Dim == 3 ? 1 : 0;
  for (long dx = -1; dx <= 1; ++dx)
    for (long dy = -1; dy <= 1; ++dy)
      for (long dz = -zRange; dz <= zRange; ++dz)
        cells_.forEach(cellKey(ix + dx, iy + dy, iz + dz), [&](std::int32_t facet) {
          const Facet& f = facets_[facet];
          const PointView<Dim>& q = nodes[f.solver];
          std::array<V, Dim> y;
          for (int j = 0; j < Dim; ++j) y[j] = q.position(f.node[j]);
          const double plane = (x - y[0]).dot(f.normal);
          if (plane > r + s || plane < -g.behind || std::abs(plane) >= nearest) return;
          const V w = closestPoint(x, y);
          V c = V::Zero();
          for (int j = 0; j < Dim; ++j) c += w[j] * y[j];
          const bool inside = (w.array() > 0).all();
          double d;
          V normal = f.normal;
          if (plane >= 0) {
            d = (x - c).norm();  // in front: to the closest point, on an edge or a corner
            if (d > 0 && !inside) normal = (x - c) / d;
          } else if (inside) {
            d = plane;  // behind the plane, over the facet
          } else {
            return;  // behind the plane beside the facet: a neighbouring facet's
          }
          if (d > r + s || std::abs(d) >= nearest) return;
          // It came through this facet: at the start of the step it was in front of the
          // facet's plane, or no deeper behind it than its contact held it then (to 1 % of
          // its spacing).
          const V aBefore = y[0] - dt * q.velocity(f.node[0]);
          if ((before - aBefore).dot(f.normal) < -(held + 0.01 * s)) return;
          nearest = std::abs(d);
          best.facet = facet, best.weight = w, best.d = d, best.r = r;
          best.normal = normal;
        });
  if (best.facet < 0) return {};
  if (released && best.d < r) {
    // Its penetration may grow from the last step's by no more than its approach to the
    // facet's nearest point within this step: the normal component of its velocity relative
    // to that point (sliding along the facet does not change d).
    double before = 0;
    const auto it = std::lower_bound(pressed_.begin(), pressed_.end(),
                                     std::pair<std::int64_t, double>{p.id[i], -1.0});
    if (it != pressed_.end() && it->first == p.id[i]) before = it->second;
    const PointView<Dim>& q = nodes[facets_[best.facet].solver];
    V rel = p.velocity(i);
    for (int j = 0; j < Dim; ++j) rel -= best.weight[j] * q.velocity(facets_[best.facet].node[j]);
    const double allowed = before + std::max(0.0, -rel.dot(best.normal)) * dt;
    if (r - best.d > allowed) best.r = best.d + allowed, best.shrunk = true;
  }
  const Facet& f = facets_[best.facet];
  const int bodyP = p.body(i), bodyF = nodes[f.solver].body(f.node[0]);
  const double E = std::min(bodyYoungs_[bodyP], bodyYoungs_[bodyF]);
  // m / (rho_0 s^2): s in 3D, 1 per metre in plane strain, the initial radius per radian.
  best.k = options_.penalty * E * p.m(i) / (bodyDensity_[bodyP] * s * s);
  return best;
}

template <int Dim>
void ParticleSurfaceContact<Dim>::apply(const std::vector<BodySolver<Dim>*>& solvers, double,
                                        double dt) {
  ScopedTimer timer(seconds_);  // on every way out
  using V = Vec<Dim>;
  potential_ = 0, maxRow_ = 0, contacts_ = 0;
  force_.setZero();

  // The facets of every surface solver, with their normals now; the largest facet's reach.
  std::vector<PointView<Dim>> nodes(surfaces_.size());
  const auto [extent, lo, hi] = gatherFacets(solvers, nodes);
  // Last step's springs whose facet has left the surface since (`lost`): the energy a spring
  // held and its particle's spring now no longer holds is eroded.
  const auto keyOf = [](const Facet& f) {
    std::array<std::int64_t, 4> key{f.solver, -1, -1, -1};
    for (int j = 0; j < Dim; ++j) key[1 + j] = f.node[j];
    return key;
  };
  std::vector<Spring> lost;
  if (!springs_.empty()) {
    std::vector<std::array<std::int64_t, 4>> present;
    present.reserve(facets_.size());
    for (const Facet& f : facets_) present.push_back(keyOf(f));
    std::sort(present.begin(), present.end());
    for (const Spring& sp : springs_)
      if (!std::binary_search(present.begin(), present.end(), sp.facet)) lost.push_back(sp);
    springs_.clear();
  }
  const auto lostSpring = [&](std::int64_t id) -> Spring* {
    const auto it = std::lower_bound(lost.begin(), lost.end(), id,
                                     [](const Spring& a, std::int64_t b) { return a.id < b; });
    return it != lost.end() && it->id == id ? &*it : nullptr;
  };
  // Released particles pressed into a facet at the end of this step, with their penetration.
  std::vector<std::pair<std::int64_t, double>> pressed;
  if (facets_.empty()) {
    for (const Spring& sp : lost) erodedSprings_ += sp.energy;
    pressed_.clear();
    return;
  }

  for (const int ps : particles_) {
    const PointView<Dim> p = solvers[ps]->points();
    const MotionView<Dim> motion = solvers[ps]->motion();
    double sMax = 0;
    for (std::size_t i = 0; i < p.count; ++i) sMax = std::max(sMax, p.cellSize(i));
    // Reach in front of a facet: the radius plus one spacing (the band whose springs enter the
    // step); behind it: half the larger of the facet and the particle.
    const double front = 1.5 * sMax, behind = std::max(extent, 0.5 * sMax);  // m
    const double cell = extent + std::max(front, behind);
    cells_.clear();
    for (std::size_t f = 0; f < facets_.size(); ++f) {
      V centre = V::Zero();
      for (int j = 0; j < Dim; ++j)
        centre += nodes[facets_[f].solver].position(facets_[f].node[j]) / Dim;
      const auto c = cellOf<Dim>(centre, cell);
      cells_.add(cellKey(c[0], c[1], c[2]), static_cast<std::int32_t>(f));
    }
    cells_.build();
    const Grid grid{cell, behind, lo - V::Constant(cell), hi + V::Constant(cell)};

    hits_.assign(p.count, Hit{});
    const auto n = static_cast<std::int64_t>(p.count);
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < n; ++i) hits_[i] = nearestHit(p, i, nodes, grid, dt);

    // Forces and springs in particle order: the same on any number of threads.
    behind_.clear();
    const std::size_t kept = radius_.size();
    for (std::size_t i = 0; i < p.count; ++i) {
      const Hit& h = hits_[i];
      if (h.facet < 0) continue;
      if (h.shrunk) radius_.emplace_back(p.id[i], h.r);
      if (p.id[i] >= kReleasedIdBase && h.d < h.r) pressed.emplace_back(p.id[i], h.r - h.d);
      const Facet& f = facets_[h.facet];
      maxRow_ = std::max(maxRow_, 2 * h.k / p.m(i));
      for (int j = 0; j < Dim; ++j) nodeRow_[f.solver][f.node[j]] += 2 * h.k * h.weight[j];
      const double penetration = h.r - h.d;
      if (penetration <= 0) continue;
      V force = h.k * penetration * h.normal;
      if (options_.friction > 0 || options_.damping > 0) {
        // Normal damping and Coulomb friction against the particle's sliding over the facet
        // (relative to the facet's velocity at the contact point).
        const PointView<Dim>& q = nodes[f.solver];
        V rel = p.velocity(i);
        double compliance = 1 / p.m(i);
        for (int j = 0; j < Dim; ++j) {
          rel -= h.weight[j] * q.velocity(f.node[j]);
          compliance += h.weight[j] * h.weight[j] / q.m(f.node[j]);
        }
        double limit = options_.friction * h.k * penetration;
        if (options_.damping > 0) {
          const NormalDamping n = dampedNormal(h.k * penetration, -rel.dot(h.normal), h.k,
                                               compliance, options_.damping);
          force = n.force * h.normal, limit = options_.friction * n.force;
          frictionWork_ += n.power * dt;  // dissipated over the step
        }
        if (options_.friction > 0) {
          const FrictionForce<Dim> friction =
              coulombFriction<Dim>(rel, h.normal, limit, dt, compliance);
          force += friction.force;
          frictionWork_ += friction.power * dt;
        }
      }
      for (int d = 0; d < Dim; ++d) motion.a[Dim * i + d] += force[d] / p.m(i);
      for (int j = 0; j < Dim; ++j) nodeForce_[f.solver][f.node[j]] -= h.weight[j] * force;
      force_ -= force;
      const double energy = 0.5 * h.k * penetration * penetration;
      potential_ += energy;
      springs_.push_back({p.id[i], energy, keyOf(f)});
      if (Spring* was = lostSpring(p.id[i]))
        erodedSprings_ += was->energy - energy, was->energy = 0;
      ++contacts_;
      if (h.d < 0) behind_.emplace_back(p.id[i], -h.d);
    }
    std::sort(behind_.begin(), behind_.end());
    // A shrunk radius replaces the one kept for that id (it is smaller).
    std::sort(radius_.begin() + static_cast<std::ptrdiff_t>(kept), radius_.end());
    std::inplace_merge(radius_.begin(), radius_.begin() + static_cast<std::ptrdiff_t>(kept),
                       radius_.end(),
                       [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<std::pair<std::int64_t, double>> merged;
    for (const auto& e : radius_)
      if (merged.empty() || merged.back().first != e.first)
        merged.push_back(e);
      else
        merged.back().second = std::min(merged.back().second, e.second);
    radius_ = std::move(merged);
  }
  for (const Spring& sp : lost) erodedSprings_ += sp.energy;  // no spring now
  std::sort(springs_.begin(), springs_.end(),
            [](const Spring& a, const Spring& b) { return a.id < b.id; });
  std::sort(pressed.begin(), pressed.end());
  pressed_ = std::move(pressed);
  for (std::size_t s = 0; s < surfaces_.size(); ++s) {
    const MotionView<Dim> motion = solvers[surfaces_[s]]->motion();
    for (std::size_t j = 0; j < nodes[s].count; ++j) {
      if (nodeRow_[s][j] == 0) continue;
      maxRow_ = std::max(maxRow_, nodeRow_[s][j] / motion.m[j]);
      for (int d = 0; d < Dim; ++d) motion.a[Dim * j + d] += nodeForce_[s][j][d] / motion.m[j];
    }
  }
}

template <int Dim>
double ParticleSurfaceContact<Dim>::stableStep() const {
  if (!(maxRow_ > 0)) return std::numeric_limits<double>::infinity();
  return options_.cfl * dampedStepFactor(options_.damping) * 2 / std::sqrt(maxRow_);
}

template <int Dim>
EnergyTerms ParticleSurfaceContact<Dim>::energy() const {
  EnergyTerms e;
  e.contact = (potential_ + frictionWork_) * fullBody();
  e.hasContact = true;
  e.eroded = erodedSprings_ * fullBody();  // the FEM side, which erodes, adds the column
  return e;
}

template <int Dim>
std::vector<std::pair<std::string, double>> ParticleSurfaceContact<Dim>::history() const {
  std::vector<std::pair<std::string, double>> h{{"contacts", static_cast<double>(contacts_)}};
  // Full-body force: per radian times 2 pi in an axisymmetric run (its radial part cancels
  // around the axis); per metre in plane strain.
  const std::string unit = Dim == 3 || options_.axisymmetric ? "N" : "N_per_m";
  for (int d = 0; d < Dim; ++d)
    h.emplace_back(std::string("force_") + "xyz"[d] + "_" + unit,
                   options_.axisymmetric && d == 0 ? 0.0 : force_[d] * fullBody());
  return h;
}

namespace {

using IdValues = std::vector<std::pair<std::int64_t, double>>;

// (id, value) pairs as the datasets contact/particle_surface_<name>_id and _<name>_<value>.
void putPairs(ArchiveWriter& out, const std::string& name, const std::string& value,
              const IdValues& pairs) {
  std::vector<std::int64_t> ids;
  std::vector<double> values;
  for (const auto& [id, v] : pairs) ids.push_back(id), values.push_back(v);
  out.put("contact/particle_surface_" + name + "_id", ids);
  out.put("contact/particle_surface_" + name + "_" + value, values);
}

// Reads what putPairs() wrote; refuses pairs not sorted by id or a value that `valid` refuses
// (`what` says what a valid value is).
template <class Valid>
IdValues getPairs(const ArchiveReader& in, const std::string& name, const std::string& value,
                  Valid valid, const std::string& what) {
  const std::string ids = "contact/particle_surface_" + name + "_id",
                    values = "contact/particle_surface_" + name + "_" + value;
  std::vector<std::int64_t> id;
  std::vector<double> v;
  in.get(ids, id);
  in.get(values, v);
  if (id.size() != v.size()) in.refuse("datasets " + ids + " and " + values + " differ in length");
  IdValues pairs;
  for (std::size_t k = 0; k < id.size(); ++k) {
    if (!valid(v[k])) in.refuse("dataset " + values + " holds a value that is not " + what);
    if (k > 0 && id[k] <= id[k - 1]) in.refuse("dataset " + ids + " is not sorted");
    pairs.emplace_back(id[k], v[k]);
  }
  return pairs;
}

}  // namespace

template <int Dim>
void ParticleSurfaceContact<Dim>::save(ArchiveWriter& out) const {
  std::vector<double> state{potential_, maxRow_, static_cast<double>(contacts_), frictionWork_,
                            erodedSprings_};
  for (int d = 0; d < Dim; ++d) state.push_back(force_[d]);
  out.put("contact/particle_surface", state);
  putPairs(out, "held", "depth", behind_);
  putPairs(out, "radius", "m", radius_);
  putPairs(out, "pressed", "depth", pressed_);
  IdValues energy;
  std::vector<std::int64_t> facet;
  for (const Spring& sp : springs_) {
    energy.emplace_back(sp.id, sp.energy);
    facet.insert(facet.end(), sp.facet.begin(), sp.facet.end());
  }
  putPairs(out, "spring", "energy", energy);
  out.put("contact/particle_surface_spring_facet", facet);
}

template <int Dim>
void ParticleSurfaceContact<Dim>::restore(const ArchiveReader& in) {
  std::vector<double> state;
  in.get("contact/particle_surface", state);
  if (state.size() != 5 + Dim)
    in.refuse("dataset contact/particle_surface holds " + std::to_string(state.size()) +
              " values, not " + std::to_string(5 + Dim));
  potential_ = state[0], maxRow_ = state[1];
  contacts_ = static_cast<std::size_t>(state[2]);
  frictionWork_ = state[3], erodedSprings_ = state[4];
  for (int d = 0; d < Dim; ++d) force_[d] = state[5 + d];
  const auto positive = [](double v) { return v > 0 && std::isfinite(v); };
  behind_ = getPairs(in, "held", "depth", positive, "a positive depth");
  radius_ = getPairs(
      in, "radius", "m", [](double v) { return std::isfinite(v); }, "a finite radius");
  pressed_ = getPairs(in, "pressed", "depth", positive, "a positive depth");
  const IdValues energy = getPairs(
      in, "spring", "energy", [](double v) { return v >= 0 && std::isfinite(v); },
      "a finite energy of zero or more");
  std::vector<std::int64_t> facet;
  in.get("contact/particle_surface_spring_facet", facet);
  if (facet.size() != 4 * energy.size())
    in.refuse("dataset contact/particle_surface_spring_facet holds " +
              std::to_string(facet.size()) + " values, not 4 per spring (" +
              std::to_string(energy.size()) + " springs)");
  springs_.clear();
  for (std::size_t k = 0; k < energy.size(); ++k) {
    Spring sp{energy[k].first, energy[k].second, {}};
    std::copy_n(facet.begin() + static_cast<std::ptrdiff_t>(4 * k), 4, sp.facet.begin());
    springs_.push_back(sp);
  }
}

template class ParticleSurfaceContact<2>;
template class ParticleSurfaceContact<3>;

}  // namespace shatter
