# The casing of comp-b-casing-3d.yaml in plane strain: a cross-section of a long tube, the
# charge (Comp B, a polar lattice of particles at 0.125 mm) detonated along its axis at once and
# the casing (quadrilaterals at 0.25 mm, 10 through the 2.5 mm wall) loaded at normal
# incidence. A reduced model of validation V3 (Moxnes et al. (2014)), a few minutes on 2 cores:
# tests/cli/test_casing_trends.sh runs it with D4 = 0 and with Moxnes et al. (2014)'s D4 = -0.077,
# checks the mass balance and prints the fragments of both.
# Normal incidence is harsher than the 3D model's sliding detonation: the shock reflected at the
# outer surface puts the wall in tension behind it, and at Johnson-Cook's high-triaxiality
# fracture strain (D1 = 0.069) much of the wall fails in spall before the hoop strain does
# (two thirds of the casing erodes), and the D4 fit does not give Moxnes et al. (2014)'s trend.
#   build/shatter run examples/comp-b-casing-2d.yaml
problem: comp-b-casing-2d
dimension: 2
end_time: 20 us
bodies:
  charge:
    material: comp-b-jwl
    resolution: 0.125 mm
    sphere: {center: [0, 0], radius: 10 mm}
    lattice: polar
  casing:
    material:
      preset: casing-steel-seed002
      erosion: {damage: 1, principal_strain: 1}
    solver: fem
    resolution: 0.25 mm
    sphere: {center: [0, 0], radius: 12.5 mm, inner_radius: 10 mm}
detonation:
  - point: [0, 0]
output: {every: 2 us, fields: [velocity, pressure, damage, plastic_strain, body, eroded]}
fem: {contact_penalty: 3, contact_damping: 0.7}
analysis: {fragments: {}}
