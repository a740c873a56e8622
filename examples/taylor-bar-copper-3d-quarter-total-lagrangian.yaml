# The copper Taylor bar of taylor-bar-copper-3d-quarter.yaml (OFHC copper, Johnson-Cook, 7.6 mm
# diameter, 25.4 mm, 190 m/s onto a stonewall, a quarter with symmetry planes x = 0 and y = 0)
# in the total-Lagrangian SPH formulation: kernels and neighbours stay those of the initial
# lattice, so the plastic flow cannot band along it and no artificial stress is needed. The
# stonewall is a penalty plane on the particles' faces. Energy (with the hourglass control's work)
# holds to 1.4e-4. Final length 17.65 mm, foot diameter 13.0 mm at 80 us (0.4 mm: 17.58 mm,
# 13.2 mm; hex8 FEM at 0.5 mm: 17.29 mm, 13.65 mm). About 40 s on 2 cores at 0.5 mm:
#   build/shatter run examples/taylor-bar-copper-3d-quarter-total-lagrangian.yaml
problem: taylor-bar-copper-3d-quarter-total-lagrangian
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
sph: {formulation: total-lagrangian, shear_limiter: balsara}
