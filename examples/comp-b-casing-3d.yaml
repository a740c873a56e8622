# Validation V3 (Moxnes et al. (2014)): an expanding steel casing around a Composition B
# charge, the combination Moxnes et al. (2014) found best: a Lagrangian (FEM) casing around a
# particle (SPH) explosive. Their 25 mm warhead's full geometry is not published, so the casing
# is a canonical tube of its calibre: 25 mm across, a 2.5 mm wall (their 125.6 g casing would be
# 90 mm of this tube), 60 mm long, open at both ends, filled with Comp B (Dobratz & Crawford
# (1985) JWL) and initiated at one end on the axis, as a fuzed round is.
# Casing steel: Moxnes et al. (2014)'s elastic and Johnson-Cook fracture constants with D4 = 0
# (their baseline; comp-b-casing-3d-d4-fit.yaml has their fit D4 = -0.077); its strength is a
# stand-in (materials/casing-steel-seed002.yaml). Elements erode at failure and at a principal
# strain of 1, as Moxnes et al. (2014) did ("We erode the elements at failure ... also applied
# global erosion criteria for strain equal to 1").
# The full tube, no symmetry plane (a plane would set where the casing breaks). The charge is
# a polar lattice (rings of particles, no staircase against the wall) at 0.5 mm, the casing
# hexahedra at 1 mm (3 through the wall): particles at half the element size load each facet
# through several particles. Contact: penalty 3 (the products' modulus at the initial density,
# rho0 D^2 / 4, is a third of that at the CJ state, and the CJ pressure would push particles at
# penalty 1 through the wall) with 0.7 of critical damping (README, particle-surface contact).
#   build/shatter run examples/comp-b-casing-3d.yaml
# About 19 minutes on 2 cores. Fragments are identified at every frame; the fragment table,
# N(m) with its Mott fit and the mass balance are in the run folder (fragments/, summary.json).
problem: comp-b-casing-3d
dimension: 3
end_time: 24 us
bodies:
  charge:
    material: comp-b-jwl
    resolution: 0.5 mm
    cylinder: {base: [0, 0, 0], axis: [0, 0, 1], radius: 10 mm, length: 60 mm}
    lattice: polar
  casing:
    material:
      preset: casing-steel-seed002
      erosion: {damage: 1, principal_strain: 1}
    solver: fem
    resolution: 1 mm
    cylinder:
      {base: [0, 0, 0], axis: [0, 0, 1], radius: 12.5 mm, inner_radius: 10 mm, length: 60 mm}
detonation:
  - point: [0, 0, 0]
gauges:
  casing-mid: {type: velocity, body: casing, at: [12.5 mm, 0, 40 mm]}
output: {every: 2 us, fields: [velocity, pressure, damage, plastic_strain, body, eroded]}
fem: {contact_penalty: 3, contact_damping: 0.7}
analysis: {fragments: {}}
