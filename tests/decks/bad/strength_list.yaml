# expect: 9:17 strength must be a map of keys
problem: bad-strength-list
dimension: 1
end_time: 1 us
bodies:
  bar:
    material:
      preset: copper-mie-gruneisen
      strength: [johnson-cook]
    resolution: 1 mm
    box: {min: [0], max: [10 mm]}
