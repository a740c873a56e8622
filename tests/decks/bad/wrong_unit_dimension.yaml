# expect: 10:21 expected a velocity
problem: bad-unit
dimension: 1
end_time: 1 us
bodies:
  bar:
    material: aluminium-flyer-seed003
    resolution: 1 mm
    box: {min: [0], max: [10 mm]}
    velocity: [91.5 MPa]
