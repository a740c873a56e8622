// SPDX-License-Identifier: Apache-2.0
#include "fem/solver.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include "fem/hex8.hpp"

namespace shatter::fem {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// The largest face area of the hexahedron (half the norm of the cross product of its diagonals).
inline double largestFace(const Vec3 (&x)[8]) {
  constexpr int kFace[6][4] = {{0, 1, 2, 3}, {4, 5, 6, 7}, {0, 1, 5, 4},
                               {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  double a = 0;
  for (const auto& f : kFace)
    a = std::max(a, (x[f[2]] - x[f[0]]).cross(x[f[3]] - x[f[1]]).squaredNorm());
  return 0.5 * std::sqrt(a);
}

// Eigen's vectors are not zeroed by default construction: the zero forces of an element, spelled
// out.
const std::array<Vec3, 8> kNoForce = [] {
  std::array<Vec3, 8> f;
  for (auto& v : f) v.setZero();
  return f;
}();

}  // namespace

Solver::Solver(const Options& options, std::vector<Material> materials,
               std::vector<std::string> bodyNames)
    : options_(options), materials_(std::move(materials)), bodyNames_(std::move(bodyNames)) {
  for (const auto& m : materials_) {
    const double K = m.bulkModulus(), G = m.shearModulus();
    youngs_.push_back(K > 0 && G > 0 ? 9 * K * G / (3 * K + G) : 0.0);
    erosion_ = erosion_ || m.erosion.any();
  }
}

void Solver::addBody(const HexMesh& mesh, int body, int material, const Vec3& velocity, double e0,
                     double size) {
  const Material& mat = materials_[material];
  PointState s0;
  s0.e = e0 + mat.initialEnergy();
  s0.p = mat.pressure(mat.rho0, s0.e);
  const int first = static_cast<int>(x_.size());
  for (const auto& p : mesh.nodes) {
    x_.push_back(p), v_.push_back(velocity), a_.push_back(Vec3::Zero());
    m_.push_back(0.0), nodeSize_.push_back(size), nodeBody_.push_back(body);
    constraint_.push_back(0);
  }
  for (const auto& h : mesh.hexes) {
    std::array<int, 8> n;
    Vec3 x[8], B[8];
    for (int k = 0; k < 8; ++k) n[k] = first + h[k], x[k] = mesh.nodes[h[k]] - mesh.nodes[h[0]];
    const double V = hex8::volumeGradients(x, B);
    hex_.push_back(n);
    material_.push_back(material), body_.push_back(body);
    volume0_.push_back(V), mass_.push_back(mat.rho0 * V), rho_.push_back(mat.rho0);
    state_.push_back(s0);
    for (int k = 0; k < 8; ++k) m_[n[k]] += mat.rho0 * V / 8;
  }
}

void Solver::addPlane(int axis, double position, bool fixed) {
  for (std::size_t n = 0; n < x_.size(); ++n)
    if (std::abs(x_[n][axis] - position) < 1e-6 * nodeSize_[n]) {
      constraint_[n] |= fixed ? 7u : static_cast<std::uint8_t>(1u << axis);
      for (int d = 0; d < 3; ++d)
        if (constraint_[n] >> d & 1) v_[n][d] = 0;
    }
}

void Solver::addWall(int axis, double position, double velocity, int side, std::string name,
                     double friction) {
  walls_.push_back({axis, side, position, velocity, friction, std::move(name)});
}

void Solver::finalise(std::int64_t firstId) {
  const std::size_t nn = x_.size(), ne = hex_.size();
  id_.resize(nn);
  for (std::size_t n = 0; n < nn; ++n) id_[n] = firstId + static_cast<std::int64_t>(n);
  nodeRho_.assign(nn, 0.0), nodeDamage_.assign(nn, 0.0);
  force_.assign(ne, kNoForce);
  hourglassQ_.assign(ne, {Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()});
  hourglassWork_.assign(ne, 0.0);
  dtElement_.assign(ne, std::numeric_limits<double>::infinity());
  bad_.assign(ne, 0);
  damage_.assign(ne, 0.0);
  eroded_.assign(ne, 0), erodedEnergy_.assign(ne, 0.0);
  x0_ = x_;
  std::vector<std::int32_t> bodies(nodeBody_.begin(), nodeBody_.end());
  std::sort(bodies.begin(), bodies.end());
  contactActive_ = std::unique(bodies.begin(), bodies.end()) - bodies.begin() > 1;
  surfaceNode_.assign(nn, 0);
  fContact_.assign(nn, Vec3::Zero()), fContactOld_.assign(nn, Vec3::Zero());
  dx_.assign(nn, Vec3::Zero());
  contactStiffness_.assign(nn, 0.0), contactRow_.assign(nn, 0.0), previousDepth_.assign(nn, 0.0);
  if (!walls_.empty()) {
    fWall_.assign(nn, Vec3::Zero()), fWallOld_.assign(nn, Vec3::Zero());
    wallRow_.assign(nn, 0.0), wallForceNow_.assign(walls_.size(), 0.0);
  }
  for (const double h : nodeSize_) maxSize_ = std::max(maxSize_, h);
  offsets_.assign(nn + 1, 0);
  for (const auto& h : hex_)
    for (const int a : h) ++offsets_[a + 1];
  for (std::size_t n = 0; n < nn; ++n) offsets_[n + 1] += offsets_[n];
  entries_.assign(offsets_[nn], 0);
  std::vector<std::int32_t> fill(offsets_.begin(), offsets_.end() - 1);
  for (std::size_t e = 0; e < ne; ++e)  // elements in order: a fixed gather order
    for (int k = 0; k < 8; ++k) entries_[fill[hex_[e][k]]++] = static_cast<std::int32_t>(8 * e + k);
  for (std::size_t n = 0; n < nn; ++n)
    contactStiffness_[n] =
        options_.contactPenalty * youngs_[material_[entries_[offsets_[n]] / 8]] * nodeSize_[n];
  // Between bodies a node's spring is that of the softer side: its own Young's modulus, or the
  // stiffest other body's where that is lower (a steel node pressing into concrete is held by
  // the concrete). A rigid wall holds the node with its own.
  const int nb = bodies.empty() ? 0 : *std::max_element(bodies.begin(), bodies.end()) + 1;
  std::vector<double> bodyE(static_cast<std::size_t>(nb), 0.0);
  for (std::size_t e = 0; e < ne; ++e)
    bodyE[body_[e]] = std::max(bodyE[body_[e]], youngs_[material_[e]]);
  contactSoftening_.assign(static_cast<std::size_t>(nb), 1.0);
  for (int a = 0; a < nb; ++a) {
    double other = 0;
    for (int b = 0; b < nb; ++b)
      if (b != a) other = std::max(other, bodyE[b]);
    if (bodyE[a] > 0 && other > 0) contactSoftening_[a] = std::min(1.0, other / bodyE[a]);
  }
}

void Solver::initialise() {
  elementForces(0.0, 0.0);
  findContacts(0.0);
  findWalls(0.0, 0.0);
  gatherForces();
  checkState(0.0);
}

void Solver::halfKick(double dt, bool move) {
  const auto n = static_cast<std::int64_t>(x_.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    v_[i] += 0.5 * dt * a_[i];
    for (int d = 0; d < 3; ++d)
      if (constraint_[i] >> d & 1) v_[i][d] = 0;
    if (move) dx_[i] = dt * v_[i], x_[i] += dx_[i];
  }
}

void Solver::drift(double dt) {
  const auto t0 = Clock::now();
  halfKick(dt, true);
  times_.integration += since(t0);
}

void Solver::evaluate(double time, double dt) {
  auto t0 = Clock::now();
  elementForces(time, dt);
  times_.elements += since(t0);
  t0 = Clock::now();
  findContacts(dt);
  findWalls(time, dt);
  times_.contact += since(t0);
  t0 = Clock::now();
  gatherForces();
  times_.integration += since(t0);
}

void Solver::kick(double time, double dt) {
  const auto t0 = Clock::now();
  halfKick(dt, false);
  checkState(time);
  times_.integration += since(t0);
}

void Solver::elementForces(double time, double dt) {
  const auto ne = static_cast<std::int64_t>(hex_.size());
  const double kappa = options_.hourglassCoefficient;
  const bool stiffness = options_.hourglass == Hourglass::Stiffness;
  const double cq = options_.quadraticViscosity, cl = options_.linearViscosity;
  int newlyEroded = 0;
#pragma omp parallel for schedule(static) reduction(| : newlyEroded)
  for (std::int64_t e = 0; e < ne; ++e) {
    if (eroded_[e]) continue;  // its forces stay zero, its step infinite
    const auto& n = hex_[e];
    const Material& mat = materials_[material_[e]];
    PointState& s = state_[e];
    Vec3 x[8], xm[8], v[8], B[8], Bm[8];
    const Vec3 origin = x_[n[0]];
    for (int k = 0; k < 8; ++k) {
      v[k] = v_[n[k]];
      x[k] = x_[n[k]] - origin;
      xm[k] = x[k] - 0.5 * dt * (v[k] - v[0]);
    }
    const double V = hex8::volumeGradients(x, B);
    const double Vm = dt > 0 ? hex8::volumeGradients(xm, Bm) : V;
    if (dt <= 0)
      for (int k = 0; k < 8; ++k) Bm[k] = B[k];
    if (!(V > 0) || !(Vm > 0)) {
      bad_[e] = 1;
      force_[e] = kNoForce;
      continue;
    }
    Mat3 L = Mat3::Zero();
    for (int k = 0; k < 8; ++k) L.noalias() += v[k] * Bm[k].transpose();
    L /= Vm;
    const double rhoMid = mass_[e] / Vm;
    rho_[e] = mass_[e] / V;
    const double l = std::cbrt(V);
    PointKinematics kin;
    kin.D = 0.5 * (L + L.transpose());
    kin.W = 0.5 * (L - L.transpose());
    kin.dF = Mat3::Identity() + dt * L;
    kin.rho = rho_[e];
    kin.dt = dt;
    kin.h = l;
    kin.time = time;
    const double eOld = s.e;
    const double powerOld = (s.sigma().cwiseProduct(kin.D)).sum() / rhoMid;
    s.e = eOld + dt * powerOld;  // predictor for an energy-dependent EOS
    mat.update(kin, s);
    const double c = mat.soundSpeed(rho_[e], s);
    const double trD = kin.D.trace();
    const double q = trD < 0 ? rho_[e] * l * (cq * l * trD * trD - cl * c * trD) : 0.0;
    s.e = eOld + 0.5 * dt * (powerOld + (s.sigma().cwiseProduct(kin.D)).sum() / rhoMid) -
          dt * q * trD / rhoMid;
    Mat3 sigma = s.sigma();
    sigma.diagonal().array() -= q;
    if (!std::isfinite(sigma.sum()) || !std::isfinite(s.e)) bad_[e] = 2;
    damage_[e] = s.damage;

    // Stable step of the element.
    const double le = V / largestFace(x);
    const double Qv = trD < 0 ? cl * c + cq * le * std::abs(trD) : 0.0;
    dtElement_[e] = le / (Qv + std::sqrt(Qv * Qv + c * c));

    // Erosion: the element goes, its mass and momentum stay on the nodes, its internal energy
    // is booked as eroded.
    const ErosionCriteria& crit = mat.erosion;
    bool erode =
        s.eps_p >= crit.plasticStrain || s.damage >= crit.damage || dtElement_[e] < crit.timeStep;
    if (!erode && crit.principalStrain < ErosionCriteria::kNever) {
      Vec3 X[8], B0[8];
      for (int k = 0; k < 8; ++k) X[k] = x0_[n[k]] - x0_[n[0]];
      hex8::volumeGradients(X, B0);
      Mat3 F = Mat3::Zero();
      for (int k = 0; k < 8; ++k) F.noalias() += x[k] * B0[k].transpose();
      F /= volume0_[e];
      Eigen::SelfAdjointEigenSolver<Mat3> eig;
      eig.computeDirect(F.transpose() * F, Eigen::EigenvaluesOnly);
      erode = std::sqrt(eig.eigenvalues().maxCoeff()) - 1 >= crit.principalStrain;
    }
    if (erode && !bad_[e]) {
      eroded_[e] = 1;
      newlyEroded = 1;
      erodedEnergy_[e] = mass_[e] * s.e;
      force_[e] = kNoForce;
      dtElement_[e] = std::numeric_limits<double>::infinity();
      continue;
    }
    auto& f = force_[e];
    for (int k = 0; k < 8; ++k) f[k] = -(sigma * B[k]);

    // Hourglass control.
    if (kappa > 0) {
      double hgWork = 0, gammaMax = 0;
      Vec3 hg[8];
      for (int k = 0; k < 8; ++k) hg[k].setZero();
      double scale;
      if (stiffness) {
        double bb = 0;
        for (int k = 0; k < 8; ++k) bb += B[k].squaredNorm();
        scale = kappa * youngs_[material_[e]] * bb / (288 * V);
      } else {
        scale = kappa * rho_[e] * c * l * l / 4;
      }
      for (int al = 0; al < 4; ++al) {
        const auto& G = hex8::kGamma[al];
        Vec3 gx = Vec3::Zero();
        for (int k = 0; k < 8; ++k) gx += G[k] * x[k];
        gx /= V;
        double gamma[8], gamma2 = 0;
        Vec3 qa = Vec3::Zero();
        for (int k = 0; k < 8; ++k) {
          gamma[k] = G[k] - B[k].dot(gx);
          qa += gamma[k] * v[k];
          gamma2 += gamma[k] * gamma[k];
        }
        gammaMax = std::max(gammaMax, gamma2);
        Vec3 Q;
        if (stiffness) {
          // The work over the step is the trapezoid of the old and new Q on dt q (exact for
          // the linear spring).
          const Vec3 old = hourglassQ_[e][al];
          hourglassQ_[e][al] += dt * scale * qa;
          Q = hourglassQ_[e][al];
          hgWork += 0.5 * dt * (old + Q).dot(qa);
        } else {
          Q = scale * qa;
          hgWork += dt * Q.dot(qa);
        }
        for (int k = 0; k < 8; ++k) hg[k] -= gamma[k] * Q;
      }
      for (int k = 0; k < 8; ++k) f[k] += hg[k];
      hourglassWork_[e] += hgWork;
      // The viscous form damps a hourglass mode, which has no stiffness, at the rate
      // r = scale |gamma|^2 / m (m = rho V / 8, the element's share of a node): central
      // differences stay stable while dt r < 2. On a regular element 2 / r = 1.25 l / c, above
      // its elastic step; a skewed one (a sphere mesh's corners) has a larger |gamma|.
      if (!stiffness) {
        const double r = scale * gammaMax * 8 / (rho_[e] * V), w = 2 / dtElement_[e];
        const double xi = r / (2 * w);
        dtElement_[e] *= std::sqrt(1 + xi * xi) - xi;
      }
    }
  }
  if (newlyEroded) surfaceDirty_ = true;
}

void Solver::gatherForces() {
  const auto nn = static_cast<std::int64_t>(x_.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < nn; ++i) {
    Vec3 f = Vec3::Zero();
    double damage = 0;
    for (std::int32_t k = offsets_[i]; k < offsets_[i + 1]; ++k) {
      const std::int32_t e = entries_[k] / 8;
      f += force_[e][entries_[k] % 8];
      damage = std::max(damage, damage_[e]);
    }
    nodeRho_[i] = rho_[entries_[offsets_[i]] / 8];
    nodeDamage_[i] = damage;
    if (contactActive_) f += fContact_[i];
    if (!walls_.empty()) f += fWall_[i];
    a_[i] = f / m_[i];
    for (int d = 0; d < 3; ++d)
      if (constraint_[i] >> d & 1) a_[i][d] = 0;
  }
  if (contactActive_) {
    // Work on the contact springs over the step (trapezoidal), summed in node order.
    for (std::int64_t i = 0; i < nn; ++i)
      contactWork_ -= 0.5 * (fContactOld_[i] + fContact_[i]).dot(dx_[i]);
  }
  if (!walls_.empty())
    for (std::int64_t i = 0; i < nn; ++i) wallWork_ -= 0.5 * (fWallOld_[i] + fWall_[i]).dot(dx_[i]);
}

void Solver::checkState(double time) const {
  const auto ne = static_cast<std::int64_t>(hex_.size());
  const auto nn = static_cast<std::int64_t>(x_.size());
  int wrong = 0;
#pragma omp parallel for schedule(static) reduction(| : wrong)
  for (std::int64_t e = 0; e < ne; ++e) wrong |= bad_[e] != 0;
#pragma omp parallel for schedule(static) reduction(| : wrong)
  for (std::int64_t i = 0; i < nn; ++i) wrong |= !std::isfinite(x_[i].sum() + v_[i].sum());
  if (!wrong) return;
  for (std::size_t e = 0; e < hex_.size(); ++e)
    if (bad_[e]) {
      Vec3 c = Vec3::Zero();
      for (const int a : hex_[e]) c += x_[a] / 8.0;
      std::ostringstream msg;
      msg << "body '" << bodyNames_[body_[e]] << "', element " << e << " at (" << c.x() << ", "
          << c.y() << ", " << c.z() << ") m: "
          << (bad_[e] == 1 ? "volume <= 0 (the element inverted)" : "stress or energy not finite")
          << " at t = " << time << " s";
      throw InstabilityError(msg.str());
    }
  for (std::size_t i = 0; i < x_.size(); ++i)
    if (!std::isfinite(x_[i].sum()) || !std::isfinite(v_[i].sum())) {
      std::ostringstream msg;
      msg << "body '" << bodyNames_[nodeBody_[i]] << "', node " << id_[i]
          << ": position or velocity not finite at t = " << time << " s";
      throw InstabilityError(msg.str());
    }
}

double Solver::stableStep() const {
  double dt = std::numeric_limits<double>::infinity();
  const auto ne = static_cast<std::int64_t>(hex_.size());
  if (!contactActive_ && walls_.empty()) {
#pragma omp parallel for schedule(static) reduction(min : dt)
    for (std::int64_t e = 0; e < ne; ++e) dt = std::min(dt, dtElement_[e]);
  } else {
    const bool walls = !walls_.empty();
    const double bodies = contactActive_ ? 8 : 0;
    // The element's frequency 2 / dt_e with its nodes' contact springs: the Gershgorin row sum
    // of the present contacts over the node's mass, and at least 8 k / m, that of a node that
    // pushes on a face and carries the reactions of up to three more (contacts that start within
    // the step are not known when the step is chosen).
#pragma omp parallel for schedule(static) reduction(min : dt)
    for (std::int64_t e = 0; e < ne; ++e) {
      if (eroded_[e]) continue;
      double spring = 0;
      for (const int a : hex_[e])
        spring = std::max(spring,
                          (std::max(bodies * contactStiffness_[a] * contactSoftening_[nodeBody_[a]],
                                    contactRow_[a]) +
                           (walls ? wallRow_[a] : 0.0)) /
                              m_[a]);
      const double w = 2 / dtElement_[e];
      dt = std::min(dt, 2 / std::sqrt(w * w + spring));
    }
  }
  return options_.cfl * dt;
}

double Solver::volume(std::size_t e) const {
  Vec3 x[8], B[8];
  for (int k = 0; k < 8; ++k) x[k] = x_[hex_[e][k]] - x_[hex_[e][0]];
  return hex8::volumeGradients(x, B);
}

double Solver::hourglassEnergy() const {
  double w = 0;
  for (const double h : hourglassWork_) w += h;
  return w;
}

std::vector<std::string> Solver::fieldNames() {
  return {"velocity", "pressure",       "density",         "damage",
          "stress",   "plastic_strain", "internal_energy", "body"};
}

CellView Solver::cells() const {
  CellView c;
  c.connectivity.reserve(8 * hex_.size());
  c.offsets.reserve(hex_.size()), c.types.reserve(hex_.size());
  for (const auto& h : hex_) {
    for (const int a : h) c.connectivity.push_back(a);
    c.offsets.push_back(static_cast<std::int64_t>(c.connectivity.size()));
    c.types.push_back(12);
  }
  return c;
}

std::vector<FieldView> Solver::fields() const {
  const std::size_t ne = hex_.size();
  auto& f = fieldCache_;
  f.assign(5 * ne + 9 * ne, 0.0);
  auto& ints = intCache_;
  ints.assign(2 * ne, 0);
  double* pressure = f.data();
  double* density = pressure + ne;
  double* damage = density + ne;
  double* plastic = damage + ne;
  double* energy = plastic + ne;
  double* stress = energy + ne;
  for (std::size_t e = 0; e < ne; ++e) {
    const PointState& s = state_[e];
    pressure[e] = s.p, density[e] = rho_[e], damage[e] = s.damage, plastic[e] = s.eps_p;
    energy[e] = s.e;
    const Mat3 sig = s.sigma();
    for (int k = 0; k < 9; ++k) stress[9 * e + k] = sig(k / 3, k % 3);
    ints[e] = body_[e], ints[ne + e] = eroded_[e];
  }
  std::vector<FieldView> out;
  out.push_back(
      {"velocity", "m_per_s", 3, 3, false, {reinterpret_cast<const double*>(v_.data()), 3}, {}});
  out.push_back({"pressure", "Pa", 1, 1, true, {pressure, 1}, {}});
  out.push_back({"density", "kg_per_m3", 1, 1, true, {density, 1}, {}});
  out.push_back({"damage", "", 1, 1, true, {damage, 1}, {}});
  out.push_back({"stress", "Pa", 9, 9, true, {stress, 9}, {}});
  out.push_back({"plastic_strain", "", 1, 1, true, {plastic, 1}, {}});
  out.push_back({"internal_energy", "J_per_kg", 1, 1, true, {energy, 1}, {}});
  out.push_back({"body", "", 1, 1, true, {}, {ints.data(), 1}});
  out.push_back({"eroded", "", 1, 1, true, {}, {ints.data() + ne, 1}});
  return out;
}

PointView<3> Solver::points() const {
  PointView<3> p;
  p.count = x_.size();
  p.x = {reinterpret_cast<const double*>(x_.data()), 3};
  p.v = {reinterpret_cast<const double*>(v_.data()), 3};
  p.m = {m_.data(), 1};
  p.rho = {nodeRho_.data(), 1};
  p.h = {nodeSize_.data(), 1};
  p.cellSize = {nodeSize_.data(), 1};
  p.damage = {nodeDamage_.data(), 1};
  p.body = {nodeBody_.data(), 1};
  p.id = id_.data();
  return p;
}

MotionView<3> Solver::motion() {
  return {x_.size(), reinterpret_cast<const double*>(x_.data()),
          reinterpret_cast<const double*>(v_.data()), m_.data(),
          reinterpret_cast<double*>(a_.data())};
}

void Solver::save(ArchiveWriter& out) const {
  out.put("fem/x", x_), out.put("fem/v", v_), out.put("fem/a", a_);
  out.put("fem/state", state_), out.put("fem/rho", rho_);
  out.put("fem/dt_element", dtElement_), out.put("fem/hourglass_work", hourglassWork_);
  out.put("fem/hourglass_q", hourglassQ_);
  out.put("fem/eroded", eroded_), out.put("fem/eroded_energy", erodedEnergy_);
  out.put("fem/f_contact", fContact_), out.put("fem/contact_row", contactRow_);
  out.put("fem/contact_depth", previousDepth_);
  out.put("fem/contact_work", std::vector<double>{contactWork_});
  if (!walls_.empty()) {
    out.put("fem/f_wall", fWall_), out.put("fem/wall_row", wallRow_);
    out.put("fem/wall_force", wallForceNow_);
    out.put("fem/wall_work", std::vector<double>{wallWork_});
  }
}

void Solver::restore(const ArchiveReader& in, double, double, long) {
  auto get = [&](const char* name, auto& v) {
    const std::size_t expected = v.size();
    in.get(name, v);
    if (v.size() != expected)
      in.refuse(std::string("dataset ") + name + " holds " + std::to_string(v.size()) +
                " rows; the deck's mesh has " + std::to_string(expected));
  };
  get("fem/x", x_), get("fem/v", v_), get("fem/a", a_);
  get("fem/state", state_), get("fem/rho", rho_);
  get("fem/dt_element", dtElement_), get("fem/hourglass_work", hourglassWork_);
  get("fem/hourglass_q", hourglassQ_);
  get("fem/eroded", eroded_), get("fem/eroded_energy", erodedEnergy_);
  get("fem/f_contact", fContact_), get("fem/contact_row", contactRow_);
  get("fem/contact_depth", previousDepth_);
  std::vector<double> work(1);
  get("fem/contact_work", work);
  contactWork_ = work[0];
  if (!walls_.empty()) {
    get("fem/f_wall", fWall_), get("fem/wall_row", wallRow_), get("fem/wall_force", wallForceNow_);
    get("fem/wall_work", work);
    wallWork_ = work[0];
  }
  surfaceDirty_ = true;
  // The published node density and damage follow from the restored elements.
  for (std::size_t e = 0; e < hex_.size(); ++e) damage_[e] = state_[e].damage;
  for (std::size_t i = 0; i < x_.size(); ++i) {
    double damage = 0;
    for (std::int32_t k = offsets_[i]; k < offsets_[i + 1]; ++k)
      damage = std::max(damage, damage_[entries_[k] / 8]);
    nodeRho_[i] = rho_[entries_[offsets_[i]] / 8];
    nodeDamage_[i] = damage;
  }
}

EnergyTerms Solver::energy() const {
  EnergyTerms e;
  e.hasHourglass = true;
  for (std::size_t n = 0; n < x_.size(); ++n) {
    e.kinetic += 0.5 * m_[n] * v_[n].squaredNorm();
    e.momentum += m_[n] * v_[n];
    e.momentumScale += m_[n] * v_[n].norm();
  }
  for (std::size_t k = 0; k < hex_.size(); ++k)
    if (eroded_[k])
      e.eroded += erodedEnergy_[k];
    else
      e.internal += mass_[k] * state_[k].e;
  e.hourglass = hourglassEnergy();
  e.hasErosion = erosion_;
  e.hasContact = contactActive_;
  e.contact = contactWork_;
  e.hasBoundary = !walls_.empty();
  e.boundary = wallWork_;
  return e;
}

std::vector<std::pair<std::string, double>> Solver::history() const {
  double count = 0, energy = 0;
  for (std::size_t k = 0; k < hex_.size(); ++k)
    if (eroded_[k]) ++count, energy += erodedEnergy_[k];
  std::vector<std::pair<std::string, double>> h{{"elements", static_cast<double>(hex_.size())},
                                                {"hourglass_energy_J", hourglassEnergy()},
                                                {"eroded_elements", count},
                                                {"eroded_energy_J", energy},
                                                {"contacts", static_cast<double>(contacts_)}};
  for (std::size_t w = 0; w < walls_.size(); ++w)
    h.emplace_back(walls_[w].name + "_force_N", wallForceNow_[w]);
  return h;
}

PhaseSeconds Solver::phaseSeconds() const {
  return {{"elements", times_.elements},
          {"contact", times_.contact},
          {"integration", times_.integration}};
}

std::size_t Solver::memoryBytes() const {
  auto bytes = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  return bytes(x_) + bytes(v_) + bytes(a_) + bytes(m_) + bytes(nodeSize_) + bytes(nodeBody_) +
         bytes(constraint_) + bytes(id_) + bytes(nodeRho_) + bytes(nodeDamage_) + bytes(hex_) +
         bytes(material_) + bytes(body_) + bytes(volume0_) + bytes(mass_) + bytes(rho_) +
         bytes(dtElement_) + bytes(hourglassWork_) + bytes(state_) + bytes(force_) +
         bytes(hourglassQ_) + bytes(bad_) + bytes(damage_) + bytes(eroded_) + bytes(erodedEnergy_) +
         bytes(x0_) + bytes(offsets_) + bytes(entries_) + bytes(fWall_) + bytes(fWallOld_) +
         bytes(wallRow_);
}

}  // namespace shatter::fem
