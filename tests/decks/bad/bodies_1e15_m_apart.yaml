# expect: 7:3 more than 10^9 resolutions
problem: bad-bodies-apart
dimension: 2
end_time: 1 us
bodies:
  a: {material: aluminium-flyer-seed003, resolution: 1 mm, sphere: {center: [0, 0], radius: 5 mm}}
  b: {material: aluminium-flyer-seed003, resolution: 1 mm, sphere: {center: [1e15 m, 0], radius: 5 mm}}
