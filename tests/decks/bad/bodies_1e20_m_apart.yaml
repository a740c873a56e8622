# expect: 7:3 more than 10^9 resolutions
problem: bad-bodies-far-apart
dimension: 3
end_time: 1 us
bodies:
  a: {material: aluminium-flyer-seed003, resolution: 1 mm, box: {min: [0, 0, 0], max: [5 mm, 5 mm, 5 mm]}}
  b: {material: aluminium-flyer-seed003, resolution: 1 mm, sphere: {center: [1e20 m, 0, 0], radius: 5 mm}}
