// SPDX-License-Identifier: Apache-2.0
// Contact between particles (SPH) and the surface of a meshed solver (FEM): a penalty contact,
// particle to surface, two-sided in the sense that the reaction goes to the surface's nodes.
//
// - Each particle is a ball of radius r = s / 2 (s its initial spacing): its body's surface lies
//   half a spacing beyond its centre, so a face touches a particle body where it touches the
//   body's geometric surface. The distance d of a particle's centre from a facet is that to the
//   facet's nearest point (Ericson 2005, section 5.1.5: a corner, an edge or the face) when the
//   centre is in front of the facet's plane, and minus its depth behind the plane when it is
//   over the face. The nearest facet pushes a particle with d < r out by f = k (r - d) along
//   the line from that nearest point (the facet's normal over the face); the reaction -w_j f
//   goes to the facet's nodes with the nearest point's barycentric weights w_j, so momentum is
//   conserved to round-off. The force is the gradient of the spring energy k (r - d)^2 / 2 (the
//   nearest point moves with the nodes as sum w_j dx_j), and d, the distance to the surface, is
//   continuous as a particle slides from one facet to the next over an edge: frictionless
//   contact conserves energy, and that energy is the stage's `contact` term.
// - A particle counts against a facet only if at the start of the step it was in front of the
//   facet's plane, or no deeper behind it than its contact held it then (kept per particle id,
//   and in the checkpoint): a particle beside a body, behind the plane of one of its side faces,
//   is not taken for deep inside, nor one in front of a thin plate for behind its far face.
// - The spring is that of the softer side, as between FEM bodies: k = penalty E m / (rho_0 s^2),
//   E the lower Young's modulus of the particle's and the facet's bodies (a fluid's bulk
//   modulus): E s in 3D, E per metre in plane strain, E r_0 per radian in an axisymmetric run
//   (r_0 the particle's initial radius), so that k / m is that of the 3D ball and fixed for the
//   particle (the spring energy's gradient is the force).
// - Time step: Gershgorin row sums of the springs, 2 k / m on the particle and 2 k w_j / m_j on
//   the facet's nodes, over every particle within one spacing of contact (contacts that start
//   within the step are counted before they start), dt = cfl 2 / sqrt(max row).
// - Search: the facets go into cells (sorted cell keys) as large as the largest facet plus the
//   reach; a particle outside the facets' bounding box, grown by the reach, is skipped at once.
//   The search runs in parallel per particle; forces are summed in particle order, so the result
//   does not depend on the thread count.
// - Coulomb friction (coefficient mu): each contact also pushes its particle by mu times its
//   normal force against its sliding over the facet (relative to the facet's velocity at the
//   nearest point), no more than stops that sliding within the step, and the facet's nodes back
//   by the same force; the work it dissipates, |f_t| |sliding speed| dt per step, is added to
//   the contact term.
// - A particle that another solver released (an eroded element become a particle; its id is
//   kReleasedIdBase or above) is born among the surfaces around it, nearer to them than s / 2
//   where the element was crushed, and may stand behind the plane of a facet that it did not
//   come through until that facet turns. So its penetration r - d may grow from one step to the
//   next by no more than its approach to the facet's nearest point (the normal component of the
//   relative velocity, times the step; sliding along the facet leaves d as it is): where it
//   would grow more, its radius shrinks to d + that bound, and no contact starts with a loaded
//   spring (which would add energy). The radius only ever shrinks; it is kept per id, as
//   is the penetration at the end of the step (both in the checkpoint).
// - A facet that erosion removes takes its springs with it: the particle pressed into it meets
//   the facet behind it next step, farther off or not at all, and the energy its spring held
//   would be lost from the balance. Each loaded spring's particle, energy and facet (solver and
//   nodes) are kept from one step to the next (and in the checkpoint). Where a spring's facet
//   has left the surface, the energy it held less what its particle's spring holds now (against
//   the next facet, or none) is booked as `eroded`, as an eroded element's internal energy is.
// - The surface's nodes are not pushed out of the particle bodies: an FE corner
//   sharper than the particle spacing can slip between particles.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "contact/stage.hpp"
#include "geometry/axisymmetric.hpp"
#include "geometry/cell_key.hpp"

namespace shatter {

template <int Dim>
class ParticleSurfaceContact final : public ContactStage<Dim> {
 public:
  struct Options {
    double penalty = 1;         // k as a multiple of E s (3D)
    double friction = 0;        // Coulomb coefficient
    double damping = 0;         // of critical, on the normal (solver/friction.hpp)
    double cfl = 0.9;           // of the springs' step
    bool axisymmetric = false;  // 2D: per radian, (r, z) = (x, y)
  };
  // `particles` and `surfaces` index the solvers passed to apply(); `bodyYoungs` is each deck
  // body's Young's modulus (Pa, > 0), `bodyDensity` its reference density (kg/m^3).
  ParticleSurfaceContact(std::vector<int> particles, std::vector<int> surfaces,
                         std::vector<double> bodyYoungs, std::vector<double> bodyDensity,
                         Options options);

  std::string name() const override { return "particle_surface"; }
  void apply(const std::vector<BodySolver<Dim>*>& solvers, double time, double dt) override;
  double stableStep() const override;
  EnergyTerms energy() const override;
  std::vector<std::pair<std::string, double>> history() const override;
  PhaseSeconds phaseSeconds() const override { return {{"contact_stage", seconds_}}; }
  void save(ArchiveWriter& out) const override;
  void restore(const ArchiveReader& in) override;

 private:
  // Per-radian sums to full-body values in an axisymmetric run.
  double fullBody() const { return options_.axisymmetric ? kFullTurn : 1.0; }

  struct Facet {
    int solver = 0;
    std::array<int, Dim> node{};
    Vec<Dim> normal = Vec<Dim>::Zero();  // unit, outward
    double measure = 0;                  // twice the area (3D), the length (2D)
  };
  struct Hit {
    int facet = -1;
    Vec<Dim> weight = Vec<Dim>::Zero();
    Vec<Dim> normal = Vec<Dim>::Zero();  // the push's direction, unit
    double d = 0;         // distance of the centre from the facet (< 0: behind it), m
    double k = 0;         // spring, N/m (per metre, per radian)
    double r = 0;         // the particle's radius, m
    bool shrunk = false;  // a released particle's radius shrank (see above)
  };

  // The facets' cells (of size `cell`) and the box around them, grown by a cell, for one particle
  // solver's search; `behind`: how deep behind a facet's plane a particle is looked for, m.
  struct Grid {
    double cell = 0, behind = 0;
    Vec<Dim> boxLo, boxHi;
  };
  struct FacetExtent {
    double extent = 0;
    Vec<Dim> lo, hi;
  };
  FacetExtent gatherFacets(const std::vector<BodySolver<Dim>*>& solvers,
                           std::vector<PointView<Dim>>& nodes);
  Hit nearestHit(const PointView<Dim>& p, std::size_t i, const std::vector<PointView<Dim>>& nodes,
                 const Grid& g, double dt) const;

  std::vector<int> particles_, surfaces_;
  std::vector<double> bodyYoungs_, bodyDensity_;
  Options options_;

  std::vector<Facet> facets_;
  CellBuckets cells_;
  std::vector<Hit> hits_;
  // (global id, depth behind its facet's plane, m) of each particle whose contact held it behind
  // the plane at the end of the last step, by id (particles are re-sorted between steps).
  std::vector<std::pair<std::int64_t, double>> behind_;  // per particle of one particle solver
  // Released particles: (id, radius, m) of those whose radius shrank below s / 2, and (id,
  // penetration, m) of those pressed into a facet at the end of the last step; sorted by id.
  std::vector<std::pair<std::int64_t, double>> radius_;
  std::vector<std::pair<std::int64_t, double>> pressed_;
  // The loaded springs at the end of the last step: particle id, energy (J, per metre, per
  // radian) and facet (solver, nodes; -1 for a 2D facet's third), sorted by id.
  struct Spring {
    std::int64_t id = 0;
    double energy = 0;
    std::array<std::int64_t, 4> facet{};
  };
  std::vector<Spring> springs_;
  double erodedSprings_ = 0;                      // the energy of springs whose facet eroded, J
  std::vector<std::vector<Vec<Dim>>> nodeForce_;  // per surface solver, per point
  std::vector<std::vector<double>> nodeRow_;      // per surface solver, per point: N/m
  double maxRow_ = 0;                             // the largest row sum over mass, 1/s^2
  double potential_ = 0;                          // the springs' energy, J
  double frictionWork_ = 0;  // dissipated by friction and damping since the start, J
  std::size_t contacts_ = 0;
  double seconds_ = 0;                 // spent in apply()
  Vec<Dim> force_ = Vec<Dim>::Zero();  // the particles' push on the surfaces, N (per m, per rad)
};

extern template class ParticleSurfaceContact<2>;
extern template class ParticleSurfaceContact<3>;

}  // namespace shatter
