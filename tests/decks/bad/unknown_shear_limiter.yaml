# expect: 10:22 unknown shear limiter
problem: bad-shear-limiter
dimension: 1
end_time: 1 us
bodies:
  rod:
    material: copper-ofhc-johnson-cook
    resolution: 0.1 mm
    box: {min: [0], max: [5 mm]}
sph: {shear_limiter: morris}
