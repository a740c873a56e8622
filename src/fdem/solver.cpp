// SPDX-License-Identifier: Apache-2.0
#include "fdem/solver.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <random>
#include <sstream>

#include "core/phase_timer.hpp"
#include "fdem/triangle.hpp"
#include "material/initial_state.hpp"

namespace shatter::fdem {

namespace {

// Gauss-Legendre points and weights on [0, 1] (weights sum to 1), by Newton's method on P_n.
void gaussLegendre(int n, std::vector<double>& s, std::vector<double>& w) {
  s.assign(n, 0.0), w.assign(n, 0.0);
  for (int i = 0; i < n; ++i) {
    double x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
    double dp = 0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
        p0 = p1, p1 = p2;
      }
      if (n == 1) p1 = x, p0 = 1;
      dp = n * (x * p1 - p0) / (x * x - 1);
      const double dx = p1 / dp;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    s[i] = 0.5 * (1 - x);
    w[i] = 1.0 / ((1 - x * x) * dp * dp);  // 2 / ((1 - x^2) P'^2) on [-1, 1], halved
  }
}

}  // namespace

Solver::Solver(const Options& options, std::vector<Material> materials,
               std::vector<std::string> bodyNames)
    : options_(options), materials_(std::move(materials)), bodyNames_(std::move(bodyNames)) {
  gaussLegendre(options_.integrationPoints, gaussS_, gaussW_);
}

double Solver::youngModulus(int material) const {
  const double K = materials_[material].bulkModulus(), G = materials_[material].shearModulus();
  return K > 0 || G > 0 ? 9 * K * G / (3 * K + G) : 0.0;
}

void Solver::addBody(const TriMesh& mesh, int body, int material, const VelocityField<2>& velocity,
                     double e0, double size) {
  const Material& mat = materials_[material];
  const bool jointed = mat.joints.has_value();
  const double E = youngModulus(material);
  int law = -1;
  if (jointed) {
    const double penalty = options_.jointPenalty * E / size;
    try {
      laws_.push_back(mat.joints->law(penalty, penalty));
    } catch (const std::invalid_argument& e) {
      throw InputError("body '" + bodyNames_[body] + "': " + e.what());
    }
    lawPenalty_.push_back(penalty);
    law = static_cast<int>(laws_.size()) - 1;
  }

  const std::size_t firstNode = x_.size();
  std::vector<int> shared(mesh.nodes.size(), -1);
  auto newNode = [&](const Vec2& x) {
    x_.push_back(x), v_.push_back(velocity.at(x)), a_.push_back(Vec2::Zero());
    m_.push_back(0.0), nodeSize_.push_back(size), nodeBody_.push_back(body);
    constraint_.push_back(0), held_.push_back(Vec2::Zero());
    vertex_.push_back(-1);
    return static_cast<int>(x_.size()) - 1;
  };
  const std::size_t firstTri = tri_.size();
  for (const auto& t : mesh.triangles) {
    std::array<int, 3> n;
    for (int k = 0; k < 3; ++k) {
      if (jointed) {
        n[k] = newNode(mesh.nodes[t[k]]);
      } else {
        if (shared[t[k]] < 0) shared[t[k]] = newNode(mesh.nodes[t[k]]);
        n[k] = shared[t[k]];
      }
      vertex_[n[k]] = vertexCount_ + t[k];
    }
    const double area = 0.5 * cross(x_[n[1]] - x_[n[0]], x_[n[2]] - x_[n[0]]);
    tri_.push_back(n);
    triMaterial_.push_back(material), triBody_.push_back(body);
    surface_.push_back(0);
    area0_.push_back(area), mass_.push_back(mat.rho0 * area), rho_.push_back(mat.rho0);
    size_.push_back(std::sqrt(2 * area)), omega2_.push_back(0.0);
    PointOrigin origin;
    origin.x.head<2>() = (x_[n[0]] + x_[n[1]] + x_[n[2]]) / 3;
    origin.cellSize = std::sqrt(area);
    origin.key = elementFlawKey(body, tri_.size() - 1 - firstTri);
    // No burn sources: an explosive is refused as an FDEM body (fdem/build.cpp).
    state_.push_back(initialPointState(mat, e0, origin, {}));
    for (int k = 0; k < 3; ++k) m_[n[k]] += mat.rho0 * area / 3;
  }
  (void)firstNode;
  vertexCount_ += static_cast<std::int64_t>(mesh.nodes.size());

  // Edges: an edge of one triangle is a boundary (a surface); of two, a joint when jointed.
  std::vector<std::pair<std::pair<int, int>, int>> edges;  // ((lo, hi) mesh nodes, 3 t + k)
  edges.reserve(3 * mesh.triangles.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.triangles[t][k], b = mesh.triangles[t][(k + 1) % 3];
      edges.push_back({{std::min(a, b), std::max(a, b)}, static_cast<int>(3 * t + k)});
    }
  std::sort(edges.begin(), edges.end());
  BodyMesh bm;
  bm.body = body;
  bm.mesh = mesh;
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j].first == edges[i].first) ++j;
    if (j - i > 2)
      throw InputError("body '" + bodyNames_[body] + "': mesh edge between nodes " +
                       std::to_string(edges[i].first.first) + " and " +
                       std::to_string(edges[i].first.second) + " belongs to " +
                       std::to_string(j - i) + " triangles (the mesh is not a manifold)");
    const int t1 = edges[i].second / 3, k1 = edges[i].second % 3;
    if (j - i == 1) {
      surface_[firstTri + t1] |= static_cast<std::uint8_t>(1u << k1);
    } else if (jointed) {
      const int t2 = edges[i + 1].second / 3, k2 = edges[i + 1].second % 3;
      Joint jt;
      const auto& T1 = tri_[firstTri + t1];
      const auto& T2 = tri_[firstTri + t2];
      jt.tri = {static_cast<int>(firstTri + t1), static_cast<int>(firstTri + t2)};
      jt.edge = {static_cast<std::uint8_t>(k1), static_cast<std::uint8_t>(k2)};
      // a1 -> b1 runs counter-clockwise on triangle 1; triangle 2 runs it the other way.
      jt.node = {T1[k1], T1[(k1 + 1) % 3], T2[(k2 + 1) % 3], T2[k2]};
      jt.law = law;
      jt.length0 = (x_[jt.node[1]] - x_[jt.node[0]]).norm();
      jt.penalty = lawPenalty_[law];
      bm.edgeJoint.push_back({edges[i].first, static_cast<int>(joint_.size())});
      joint_.push_back(jt);
    }
    i = j;
  }
  meshes_.push_back(std::move(bm));
}

void Solver::tie(int bodyA, int bodyB, const SourceLocation& where) {
  double size = std::numeric_limits<double>::infinity();
  for (std::size_t n = 0; n < x_.size(); ++n)
    if (nodeBody_[n] == bodyA || nodeBody_[n] == bodyB) size = std::min(size, nodeSize_[n]);
  const double tol = 1e-6 * size;
  // Surface faces of B by the cell of their midpoint.
  std::map<std::pair<long, long>, std::vector<std::pair<int, int>>> faces;  // cell -> (t, k)
  auto cellOf = [&](const Vec2& p) {
    return std::pair<long, long>{std::lround(p.x() / (1e-3 * size)),
                                 std::lround(p.y() / (1e-3 * size))};
  };
  for (std::size_t t = 0; t < tri_.size(); ++t)
    if (triBody_[t] == bodyB)
      for (int k = 0; k < 3; ++k)
        if (surface_[t] >> k & 1)
          faces[cellOf(0.5 * (x_[tri_[t][k]] + x_[tri_[t][(k + 1) % 3]]))].push_back(
              {static_cast<int>(t), k});
  int material = -1, materialB = -1;
  std::size_t tied = 0;
  std::map<std::int64_t, std::int64_t> sameVertex;  // B's vertex -> A's, for coincident nodes
  for (std::size_t t = 0; t < tri_.size(); ++t) {
    if (triBody_[t] != bodyA) continue;
    for (int k = 0; k < 3; ++k) {
      if (!(surface_[t] >> k & 1)) continue;
      const int a = tri_[t][k], b = tri_[t][(k + 1) % 3];
      const auto c = cellOf(0.5 * (x_[a] + x_[b]));
      bool found = false;
      for (long dx = -1; dx <= 1 && !found; ++dx)
        for (long dy = -1; dy <= 1 && !found; ++dy) {
          const auto it = faces.find({c.first + dx, c.second + dy});
          if (it == faces.end()) continue;
          for (const auto& [u, l] : it->second) {
            const int ua = tri_[u][l], ub = tri_[u][(l + 1) % 3];
            if ((x_[ua] - x_[b]).norm() > tol || (x_[ub] - x_[a]).norm() > tol) continue;
            Joint jt;
            jt.tri = {static_cast<int>(t), u};
            jt.edge = {static_cast<std::uint8_t>(k), static_cast<std::uint8_t>(l)};
            jt.node = {a, b, ub, ua};
            jt.law = -1;
            jt.length0 = (x_[b] - x_[a]).norm();
            material = triMaterial_[t], materialB = triMaterial_[u];
            jt.penalty = options_.jointPenalty *
                         std::min(youngModulus(material), youngModulus(materialB)) / size;
            joint_.push_back(jt);
            sameVertex[vertex_[ua]] = vertex_[b], sameVertex[vertex_[ub]] = vertex_[a];
            surface_[t] &= static_cast<std::uint8_t>(~(1u << k));
            surface_[u] &= static_cast<std::uint8_t>(~(1u << l));
            ++tied, found = true;
            break;
          }
        }
    }
  }
  for (std::size_t n = 0; n < x_.size(); ++n)
    if (nodeBody_[n] == bodyB)
      if (const auto it = sameVertex.find(vertex_[n]); it != sameVertex.end())
        vertex_[n] = it->second;
  if (tied == 0)
    throw InputError("bonded FDEM bodies '" + bodyNames_[bodyA] + "' and '" + bodyNames_[bodyB] +
                         "' share no face: their meshes must have coincident nodes along the "
                         "interface (the same element size and extent there)",
                     where);
}

void Solver::addPlane(int axis, double position, bool fixed) {
  for (std::size_t n = 0; n < x_.size(); ++n)
    if (std::abs(x_[n][axis] - position) < 1e-6 * nodeSize_[n])
      constraint_[n] |= fixed ? 3u : static_cast<std::uint8_t>(1u << axis);
}

void Solver::holdNode(std::size_t n, const Vec2& velocity, std::uint8_t mask) {
  constraint_[n] |= mask;
  for (int d = 0; d < 2; ++d)
    if (mask >> d & 1) held_[n][d] = velocity[d], v_[n][d] = velocity[d];
}

void Solver::finalise(std::int64_t firstId) {
  const std::size_t nn = x_.size();
  id_.resize(nn);
  for (std::size_t n = 0; n < nn; ++n) id_[n] = firstId + static_cast<std::int64_t>(n);
  dx_.assign(nn, Vec2::Zero());
  fJoint_.assign(nn, Vec2::Zero()), fContact_.assign(nn, Vec2::Zero());
  fJointOld_.assign(nn, Vec2::Zero()), fContactOld_.assign(nn, Vec2::Zero());
  nodeRho_.assign(nn, 0.0), nodeDamage_.assign(nn, 0.0);
  triDamage_.assign(tri_.size(), 0.0);
  triForce_.assign(tri_.size(), {Vec2::Zero(), Vec2::Zero(), Vec2::Zero()});
  bad_.assign(tri_.size(), 0);
  jointDamage_.resize(joint_.size() * gaussS_.size(), 0.0);
  jointSlip_.assign(joint_.size() * gaussS_.size(), 0.0);
  jointMaxDamage_.assign(joint_.size(), 0.0);
  broken_.resize(joint_.size(), 0);
  jointForce_.assign(joint_.size(), {Vec2::Zero(), Vec2::Zero(), Vec2::Zero(), Vec2::Zero()});

  auto csr = [&](std::vector<std::int32_t>& offsets, std::vector<std::int32_t>& entries,
                 std::size_t items, int per, auto nodeOf) {
    offsets.assign(nn + 1, 0);
    for (std::size_t i = 0; i < items; ++i)
      for (int k = 0; k < per; ++k) ++offsets[nodeOf(i, k) + 1];
    for (std::size_t n = 0; n < nn; ++n) offsets[n + 1] += offsets[n];
    entries.assign(offsets[nn], 0);
    std::vector<std::int32_t> fill(offsets.begin(), offsets.end() - 1);
    for (std::size_t i = 0; i < items; ++i)  // items in order: a fixed gather order
      for (int k = 0; k < per; ++k)
        entries[fill[nodeOf(i, k)]++] = static_cast<std::int32_t>(per * i + k);
  };
  triJoint_.assign(3 * tri_.size(), -1);
  for (std::size_t j = 0; j < joint_.size(); ++j)
    for (int side = 0; side < 2; ++side)
      triJoint_[3 * joint_[j].tri[side] + joint_[j].edge[side]] = static_cast<std::int32_t>(j);
  csr(triOffsets_, triEntries_, tri_.size(), 3, [&](std::size_t t, int k) { return tri_[t][k]; });
  csr(jointOffsets_, jointEntries_, joint_.size(), 4,
      [&](std::size_t j, int k) { return joint_[j].node[k]; });

  // Stiffness bound of each node's joint springs (Gershgorin row sums): p L for each joint it is
  // on. The contact springs are added on the surface nodes by refreshSurface.
  jointStiffness_.assign(nn, 0.0);
  for (const auto& j : joint_)
    for (int k = 0; k < 4; ++k) jointStiffness_[j.node[k]] += j.penalty * j.length0;
  threadContacts_.assign(static_cast<std::size_t>(omp_get_max_threads()), {});
  refreshSurface();
}

void Solver::initialise() {
  triangleForces(0.0, 0.0);
  jointForces();
  findContacts(0.0);
  gatherForces();
  const auto nn = static_cast<std::int64_t>(x_.size());
  int wrong = 0;
#pragma omp parallel for schedule(static) reduction(| : wrong)
  for (std::int64_t n = 0; n < nn; ++n) wrong |= !std::isfinite(x_[n].sum() + v_[n].sum());
  checkState(0.0, wrong != 0);
}

void Solver::drift(double dt) {
  ScopedTimer timer(times_.integration);
  const auto n = static_cast<std::int64_t>(x_.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    v_[i] += 0.5 * dt * a_[i];
    if (constraint_[i] & 1) v_[i].x() = held_[i].x();
    if (constraint_[i] & 2) v_[i].y() = held_[i].y();
    dx_[i] = dt * v_[i];
    x_[i] += dx_[i];
  }
}

void Solver::evaluate(double time, double dt) {
  {
    ScopedTimer timer(times_.elements);
    triangleForces(time, dt);
  }
  {
    ScopedTimer timer(times_.joints);
    jointForces();
  }
  {
    ScopedTimer timer(times_.contact);
    findContacts(dt);
  }
  ScopedTimer timer(times_.integration);
  gatherForces();
}

void Solver::kick(double time, double dt) {
  ScopedTimer timer(times_.integration);
  const auto n = static_cast<std::int64_t>(x_.size());
  int wrong = 0;
#pragma omp parallel for schedule(static) reduction(| : wrong)
  for (std::int64_t i = 0; i < n; ++i) {
    v_[i] += 0.5 * dt * a_[i];
    if (constraint_[i] & 1) v_[i].x() = held_[i].x();
    if (constraint_[i] & 2) v_[i].y() = held_[i].y();
    wrong |= !std::isfinite(x_[i].sum() + v_[i].sum());
  }
  checkState(time, wrong != 0);
}

void Solver::triangleForces(double time, double dt) {
  const auto nt = static_cast<std::int64_t>(tri_.size());
  const double damping = options_.damping;
#pragma omp parallel for schedule(static)
  for (std::int64_t t = 0; t < nt; ++t) {
    const auto& n = tri_[t];
    const Material& mat = materials_[triMaterial_[t]];
    PointState& s = state_[t];
    // Velocity gradient at the mid-step configuration.
    std::array<Vec2, 3> g;
    Vec2 xm[3];
    for (int k = 0; k < 3; ++k) xm[k] = x_[n[k]] - 0.5 * dt * v_[n[k]];
    const double areaMid = shapeGradients(xm[0], xm[1], xm[2], g);
    std::array<Vec2, 3> gEnd;
    const double area = shapeGradients(x_[n[0]], x_[n[1]], x_[n[2]], gEnd);
    if (!(area > 0) || !(areaMid > 0)) {
      bad_[t] = 1;
      triForce_[t] = {Vec2::Zero(), Vec2::Zero(), Vec2::Zero()};
      continue;
    }
    Mat<2> L = Mat<2>::Zero();
    for (int k = 0; k < 3; ++k) L += v_[n[k]] * g[k].transpose();
    const double rhoMid = mat.rho0 * area0_[t] / areaMid;
    rho_[t] = mat.rho0 * area0_[t] / area;
    PointKinematics kin;
    kin.D = embed3<2>(0.5 * (L + L.transpose()));
    kin.W = embed3<2>(0.5 * (L - L.transpose()));
    // dF = I + sum_a (x_a^{n+1} - x_a^n) (x) grad_n N_a, the start-of-step gradients.
    if (dt > 0) {
      std::array<Vec2, 3> gStart;
      Vec2 xs[3];
      for (int k = 0; k < 3; ++k) xs[k] = x_[n[k]] - dt * v_[n[k]];
      shapeGradients(xs[0], xs[1], xs[2], gStart);
      Mat<2> dF = Mat<2>::Identity();
      for (int k = 0; k < 3; ++k) dF += (dt * v_[n[k]]) * gStart[k].transpose();
      kin.dF.topLeftCorner<2, 2>() = dF;
    }
    kin.rho = rho_[t];
    kin.dt = dt;
    kin.h = size_[t];
    kin.time = time;
    const Mat3 sigmaOld = s.sigma();
    const double eOld = s.e;
    const double powerOld = (sigmaOld.cwiseProduct(kin.D)).sum() / rhoMid;
    s.e = eOld + dt * powerOld;  // predictor for an energy-dependent EOS
    mat.update(kin, s);
    Mat3 sigma = s.sigma();
    const double c = mat.soundSpeed(rho_[t], s);
    double heating = 0;
    if (damping > 0) {
      const Mat3 viscous = damping * rho_[t] * c * size_[t] * kin.D;
      heating = (viscous.cwiseProduct(kin.D)).sum() / rhoMid;
      sigma += viscous;
    }
    s.e = eOld + 0.5 * dt * (powerOld + (s.sigma().cwiseProduct(kin.D)).sum() / rhoMid) +
          dt * heating;
    if (!std::isfinite(sigma.sum()) || !std::isfinite(s.e)) bad_[t] = 2;
    triDamage_[t] = s.damage;
    const Mat<2> sig2 = sigma.topLeftCorner<2, 2>();
    for (int k = 0; k < 3; ++k) triForce_[t][k] = -area * (sig2 * gEnd[k]);
    double longest = 0;
    for (int k = 0; k < 3; ++k)
      longest = std::max(longest, (x_[n[(k + 1) % 3]] - x_[n[k]]).squaredNorm());
    const double altitude = 2 * area / std::sqrt(longest);
    const double cEff = c * (1 + damping);
    omega2_[t] = 4 * cEff * cEff / (altitude * altitude);
  }
}

void Solver::gatherForces() {
  const auto nn = static_cast<std::int64_t>(x_.size());
  // After the swap fContact_ holds zeros: the last gather cleared the step before last's.
  std::swap(fContact_, fContactOld_);
  for (const auto& c : contacts_) {  // in node order: the same on any number of threads
    fContact_[c.node] += c.force;
    fContact_[c.a] -= (1 - c.s) * c.force;
    fContact_[c.b] -= c.s * c.force;
  }
  std::swap(fJoint_, fJointOld_);
  // Forces, and the published density and damage (the largest of the node's triangles and
  // joints), gathered in the fixed order of the lists; in the same pass, the work on joints and
  // contacts over the step (trapezoidal), summed over fixed blocks of nodes and added in block
  // order, so the total does not depend on the thread count.
  constexpr std::int64_t kBlock = 4096;
  const std::int64_t blocks = (nn + kBlock - 1) / kBlock;
  blockSums_.assign(2 * static_cast<std::size_t>(blocks), 0.0);
#pragma omp parallel for schedule(static)
  for (std::int64_t b = 0; b < blocks; ++b) {
    double jw = 0, cw = 0;
    for (std::int64_t i = b * kBlock; i < std::min(nn, (b + 1) * kBlock); ++i) {
      Vec2 fj = Vec2::Zero();
      double damage = 0;
      for (std::int32_t e = jointOffsets_[i]; e < jointOffsets_[i + 1]; ++e) {
        const std::int32_t j = jointEntries_[e] / 4;
        fj += jointForce_[j][jointEntries_[e] % 4];
        damage = std::max(damage, jointMaxDamage_[j]);
      }
      fJoint_[i] = fj;
      Vec2 f = fj + fContact_[i];
      for (std::int32_t e = triOffsets_[i]; e < triOffsets_[i + 1]; ++e) {
        const std::int32_t t = triEntries_[e] / 3;
        f += triForce_[t][triEntries_[e] % 3];
        damage = std::max(damage, triDamage_[t]);
      }
      nodeRho_[i] = rho_[triEntries_[triOffsets_[i]] / 3];
      nodeDamage_[i] = damage;
      a_[i] = f / m_[i];
      if (constraint_[i] & 1) a_[i].x() = 0;
      if (constraint_[i] & 2) a_[i].y() = 0;
      jw -= 0.5 * (fJointOld_[i] + fj).dot(dx_[i]);
      cw -= 0.5 * (fContactOld_[i] + fContact_[i]).dot(dx_[i]);
      fContactOld_[i] = Vec2::Zero();  // the next step's fContact_, ready for its contacts
    }
    blockSums_[2 * b] = jw, blockSums_[2 * b + 1] = cw;
  }
  for (std::int64_t b = 0; b < blocks; ++b)
    jointWork_ += blockSums_[2 * b], contactWork_ += blockSums_[2 * b + 1];
}

void Solver::publishNodes() {
  const auto nn = static_cast<std::int64_t>(x_.size());
  const auto nj = static_cast<std::int64_t>(joint_.size());
  const int ng = static_cast<int>(gaussS_.size());
  for (std::int64_t j = 0; j < nj; ++j) {
    double d = 0;
    if (joint_[j].law >= 0)
      for (int q = 0; q < ng; ++q) d = std::max(d, jointDamage_[j * ng + q]);
    jointMaxDamage_[j] = d;
  }
  for (std::size_t t = 0; t < tri_.size(); ++t) triDamage_[t] = state_[t].damage;
  for (std::int64_t i = 0; i < nn; ++i) {
    double damage = 0;
    for (std::int32_t e = jointOffsets_[i]; e < jointOffsets_[i + 1]; ++e)
      damage = std::max(damage, jointMaxDamage_[jointEntries_[e] / 4]);
    for (std::int32_t e = triOffsets_[i]; e < triOffsets_[i + 1]; ++e)
      damage = std::max(damage, triDamage_[triEntries_[e] / 3]);
    nodeRho_[i] = rho_[triEntries_[triOffsets_[i]] / 3];
    nodeDamage_[i] = damage;
  }
}

void Solver::checkState(double time, bool nodesWrong) const {
  // A parallel scan for anything wrong; the serial search below names the first.
  const auto nt = static_cast<std::int64_t>(tri_.size());
  int wrong = nodesWrong;
#pragma omp parallel for schedule(static) reduction(| : wrong)
  for (std::int64_t t = 0; t < nt; ++t) wrong |= bad_[t] != 0;
  if (!wrong) return;
  for (std::size_t t = 0; t < tri_.size(); ++t)
    if (bad_[t]) {
      std::ostringstream msg;
      const Vec2 c = (x_[tri_[t][0]] + x_[tri_[t][1]] + x_[tri_[t][2]]) / 3.0;
      msg << "body '" << bodyNames_[triBody_[t]] << "', triangle " << t << " at (" << c.x() << ", "
          << c.y() << ") m: "
          << (bad_[t] == 1 ? "area <= 0 (the element inverted)" : "stress or energy not finite")
          << " at t = " << time << " s";
      throw InstabilityError(msg.str());
    }
  for (std::size_t n = 0; n < x_.size(); ++n)
    if (!std::isfinite(x_[n].sum()) || !std::isfinite(v_[n].sum())) {
      std::ostringstream msg;
      msg << "body '" << bodyNames_[nodeBody_[n]] << "', node " << id_[n]
          << ": position or velocity not finite at t = " << time << " s";
      throw InstabilityError(msg.str());
    }
}

double Solver::stableStep() const {
  double w = 0;
  const auto nt = static_cast<std::int64_t>(tri_.size());
#pragma omp parallel for schedule(static) reduction(max : w)
  for (std::int64_t t = 0; t < nt; ++t) {
    double spring = 0;
    for (int k = 0; k < 3; ++k)
      spring = std::max(spring, nodeStiffness_[tri_[t][k]] / m_[tri_[t][k]]);
    w = std::max(w, omega2_[t] + spring);
  }
  return w > 0 ? options_.cfl * 2.0 / std::sqrt(w) : std::numeric_limits<double>::infinity();
}

// stableStep's bound with the triangle that sets it and the larger term of its frequency.
StepLimit Solver::stepLimit() const {
  double w = 0;
  std::size_t at = 0;
  bool springs = false;
  for (std::size_t t = 0; t < tri_.size(); ++t) {
    double spring = 0;
    for (int k = 0; k < 3; ++k)
      spring = std::max(spring, nodeStiffness_[tri_[t][k]] / m_[tri_[t][k]]);
    if (omega2_[t] + spring > w) w = omega2_[t] + spring, at = t, springs = spring > omega2_[t];
  }
  StepLimit l;
  if (!(w > 0)) return l;
  l.dt = options_.cfl * 2.0 / std::sqrt(w);
  l.cause = springs ? "joint and contact springs" : "triangle wave speed";
  l.body = triBody_[at], l.id = static_cast<std::int64_t>(at);
  for (const int a : tri_[at]) l.x.head<2>() += x_[a] / 3.0;
  return l;
}

}  // namespace shatter::fdem
