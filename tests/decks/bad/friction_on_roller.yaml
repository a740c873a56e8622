# expect: 11:44 only a stonewall has friction
problem: bad-friction-roller
dimension: 1
end_time: 1 us
bodies:
  rod:
    material: copper-ofhc-johnson-cook
    resolution: 0.1 mm
    box: {min: [0], max: [5 mm]}
boundaries:
  - {type: roller, plane: x = 0, friction: 0.2}
