# expect: 11:47 velocity = 2e5 m/s is out of range
problem: bad-wall-speed
dimension: 1
end_time: 1 us
bodies:
  rod:
    material: copper-ofhc-johnson-cook
    resolution: 0.1 mm
    box: {min: [0], max: [5 mm]}
boundaries:
  - {type: stonewall, plane: x = 0, velocity: 2e5 m/s}
