# expect: 8:68 damage
problem: bad-fem-erosion-damage
dimension: 3
end_time: 1 us
bodies:
  a:
    solver: fem
    material: {preset: copper-ofhc-johnson-cook, erosion: {damage: 1.5}}
    resolution: 1 mm
    box: {min: [0, 0, 0], max: [5 mm, 5 mm, 5 mm]}
