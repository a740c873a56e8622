// SPDX-License-Identifier: Apache-2.0
#include "io/deck_limits.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/range.hpp"
#include "solver/registry.hpp"

namespace shatter {

namespace {

constexpr double kSpeedOfLight = 299792458.0;  // m/s

}  // namespace

std::pair<Vec3, Vec3> shapeBounds(const ShapeSpec& shape, int dim) {
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
  if (const auto* b = std::get_if<BoxSpec>(&shape)) {
    lo = b->lo, hi = b->hi;
  } else if (const auto* s = std::get_if<SphereSpec>(&shape)) {
    lo = s->center.array() - s->radius, hi = s->center.array() + s->radius;
  } else if (const auto* c = std::get_if<CylinderSpec>(&shape)) {
    const Vec3 top = c->base + c->length * c->axis;
    lo = c->base.cwiseMin(top).array() - c->radius, hi = c->base.cwiseMax(top).array() + c->radius;
  }
  for (int d = dim; d < 3; ++d) lo[d] = hi[d] = 0;
  return {lo, hi};
}

namespace {

// The thinnest extent of a shape (m) and the axis name that gives it.
std::pair<double, std::string> thinnest(const ShapeSpec& shape, int dim) {
  if (const auto* b = std::get_if<BoxSpec>(&shape)) {
    int axis = 0;
    for (int d = 1; d < dim; ++d)
      if (b->hi[d] - b->lo[d] < b->hi[axis] - b->lo[axis]) axis = d;
    return {b->hi[axis] - b->lo[axis], std::string("along ") + "xyz"[axis]};
  }
  if (const auto* s = std::get_if<SphereSpec>(&shape))
    return {s->innerRadius > 0 ? s->radius - s->innerRadius : 2 * s->radius,
            s->innerRadius > 0 ? "in its wall" : "across"};
  const auto& c = std::get<CylinderSpec>(shape);
  const double wall = c.radius - c.innerRadius;
  if (c.innerRadius > 0 && wall < c.length) return {wall, "in its wall"};
  return dim == 1 || c.length < 2 * c.radius ? std::pair{c.length, std::string("along its axis")}
                                             : std::pair{2 * c.radius, std::string("across")};
}

// The measure of a shape in `dim` dimensions: length, area or volume.
double measure(const ShapeSpec& shape, int dim) {
  const double pi = std::numbers::pi;
  if (const auto* b = std::get_if<BoxSpec>(&shape)) {
    double m = 1;
    for (int d = 0; d < dim; ++d) m *= b->hi[d] - b->lo[d];
    return m;
  }
  if (const auto* s = std::get_if<SphereSpec>(&shape)) {
    const double r = s->radius, q = s->innerRadius;
    return dim == 1   ? 2 * (r - q)
           : dim == 2 ? pi * (r * r - q * q)
                      : 4.0 / 3 * pi * (r * r * r - q * q * q);
  }
  const auto& c = std::get<CylinderSpec>(shape);
  return dim == 1   ? c.length
         : dim == 2 ? 2 * c.radius * c.length
                    : pi * (c.radius * c.radius - c.innerRadius * c.innerRadius) * c.length;
}

std::string axisName(int d) {
  return std::string(1, "xyz"[d]);
}

}  // namespace

double memoryAvailable() {
  double bytes = static_cast<double>(sysconf(_SC_PHYS_PAGES)) * sysconf(_SC_PAGESIZE);
  rlimit limit{};
  if (getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY)
    bytes = std::min(bytes, static_cast<double>(limit.rlim_cur));
  return bytes;
}

SizeEstimate checkDeckLimits(const Config& cfg) {
  const int dim = cfg.dimension;
  double finest = std::numeric_limits<double>::infinity();
  for (const auto& b : cfg.bodies) finest = std::min(finest, b.resolution);
  const double reach = kMaxSpanInResolutions * finest;
  auto checkPosition = [&](double x, int axis, const std::string& what, const SourceLocation& at) {
    if (std::abs(x) > reach)
      throw InputError(what + " reaches " + axisName(axis) + " = " + formatNumber(x) +
                           " m, more than 10^9 resolutions (" + formatNumber(reach) +
                           " m) from the origin: a double no longer resolves the particle "
                           "spacing there",
                       at);
  };

  SizeEstimate size;
  double largest = 0;
  const BodyConfig* largestBody = nullptr;
  for (const auto& b : cfg.bodies) {
    const std::string name = "body '" + b.name + "'";
    const auto [lo, hi] = shapeBounds(b.shape, dim);
    for (int d = 0; d < dim; ++d) {
      checkPosition(lo[d], d, name, b.where);
      checkPosition(hi[d], d, name, b.where);
    }
    const auto [thickness, where] = thinnest(b.shape, dim);
    if (thickness < 0.5 * b.resolution)
      throw InputError(name + " is " + formatNumber(thickness) + " m thick " + where +
                           ", less than half its resolution (" + formatNumber(b.resolution) +
                           " m): refine the resolution or enlarge the body",
                       b.where);
    for (int d = 0; d < dim; ++d)
      if (std::abs(b.velocity[d]) >= kSpeedOfLight)
        throw InputError(name + " moves at " + formatNumber(b.velocity[d]) + " m/s along " +
                             axisName(d) + ", faster than light",
                         b.where);
    const double cells = std::max(1.0, measure(b.shape, dim) / std::pow(b.resolution, dim));
    // The body's particles or elements, as its solver estimates them from its cells.
    const SolverEntry& solver = solverEntry(b.solver);
    const BodyEstimate e =
        solver.estimate ? solver.estimate(b, dim, cells) : BodyEstimate{cells, 0};
    size.particles += e.particles, size.elements += e.elements;
    const double points = e.particles + e.elements;
    if (points > largest) largest = points, largestBody = &b;
  }
  for (const auto& p : cfg.boundaries)
    checkPosition(p.position, p.axis, "a boundary plane", p.where);
  for (const auto& s : cfg.detonations)
    for (int d = 0; d < dim; ++d) checkPosition(s.point[d], d, "a detonation source", s.where);

  size.bytes = size.particles * kBytesPerParticle + size.elements * kBytesPerElement;
  const double available = memoryAvailable();
  const std::string asked = "the deck asks for about " + formatNumber(size.particles) +
                            " particles and " + formatNumber(size.elements) + " elements (" +
                            formatNumber(size.bytes / 1e9) + " GB); the largest is body '" +
                            largestBody->name + "' with about " + formatNumber(largest) +
                            " at resolution " + formatNumber(largestBody->resolution) + " m";
  if (size.particles + size.elements > kMaxPoints)
    throw InputError(asked + ": more than 2^31 - 1 points", largestBody->where);
  if (size.bytes > available)
    throw InputError(asked + ": more than the " + formatNumber(available / 1e9) +
                         " GB of memory this machine gives a run",
                     largestBody->where);
  return size;
}

}  // namespace shatter
