# The copper Taylor bar of examples/taylor-bar-copper-3d-quarter.yaml with hex8 finite elements
# (solver: fem): a quarter of the 7.6 mm diameter, 25.4 mm long OFHC copper cylinder (Johnson-Cook
# strength and fracture) at 190 m/s onto a rigid wall, meshed as an O-grid of 0.5 mm elements and
# clipped to x >= 0, y >= 0 by the symmetry planes. The wall z = 0 is a frictionless stonewall:
# it pushes the nodes that reach it (a penalty spring) and never pulls, so the bar can rebound;
# its force on the quarter model is the history's fem_anvil_force_N. About 15 seconds on 1 core:
#   build/shatter run examples/taylor-bar-copper-fem-3d-quarter.yaml
problem: taylor-bar-copper-fem-3d-quarter
dimension: 3
end_time: 80 us
bodies:
  bar:
    material: copper-ofhc-johnson-cook
    solver: fem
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
fem: {hourglass: viscous, hourglass_coefficient: 0.1}
