# expect: 6:3 less than half its resolution
problem: bad-thin-body
dimension: 2
end_time: 1 us
bodies:
  ball: {material: aluminium-flyer-seed003, resolution: 1 mm,
         sphere: {center: [0, 0], radius: 1e-300 m}}
