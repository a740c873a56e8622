# expect: 12:5 cuts through its elements
problem: bad-fem-plane-cut
dimension: 3
end_time: 1 us
bodies:
  bar:
    solver: fem
    material: copper-ofhc-johnson-cook
    resolution: 1 mm
    cylinder: {base: [0, 0, 0], axis: [0, 0, 1], radius: 3 mm, length: 10 mm}
boundaries:
  - {type: symmetry, plane: x = 0.3 mm}
