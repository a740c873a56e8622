# expect: 7:17 writes more than 100000 frames
problem: bad-output-every
dimension: 1
end_time: 1 us
bodies:
  bar: {material: copper-mie-gruneisen, resolution: 1 mm, box: {min: [0], max: [10 mm]}}
output: {every: 1e-300 s}
