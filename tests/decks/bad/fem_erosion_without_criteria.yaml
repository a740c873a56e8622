# expect: 8:59 at least one of plastic_strain
problem: bad-fem-erosion
dimension: 3
end_time: 1 us
bodies:
  a:
    solver: fem
    material: {preset: copper-ofhc-johnson-cook, erosion: {}}
    resolution: 1 mm
    box: {min: [0, 0, 0], max: [5 mm, 5 mm, 5 mm]}
