# expect: 11:30 hourglass_coefficient
problem: bad-fem-hourglass-coefficient
dimension: 3
end_time: 1 us
bodies:
  a:
    solver: fem
    material: copper-ofhc-johnson-cook
    resolution: 1 mm
    box: {min: [0, 0, 0], max: [5 mm, 5 mm, 5 mm]}
fem: {hourglass_coefficient: 0.9}
