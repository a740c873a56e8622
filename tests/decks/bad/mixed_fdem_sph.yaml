# expect: 11:3 no contact between those solvers
problem: bad-mixed-solvers
dimension: 2
end_time: 1 us
bodies:
  flyer:
    material: aluminium-flyer-seed003
    resolution: 0.5 mm
    box: {min: [0, 4 mm], max: [4 mm, 6 mm]}
    velocity: [0, -50 m/s]
  target:
    solver: fdem
    material: aluminium-flyer-seed003
    resolution: 0.5 mm
    box: {min: [0, 0], max: [4 mm, 4 mm]}
