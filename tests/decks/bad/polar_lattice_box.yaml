# expect: 9:14 polar lattice fills
problem: bad-polar
dimension: 3
end_time: 1 us
bodies:
  charge:
    material: comp-b-jwl
    box: {min: [0, 0, 0], max: [10 mm, 10 mm, 10 mm]}
    lattice: polar
    resolution: 0.5 mm
detonation:
  - point: [0, 0, 0]
