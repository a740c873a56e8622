# expect: 15:11 not bonded yet
problem: bad-fem-bonded
dimension: 3
end_time: 1 us
bodies:
  a:
    solver: fem
    material: copper-ofhc-johnson-cook
    resolution: 1 mm
    box: {min: [0, 0, 0], max: [5 mm, 5 mm, 5 mm]}
  b:
    material: copper-ofhc-johnson-cook
    resolution: 1 mm
    box: {min: [0, 0, 6 mm], max: [5 mm, 5 mm, 11 mm]}
bonded: [[a, b]]
