// SPDX-License-Identifier: Apache-2.0
#include "material/point_driver.hpp"

#include <cmath>
#include <fstream>
#include <stdexcept>

#include "core/error.hpp"
#include "material/johnson_cook.hpp"

namespace shatter {

namespace {

struct PathName {
  LoadPath path;
  const char* name;
};
constexpr PathName kPaths[] = {{LoadPath::UniaxialStrain, "uniaxial-strain"},
                               {LoadPath::UniaxialStress, "uniaxial-stress"},
                               {LoadPath::PureShear, "pure-shear"},
                               {LoadPath::Hydrostatic, "hydrostatic"},
                               {LoadPath::Triaxial, "triaxial"}};

// One point and its bookkeeping; `advance` applies one step of a given rate of deformation.
struct Point {
  const Material* m;
  PointState s;
  double rho, time = 0;
  Vec3 strain = Vec3::Zero();

  // State after one step of D over dt, without changing this point.
  Point trial(const Mat3& D, double dt, double h) const {
    Point next = *this;
    next.advance(D, dt, h);
    return next;
  }
  void advance(const Mat3& D, double dt, double h) {
    // Work of the stress at the start of the step (the solver's energy equation, per unit mass).
    s.e += dt * (s.sigma().cwiseProduct(D)).sum() / rho;
    rho *= std::exp(-D.trace() * dt);
    PointKinematics k;
    k.D = D;
    k.rho = rho;
    k.dt = dt;
    k.h = h;
    k.time = time + dt;  // an explosive point is lit at t = 0
    m->update(k, s);
    for (int i = 0; i < 3; ++i) strain[i] += D(i, i) * dt;
    time += dt;
  }
};

DriverSample sampleOf(const Point& pt, const Material& m, double measure, const Mat3& D) {
  DriverSample out;
  out.time = pt.time;
  out.measure = measure;
  out.strain = pt.strain;
  out.sigma = pt.s.sigma();
  out.pressure = pt.s.p;
  out.q = vonMises(pt.s.S);
  out.epsP = pt.s.eps_p;
  out.damage = pt.s.damage;
  out.temperature = pt.s.temperature;
  out.rho = pt.rho;
  out.mu = pt.rho / m.rho0 - 1.0;
  out.rate = equivalentStrainRate(D);
  return out;
}

// Solves g(x) = 0 by the secant method from x0, with first step dx; g is a lateral stress
// residual that is monotonic in the lateral rate for a stable material.
template <class F>
double solveLateral(F&& g, double x0, double dx, double tol) {
  double xa = x0, ga = g(xa);
  if (std::abs(ga) <= tol) return xa;
  double xb = x0 + dx, gb = g(xb);
  for (int it = 0; it < 60; ++it) {
    if (std::abs(gb) <= tol) return xb;
    if (gb == ga) break;
    const double xc = xb - gb * (xb - xa) / (gb - ga);
    xa = xb, ga = gb;
    xb = xc, gb = g(xb);
  }
  if (std::abs(gb) <= 1e3 * tol) return xb;  // stalled at round-off of the residual
  throw std::runtime_error(
      "material-test: the lateral stress condition could not be met "
      "(residual " +
      std::to_string(gb) + " Pa); the material may have lost stability");
}

}  // namespace

LoadPath parseLoadPath(const std::string& name) {
  for (const auto& p : kPaths)
    if (name == p.name) return p.path;
  std::string list;
  for (const auto& p : kPaths) list += std::string(list.empty() ? "" : ", ") + p.name;
  throw std::invalid_argument("unknown path '" + name + "' (known: " + list + ")");
}

std::string loadPathName(LoadPath path) {
  for (const auto& p : kPaths)
    if (p.path == path) return p.name;
  return "?";
}

std::vector<DriverSample> drivePoint(const Material& m, const DriverOptions& opt) {
  if (opt.targets.empty()) throw InputError("material-test: give at least one target (--to)");
  if (!(opt.rate > 0)) throw InputError("material-test: --rate must be > 0 /s");
  if (opt.stepsPerLeg < 10) throw InputError("material-test: at least 10 steps per leg");
  if (opt.confining < 0) throw InputError("material-test: --pressure must be >= 0 Pa");
  if (opt.path == LoadPath::Hydrostatic)
    for (double t : opt.targets)
      if (t <= -1)
        throw InputError("material-test: hydrostatic targets are mu = rho/rho0 - 1 > -1");

  Point pt{&m, PointState{}, m.rho0};
  pt.s.temperature = opt.temperature;
  pt.s.e = m.initialEnergy();                   // an explosive starts with its detonation energy
  pt.advance(Mat3::Zero(), 0.0, opt.cellSize);  // initial pressure and temperature
  const double K = std::max(m.bulkModulus(), 1.0), G = m.shearModulus();
  const double stressScale = std::max({K, G, 1.0});
  const double h = opt.cellSize;

  std::vector<DriverSample> out;
  out.push_back(sampleOf(pt, m, 0.0, Mat3::Zero()));
  const int every = std::max(1, opt.stepsPerLeg / std::max(1, opt.samplesPerLeg));

  double lateral = 0;  // lateral rate D_yy = D_zz of the mixed-control paths, 1/s
  const bool confines = opt.path == LoadPath::Triaxial && opt.confining > 0;
  const long total =
      static_cast<long>(opt.stepsPerLeg) * (static_cast<long>(opt.targets.size()) + confines);
  long done = 0;
  const auto stepped = [&] {
    if (opt.progress && (++done % DriverOptions::kProgressEvery == 0 || done == total))
      opt.progress(done, total);
  };

  // Triaxial: bring the point to the confining pressure under stress control.
  if (confines) {
    const double volRate = opt.rate;  // volumetric strain rate used to size the steps
    const double epsV = opt.confining / K;
    const int n = opt.stepsPerLeg;
    const double dt = epsV / (volRate * n);
    for (int step = 1; step <= n; ++step) {
      const double target = opt.confining * step / n;
      auto g = [&](double x) { return pt.trial(-x / 3.0 * Mat3::Identity(), dt, h).s.p - target; };
      const double x = solveLateral(g, volRate, 0.01 * volRate, 1e-10 * stressScale);
      const Mat3 D = -x / 3.0 * Mat3::Identity();
      pt.advance(D, dt, h);
      if (step % every == 0 || step == n) out.push_back(sampleOf(pt, m, 0.0, D));
      stepped();
    }
    pt.strain.setZero();  // the axial measure starts after confinement
  }

  // The driven measure in its internal (rate-integrated) form: log strain, gamma, or log(1+mu).
  auto internal = [&](double v) { return opt.path == LoadPath::Hydrostatic ? std::log1p(v) : v; };
  auto external = [&](double v) { return opt.path == LoadPath::Hydrostatic ? std::expm1(v) : v; };
  double current = 0;
  for (double target : opt.targets) {
    const double delta = internal(target) - current;
    if (delta == 0) {
      done += opt.stepsPerLeg;
      continue;
    }
    const double sign = delta > 0 ? 1.0 : -1.0;
    const int n = opt.stepsPerLeg;
    const double dt = std::abs(delta) / (opt.rate * n);
    const double r = sign * opt.rate;
    for (int step = 1; step <= n; ++step) {
      Mat3 D = Mat3::Zero();
      switch (opt.path) {
        case LoadPath::UniaxialStrain:
          D(0, 0) = -r;
          break;
        case LoadPath::PureShear:
          D(0, 1) = D(1, 0) = 0.5 * r;
          break;
        case LoadPath::Hydrostatic:
          D = -r / 3.0 * Mat3::Identity();
          break;
        case LoadPath::UniaxialStress:
        case LoadPath::Triaxial: {
          const double lateralStress = opt.path == LoadPath::Triaxial ? -opt.confining : 0.0;
          auto withLateral = [&](double x) {
            Mat3 Dx = Mat3::Zero();
            Dx(0, 0) = -r;
            Dx(1, 1) = Dx(2, 2) = x;
            return Dx;
          };
          auto g = [&](double x) {
            return pt.trial(withLateral(x), dt, h).s.sigma()(1, 1) - lateralStress;
          };
          const double guess = lateral != 0 ? lateral : 0.25 * r;
          lateral =
              solveLateral(g, guess, 0.01 * std::abs(r), 1e-10 * std::max(stressScale * 1e-3, 1.0));
          D = withLateral(lateral);
          break;
        }
      }
      pt.advance(D, dt, h);
      const double now = current + delta * step / n;
      if (step % every == 0 || step == n) out.push_back(sampleOf(pt, m, external(now), D));
      stepped();
      if (!std::isfinite(pt.s.p) || !std::isfinite(pt.s.S.squaredNorm()))
        throw std::runtime_error("material-test: non-finite stress at measure " +
                                 std::to_string(external(now)));
    }
    current = internal(target);
  }
  return out;
}

void writeDriverCsv(const std::string& file, const std::vector<DriverSample>& samples) {
  std::ofstream f(file);
  if (!f) throw std::runtime_error("cannot write " + file);
  f << "time_s,measure,strain_xx,strain_yy,strain_zz,sigma_xx_pa,sigma_yy_pa,sigma_zz_pa,"
       "sigma_xy_pa,pressure_pa,von_mises_pa,plastic_strain,damage,temperature_k,mu,"
       "density_kg_m3,strain_rate_per_s\n";
  f.precision(10);
  for (const auto& s : samples)
    f << s.time << ',' << s.measure << ',' << s.strain[0] << ',' << s.strain[1] << ','
      << s.strain[2] << ',' << s.sigma(0, 0) << ',' << s.sigma(1, 1) << ',' << s.sigma(2, 2) << ','
      << s.sigma(0, 1) << ',' << s.pressure << ',' << s.q << ',' << s.epsP << ',' << s.damage << ','
      << s.temperature << ',' << s.mu << ',' << s.rho << ',' << s.rate << '\n';
  if (!f) throw std::runtime_error("write failed: " + file);
}

}  // namespace shatter
