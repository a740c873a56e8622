# expect: 10:65 alpha_min
problem: bad-alpha-min
dimension: 1
end_time: 1 us
bodies:
  rod:
    material: copper-ofhc-johnson-cook
    resolution: 0.1 mm
    box: {min: [0], max: [5 mm]}
sph: {alpha: 0.5, viscosity_switch: morris-monaghan, alpha_min: 0.8}
