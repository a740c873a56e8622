# expect: 7:15 applies to a body with solver: fem
problem: bad-erosion-sph
dimension: 3
end_time: 1 us
bodies:
  a:
    material: {preset: copper-ofhc-johnson-cook, erosion: {plastic_strain: 1}}
    resolution: 1 mm
    box: {min: [0, 0, 0], max: [5 mm, 5 mm, 5 mm]}
