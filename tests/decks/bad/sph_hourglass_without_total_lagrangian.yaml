# expect: 10:18 needs formulation: total-lagrangian
problem: bad-tl
dimension: 2
end_time: 1 us
bodies:
  rod:
    material: copper-ofhc-johnson-cook
    resolution: 0.5 mm
    box: {min: [0, 0], max: [5 mm, 5 mm]}
sph: {hourglass: 1}
