# expect: 7:13 a hollow sphere is not meshed in hexahedra yet
problem: bad-fem-sphere
dimension: 3
end_time: 1 us
bodies:
  ball:
    solver: fem
    material: copper-ofhc-johnson-cook
    resolution: 1 mm
    sphere: {center: [0, 0, 0], radius: 5 mm, inner_radius: 3 mm}
