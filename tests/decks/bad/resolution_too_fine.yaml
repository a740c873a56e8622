# expect: 7:17 resolution = 1e-30 m is out of range
problem: bad-resolution
dimension: 1
end_time: 1 us
bodies:
  bar:
    resolution: 1e-30 m
    material: aluminium-flyer-seed003
    box: {min: [0], max: [10 mm]}
