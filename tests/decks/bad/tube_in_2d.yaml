# expect: 8:90 needs dimension: 3
problem: bad-tube
dimension: 2
end_time: 1 us
bodies:
  casing:
    material: casing-steel-seed002
    cylinder: {base: [0, 0], axis: [1, 0], radius: 12.5 mm, length: 60 mm, inner_radius: 10 mm}
    resolution: 0.5 mm
