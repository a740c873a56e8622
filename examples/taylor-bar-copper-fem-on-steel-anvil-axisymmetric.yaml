# examples/taylor-bar-copper-fem-on-steel-anvil.yaml as a body of revolution: the copper Taylor
# bar (Johnson-Cook, 190 m/s) striking a deformable 4340 steel anvil, two axisymmetric FEM bodies
# (four-node quadrilaterals in the meridian plane (r, z) = (x, y), 0.5 mm) that meet through
# node-to-segment penalty contact. The anvil is a disc 20 mm across and 8 mm thick with its base
# fixed; the bar starts 0.1 mm above it. The axis x = 0 is the roller plane the deck adds by
# itself. A few seconds on 1 core:
#   build/shatter run examples/taylor-bar-copper-fem-on-steel-anvil-axisymmetric.yaml
problem: taylor-bar-copper-fem-on-steel-anvil-axisymmetric
dimension: axisymmetric
end_time: 80 us
bodies:
  bar:
    material: copper-ofhc-johnson-cook
    solver: fem
    resolution: 0.5 mm
    box: {min: [0, 0.1 mm], max: [3.8 mm, 25.5 mm]}
    velocity: [0, -190 m/s]
  anvil:
    material: steel-4340-johnson-cook
    solver: fem
    resolution: 0.5 mm
    box: {min: [0, -8 mm], max: [10 mm, 0]}
boundaries:
  - {type: fixed, plane: y = -8 mm}
gauges:
  tail: {type: velocity, body: bar, at: [0.1 mm, 25.5 mm]}
output: {every: 10 us, fields: [velocity, pressure, plastic_strain, damage, stress]}
fem: {hourglass: viscous, hourglass_coefficient: 0.1}
