# expect: 7:3 a key must be a single name
problem: bad-key-map
dimension: 1
end_time: 1 us
bodies:
  bar: {material: copper-mie-gruneisen, resolution: 1 mm, box: {min: [0], max: [10 mm]}}
  [a, b]: {material: copper-mie-gruneisen, resolution: 1 mm, box: {min: [0], max: [10 mm]}}
