# expect: 6:53 resolution: number out of range
problem: bad-overflow
dimension: 1
end_time: 1 us
bodies:
  bar: {material: copper-mie-gruneisen, resolution: 1e400 mm, box: {min: [0], max: [10 mm]}}
