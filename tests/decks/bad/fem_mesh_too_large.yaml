# expect: 7:3 more than 2^31 - 1 points
problem: bad-fem-size
dimension: 3
end_time: 1 us
bodies:
  bar: {solver: fem, material: steel-4340-johnson-cook, resolution: 0.5 mm, box: {min: [0, 0, 0], max: [5 mm, 5 mm, 5 mm]}}
  anvil:
    material: steel-4340-johnson-cook
    solver: fem
    resolution: 0.01 mm
    box: {min: [-10 mm, -10 mm, -8 mm], max: [10 mm, 10 mm, 0]}
