# expect: 7:15 unknown material 'unobtainium'
problem: bad-material
dimension: 1
end_time: 1 us
bodies:
  bar:
    material: unobtainium
    resolution: 1 mm
    box: {min: [0], max: [10 mm]}
