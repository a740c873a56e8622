# expect: 5:1 duplicate key 'end_time'
problem: bad-duplicate
dimension: 1
end_time: 1 us
end_time: 2 us
bodies:
  bar: {material: copper-mie-gruneisen, resolution: 1 mm, box: {min: [0], max: [10 mm]}}
