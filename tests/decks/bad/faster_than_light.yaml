# expect: 7:62 moves at 1e+300 m/s
problem: bad-velocity
dimension: 2
end_time: 1 us
bodies:
  flyer: {material: aluminium-flyer-seed003, resolution: 1 mm,
          box: {min: [0, 0], max: [10 mm, 10 mm]}, velocity: [0, -1e300 m/s]}
