# Taylor impact of an OFHC copper bar (Johnson-Cook strength and fracture) on a rigid wall,
# plane strain: a 7.6 mm wide, 25.4 mm long bar at 190 m/s. Shows plastic mushrooming, adiabatic
# heating and Johnson-Cook damage at the impact face. About 30 s on 2 cores:
#   build/shatter run examples/taylor-bar-copper.yaml
problem: taylor-bar-copper
dimension: 2
end_time: 60 us
bodies:
  bar:
    material: copper-ofhc-johnson-cook
    resolution: 0.25 mm
    box: {min: [-3.8 mm, 0], max: [3.8 mm, 25.4 mm]}
    velocity: [0, -190 m/s]
boundaries:
  - {type: fixed, plane: y = 0}
gauges:
  tail: {type: velocity, body: bar, at: [0, 25.3 mm]}
output: {every: 10 us, fields: [velocity, pressure, plastic_strain, damage, stress]}
sph: {artificial_stress: 0.3}
