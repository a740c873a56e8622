# expect: 13:5 a stonewall acts on
problem: bad-stonewall-fdem
dimension: 2
end_time: 1 us
bodies:
  plate:
    solver: fdem
    material: westerly-granite
    resolution: 1 mm
    box: {min: [0, 0], max: [10 mm, 5 mm]}
    velocity: [0, -10 m/s]
boundaries:
  - {type: stonewall, plane: y = 0}
