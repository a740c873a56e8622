# expect: 7:13 runs in 3D
problem: bad-fem-2d
dimension: 2
end_time: 1 us
bodies:
  plate:
    solver: fem
    material: copper-ofhc-johnson-cook
    resolution: 1 mm
    box: {min: [0, 0], max: [10 mm, 5 mm]}
