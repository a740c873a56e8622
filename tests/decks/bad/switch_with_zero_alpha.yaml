# expect: 10:14 viscosity_switch needs alpha > 0
problem: bad-switch-alpha
dimension: 1
end_time: 1 us
bodies:
  rod:
    material: copper-ofhc-johnson-cook
    resolution: 0.1 mm
    box: {min: [0], max: [5 mm]}
sph: {alpha: 0, viscosity_switch: morris-monaghan}
