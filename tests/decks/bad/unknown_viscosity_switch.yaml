# expect: 10:25 unknown viscosity switch
problem: bad-viscosity-switch
dimension: 1
end_time: 1 us
bodies:
  rod:
    material: copper-ofhc-johnson-cook
    resolution: 0.1 mm
    box: {min: [0], max: [5 mm]}
sph: {viscosity_switch: cullen}
