# expect: 7:13 a hollow sphere or ring is not meshed yet
problem: bad-fem-ring
dimension: 2
end_time: 1 us
bodies:
  ring:
    solver: fem
    material: copper-ofhc-johnson-cook
    resolution: 1 mm
    sphere: {center: [0, 0], radius: 5 mm, inner_radius: 3 mm}
