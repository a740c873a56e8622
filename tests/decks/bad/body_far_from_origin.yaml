# expect: 6:3 more than 10^9 resolutions
problem: bad-far-body
dimension: 2
end_time: 1 us
bodies:
  ball: {material: aluminium-flyer-seed003, resolution: 1 mm,
         sphere: {center: [-1e308 mm, 0], radius: 5 mm}}
