# expect: 10:52 wall_penalty
problem: bad-tl
dimension: 2
end_time: 1 us
bodies:
  rod:
    material: copper-ofhc-johnson-cook
    resolution: 0.5 mm
    box: {min: [0, 0], max: [5 mm, 5 mm]}
sph: {formulation: total-lagrangian, wall_penalty: 0}
