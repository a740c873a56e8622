# expect: 7:13 runs in 2D (quad4, plane strain or axisymmetric) or 3D (hex8)
problem: bad-fem-1d
dimension: 1
end_time: 1 us
bodies:
  rod:
    solver: fem
    material: copper-ofhc-johnson-cook
    resolution: 1 mm
    box: {min: [0], max: [10 mm]}
