# expect: 6:3 more than 2^31 - 1 points
problem: bad-particle-count
dimension: 2
end_time: 1 us
bodies:
  plate: {material: aluminium-flyer-seed003, resolution: 1 mm,
          box: {min: [0, 0], max: [100 km, 100 km]}}
