# expect: 9:14 bonded to itself
problem: bad-bonded
dimension: 2
end_time: 1 us
bodies:
  target: {material: westerly-granite, resolution: 1 mm, box: {min: [0, 0], max: [10 mm, 10 mm]}}
  window: {material: pmma, resolution: 1 mm, box: {min: [0, -10 mm], max: [10 mm, 0]}}
bonded:
  - [target, target]
