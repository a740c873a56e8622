# Taylor impact of an OFHC copper bar (Johnson-Cook strength and fracture) on a rigid wall, as
# a body of revolution: a 7.6 mm diameter, 25.4 mm long cylinder at 190 m/s, computed in the
# meridian plane (r, z) = (x, y) with masses per radian (dimension: axisymmetric; the axis x = 0
# is a mirror plane the deck adds by itself). Shows the mushroomed foot, the shortened bar and
# the adiabatic heating of a real cylinder at the cost of a 2D run; totals in summary.json are
# full-body values (2 pi x the per-radian sums), and so is the stonewall's force. Against the
# 3D quarter model at the same spacing (examples/taylor-bar-copper-3d-quarter.yaml, 0.5 mm,
# 80 us, both on a stonewall with Balsara's shear limiter): final length 17.7 mm vs 17.2 mm
# (+2.8 %), foot diameter 12.7 mm vs 15.6 mm (-18.5 %): the foot misses the 3 % agreement the
# method aims at (see tests/verification/test_axisymmetric.cpp). About 10 s on 1 core at
# 0.5 mm, about 2 minutes (estimated: 8x the work) at this deck's 0.25 mm:
#   build/shatter run examples/taylor-bar-copper-axisymmetric.yaml
problem: taylor-bar-copper-axisymmetric
dimension: axisymmetric
end_time: 80 us
bodies:
  bar:
    material: copper-ofhc-johnson-cook
    resolution: 0.25 mm
    box: {min: [0, 0], max: [3.8 mm, 25.4 mm]}
    velocity: [0, -190 m/s]
boundaries:
  - {type: stonewall, plane: y = 0, name: anvil}
gauges:
  tail: {type: velocity, body: bar, at: [0, 25.3 mm]}
output: {every: 10 us, fields: [velocity, pressure, plastic_strain, damage, stress]}
sph: {artificial_stress: 0.3, shear_limiter: balsara}
