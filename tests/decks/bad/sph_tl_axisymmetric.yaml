# expect: 10:20 not yet in axisymmetric
problem: bad-tl
dimension: axisymmetric
end_time: 1 us
bodies:
  rod:
    material: copper-ofhc-johnson-cook
    resolution: 0.5 mm
    box: {min: [0, 0], max: [5 mm, 5 mm]}
sph: {formulation: total-lagrangian}
