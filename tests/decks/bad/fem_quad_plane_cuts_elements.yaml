# expect: 12:5 cuts through its elements
problem: bad-fem-quad-clip
dimension: 2
end_time: 1 us
bodies:
  disc:
    solver: fem
    material: copper-ofhc-johnson-cook
    resolution: 1 mm
    sphere: {center: [0, 0], radius: 5 mm}
boundaries:
  - {type: symmetry, plane: x = 0.3 mm}
