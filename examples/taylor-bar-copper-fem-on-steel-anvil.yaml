# The copper Taylor bar of examples/taylor-bar-copper-fem-3d-quarter.yaml (hex8, Johnson-Cook,
# 190 m/s) striking a deformable 4340 steel anvil instead of a rigid wall: two FEM bodies that
# meet through penalty contact. A quarter model (symmetry planes x = 0 and y = 0 clip both
# bodies); the anvil's base is fixed. The bar starts 0.1 mm above the anvil. It ends 18.33 mm long
# (17.3 mm on a rigid wall), the anvil's top face pressed down by up to 0.074 mm. About 70 seconds on
# 2 cores:
#   build/shatter run examples/taylor-bar-copper-fem-on-steel-anvil.yaml
problem: taylor-bar-copper-fem-on-steel-anvil
dimension: 3
end_time: 80 us
bodies:
  bar:
    material: copper-ofhc-johnson-cook
    solver: fem
    resolution: 0.5 mm
    cylinder: {base: [0, 0, 0.1 mm], axis: [0, 0, 1], radius: 3.8 mm, length: 25.4 mm}
    velocity: [0, 0, -190 m/s]
  anvil:
    material: steel-4340-johnson-cook
    solver: fem
    resolution: 0.5 mm
    box: {min: [-10 mm, -10 mm, -8 mm], max: [10 mm, 10 mm, 0]}
boundaries:
  - {type: symmetry, plane: x = 0}
  - {type: symmetry, plane: y = 0}
  - {type: fixed, plane: z = -8 mm}
gauges:
  tail: {type: velocity, body: bar, at: [0.1 mm, 0.1 mm, 25.4 mm]}
output: {every: 10 us, fields: [velocity, pressure, plastic_strain, damage, stress]}
fem: {hourglass: viscous, hourglass_coefficient: 0.1}
