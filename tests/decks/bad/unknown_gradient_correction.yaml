# expect: 10:28 gradient_correction must be true, false or consistent
problem: bad-gradient-correction
dimension: 1
end_time: 1 us
bodies:
  rod:
    material: copper-ofhc-johnson-cook
    resolution: 0.1 mm
    box: {min: [0], max: [5 mm]}
sph: {gradient_correction: full}
