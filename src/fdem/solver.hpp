// SPDX-License-Identifier: Apache-2.0
// The combined finite-discrete element method in 2D plane strain (Munjiza 2004, "The Combined
// Finite-Discrete Element Method"; as used in Chau et al. (2020) section 2):
//
// - Elements: constant-strain triangles, updated Lagrangian. The velocity gradient of a
//   triangle, L = sum_a v_a (x) grad N_a at the mid-step configuration, goes to the shared
//   material update (Material::update, so every strength and failure model of the library
//   works), whose Cauchy stress gives the nodal forces f_a = -A sigma grad N_a (per metre of
//   thickness). Lumped masses, central differences (the run's drift / evaluate / kick).
//   Optional viscous damping adds damping * rho c_L h D to the stress.
// - Joints: a body whose material has `joints:` has its own three nodes per triangle, and a
//   cohesive joint on every interior edge (material/cohesive.hpp) with Gauss points along it.
//   The opening and slip at a point are those of the two faces; the tractions act on both faces,
//   equal and opposite, so a joint conserves momentum exactly. Penalties p_n = p_t =
//   joint_penalty E / h. A joint whose every point reached damage 1 is broken: it becomes two
//   crack faces and never heals. A body without joints is a conforming mesh (shared nodes).
//   Bonded bodies are tied along matching faces by elastic joints that never break.
// - Contact: a node of a surface (a body's boundary or a broken joint's face) that lies inside a
//   triangle of another element is pushed out through that triangle's nearest face when that
//   face is a surface, by contact_penalty E d (d the depth), with Coulomb friction; the reaction
//   goes to the face's nodes with the same weights, so momentum is conserved to round-off. The
//   candidate triangles come from a cell search (cells of the largest element size, sorted keys),
//   linear in the number of surface elements apart from the sort.
// - Energy: kinetic, internal (the triangles' specific energy), the elastic energy the joints
//   hold, the joint work dissipated in fracture, and the work done on contacts (trapezoidal
//   sums of force x displacement).
// - Parallel: every loop writes only its own element's or node's entries, and nodes gather
//   their forces in a fixed order, so results do not depend on the thread count.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "fdem/options.hpp"
#include "geometry/cell_key.hpp"
#include "geometry/velocity_field.hpp"
#include "material/cohesive.hpp"
#include "material/material.hpp"
#include "mesh/triangles.hpp"
#include "solver/nodal_solver.hpp"

namespace shatter::fdem {

class Solver final : public NodalSolver<2> {
 public:
  Solver(const Options& options, std::vector<Material> materials,
         std::vector<std::string> bodyNames);

  // Adds body `body` (index into the deck's bodies) meshed by `mesh`, of element size `size` (m),
  // its nodes moving at `velocity` (at each node's position) with specific internal energy `e0`.
  // Joints when the material has them.
  void addBody(const TriMesh& mesh, int body, int material, const VelocityField<2>& velocity,
               double e0, double size);
  // Ties two bodies along their coincident faces (nodes within 1e-6 of the element size); throws
  // InputError when they share no face.
  void tie(int bodyA, int bodyB, const SourceLocation& where);
  // A roller (one velocity component held at zero) or a fixed plane (both): nodes within 1e-6 of
  // the element size of the plane x_axis = position.
  void addPlane(int axis, double position, bool fixed);
  // Holds the velocity of node n at `velocity` in the components of `mask` (bit 0: x, bit 1: y):
  // a driven boundary.
  void holdNode(std::size_t n, const Vec2& velocity, std::uint8_t mask = 3);
  // Breaks the joints along `count` cracks of body `body` (Chau et al. (2020) eq. (2)); returns how
  // many joints started broken.
  std::size_t seedCracks(int body, const CrackSpec& spec);
  // Numbers the points from `firstId`, lays out the gather lists; call after the bodies.
  void finalise(std::int64_t firstId);

  std::string name() const override { return kName; }
  WorkItems workItems() const override { return {"triangles", tri_.size()}; }
  void initialise() override;
  double stableStep() const override;
  void drift(double dt) override;
  void evaluate(double time, double dt) override;
  void kick(double time, double dt) override;

  std::vector<FieldView> fields() const override;
  CellView cells() const override;
  void save(ArchiveWriter& out) const override;
  void restore(const ArchiveReader& in, double time, double dt, long steps) override;
  EnergyTerms energy() const override;
  std::vector<std::pair<std::string, double>> history() const override;
  PhaseSeconds phaseSeconds() const override;
  std::size_t memoryBytes() const override;
  StepLimit stepLimit() const override;
  void pieces(const LinkRule& rule, Pieces<2>& out) const override;

  static std::vector<std::string> fieldNames();

  // Inspection (tests, summary).
  std::size_t nodeCount() const { return x_.size(); }
  std::size_t triangleCount() const { return tri_.size(); }
  std::size_t jointCount() const { return joint_.size(); }
  std::size_t brokenJoints() const;
  std::size_t initiallyBroken() const { return initiallyBroken_; }
  double crackLength() const;  // total initial length of the broken joints, m
  std::size_t contactCount() const { return contacts_.size(); }
  const std::vector<Vec2>& positions() const { return x_; }
  std::vector<Vec2>& velocities() { return v_; }
  const std::vector<std::array<int, 3>>& triangles() const { return tri_; }
  const PointState& state(std::size_t t) const { return state_[t]; }

 private:
  struct Joint {
    std::array<int, 4> node;  // a1, b1 (a counter-clockwise edge of tri[0]); a2, b2 facing them
    std::array<int, 2> tri;
    std::array<std::uint8_t, 2> edge;  // the local edge of each triangle
    int law = -1;                      // index into laws_; -1: a tie (elastic, never breaks)
    double length0 = 0;
    double penalty = 0;  // tie penalty, Pa/m
  };
  struct Contact {
    int node, a, b;  // the node and the face (a, b) it pushes on
    double s;        // position of the node's projection on the face, 0 at a
    Vec2 force;      // on the node; -force goes to the face
  };

  void triangleForces(double time, double dt);
  void jointForces();
  void findContacts(double dt);
  void refreshSurface();
  void gatherForces();
  void publishNodes();
  void applyConstraints(std::vector<Vec2>& field) const;
  // Throws InstabilityError naming the first inverted or non-finite triangle, or the first node
  // with a non-finite position or velocity when `nodesWrong` (a scan the caller fused into its
  // own pass over the nodes) says there is one.
  void checkState(double time, bool nodesWrong) const;
  double youngModulus(int material) const;
  void markSurface(const Joint& j);
  double jointElasticEnergy() const;  // what the joints hold, J/m (recoverableEnergy summed)

  Options options_;
  std::vector<Material> materials_;
  std::vector<std::string> bodyNames_;
  std::vector<CohesiveLaw> laws_;
  std::vector<double> lawPenalty_;  // p_n of each law, Pa/m (time step)
  std::vector<double> gaussS_, gaussW_;

  // Nodes.
  std::vector<Vec2> dx_;
  std::vector<Vec2> fJoint_, fContact_;        // last evaluation's joint and contact forces
  std::vector<Vec2> fJointOld_, fContactOld_;  // the evaluation before (work over a step)
  std::vector<double> nodeStiffness_, jointStiffness_;  // N/m per m: joints + contact, joints
  std::vector<Vec2> held_;                              // the held velocity components
  std::vector<std::int64_t> vertex_;  // the mesh vertex a node sits on (coincident nodes share it)
  std::int64_t vertexCount_ = 0;

  // Triangles.
  std::vector<std::array<int, 3>> tri_;
  std::vector<std::int32_t> triMaterial_, triBody_;
  std::vector<std::uint8_t> surface_;  // bit k: edge k (nodes k, k+1) is a boundary or crack face
  std::vector<double> area0_, mass_, rho_, size_, omega2_;
  std::vector<PointState> state_;
  std::vector<std::array<Vec2, 3>> triForce_;

  // Joints.
  std::vector<Joint> joint_;
  std::vector<double> jointDamage_;                 // integrationPoints per joint
  std::vector<double> jointSlip_;                   // plastic slip, integrationPoints per joint
  std::vector<double> jointMaxDamage_, triDamage_;  // for the published node damage
  std::vector<std::uint8_t> broken_;
  std::vector<std::array<Vec2, 4>> jointForce_;

  // Gather lists: node n's triangle corners triEntries_[triOffsets_[n] .. triOffsets_[n+1]) as
  // 3 t + k, its joint slots as 4 j + k.
  std::vector<std::int32_t> triJoint_;  // 3 t + k: the joint on edge k of triangle t, or -1
  std::vector<std::int32_t> triOffsets_, triEntries_, jointOffsets_, jointEntries_;

  std::vector<Contact> contacts_;
  std::vector<std::vector<Contact>> threadContacts_;
  CellBuckets cellTriangles_;  // surface faces (3 t + k) by the cells they cover
  std::vector<std::int32_t> surfaceNodes_, surfaceTris_;  // in index order
  bool surfaceDirty_ = true;  // a face became a surface since the lists were made
  std::vector<double> blockSums_;

  // Per body during set-up: its mesh and the joint of each mesh edge (crack seeding).
  struct BodyMesh {
    int body = -1;
    TriMesh mesh;
    std::vector<std::pair<std::pair<int, int>, int>> edgeJoint;  // sorted (mesh edge, joint)
  };
  std::vector<BodyMesh> meshes_;
  mutable std::vector<std::int32_t> intCache_;
  std::vector<std::uint8_t> bad_;  // per triangle: 1 inverted, 2 non-finite stress

  std::size_t initiallyBroken_ = 0;         // joints of pre-existing cracks
  double jointWork_ = 0, contactWork_ = 0;  // work done on joints and contacts, J/m
  struct Times {
    double elements = 0, joints = 0, contact = 0, integration = 0;
  };
  mutable Times times_;
};

}  // namespace shatter::fdem
