# expect: 6:71 below a double's normal range
problem: bad-thin-box
dimension: 2
end_time: 1 us
bodies:
  sliver: {material: pmma, resolution: 1 mm, box: {min: [0, 0], max: [1e-320 mm, 10 mm]}}
