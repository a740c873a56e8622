# expect: 10:18 alpha_min needs viscosity_switch
problem: bad-alpha-min-alone
dimension: 1
end_time: 1 us
bodies:
  rod:
    material: copper-ofhc-johnson-cook
    resolution: 0.1 mm
    box: {min: [0], max: [5 mm]}
sph: {alpha_min: 0.05}
