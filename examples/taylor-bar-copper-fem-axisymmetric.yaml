# The copper Taylor bar of examples/taylor-bar-copper-fem-3d-quarter.yaml as a body of revolution
# with four-node axisymmetric finite elements (solver: fem, dimension: axisymmetric): the
# 7.6 mm diameter, 25.4 mm long OFHC copper cylinder (Johnson-Cook strength and fracture) at
# 190 m/s onto a frictionless stonewall, meshed in the meridian plane (r, z) = (x, y) with
# 0.5 mm quadrilaterals; the axis x = 0 is the roller plane the deck adds by itself. Masses and
# energies are per radian inside; summary.json's totals and the wall's force are full-body
# values. About a second on 1 core:
#   build/shatter run examples/taylor-bar-copper-fem-axisymmetric.yaml
problem: taylor-bar-copper-fem-axisymmetric
dimension: axisymmetric
end_time: 80 us
bodies:
  bar:
    material: copper-ofhc-johnson-cook
    solver: fem
    resolution: 0.5 mm
    box: {min: [0, 0], max: [3.8 mm, 25.4 mm]}
    velocity: [0, -190 m/s]
boundaries:
  - {type: stonewall, plane: y = 0, name: anvil}
gauges:
  tail: {type: velocity, body: bar, at: [0.1 mm, 25.3 mm]}
output: {every: 10 us, fields: [velocity, pressure, plastic_strain, damage, stress]}
fem: {hourglass: viscous, hourglass_coefficient: 0.1}
