# Taylor impact of an OFHC copper bar (Johnson-Cook strength and fracture) on a rigid wall in
# 3D: a quarter of the 7.6 mm diameter, 25.4 mm long cylinder at 190 m/s, with symmetry planes
# x = 0 and y = 0. The wall z = 0 is a stonewall: it pushes and never pulls, so the bar can
# rebound, and its force (on the quarter model: a quarter of the whole bar's) is the history's
# sph_anvil_force_N, plotted in plots/sph_anvil_force.png. Balsara's shear limiter keeps the
# artificial viscosity out of the plastic flow (README, the energy audit). Energy holds to 3e-5.
# Final length 17.2 mm, foot diameter 15.6 mm at 80 us (hex8 FEM: 17.3 mm, 13.6 mm). About 30 s
# on 2 cores at 0.5 mm:
#   build/shatter run examples/taylor-bar-copper-3d-quarter.yaml
problem: taylor-bar-copper-3d-quarter
dimension: 3
end_time: 80 us
bodies:
  bar:
    material: copper-ofhc-johnson-cook
    resolution: 0.5 mm
    cylinder: {base: [0, 0, 0], axis: [0, 0, 1], radius: 3.8 mm, length: 25.4 mm}
    velocity: [0, 0, -190 m/s]
boundaries:
  - {type: symmetry, plane: x = 0}
  - {type: symmetry, plane: y = 0}
  - {type: stonewall, plane: z = 0, name: anvil}
gauges:
  tail: {type: velocity, body: bar, at: [0.1 mm, 0.1 mm, 25.3 mm]}
output: {every: 10 us, fields: [velocity, pressure, plastic_strain, damage, stress]}
sph: {artificial_stress: 0.3, shear_limiter: balsara}
