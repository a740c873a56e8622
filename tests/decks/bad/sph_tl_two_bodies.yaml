# expect: 10:3 would meet in contact
problem: bad-tl-bodies
dimension: 2
end_time: 1 us
bodies:
  a:
    material: copper-ofhc-johnson-cook
    resolution: 0.5 mm
    box: {min: [0, 0], max: [5 mm, 5 mm]}
  b:
    material: copper-ofhc-johnson-cook
    resolution: 0.5 mm
    box: {min: [0, 6 mm], max: [5 mm, 11 mm]}
sph: {formulation: total-lagrangian}
