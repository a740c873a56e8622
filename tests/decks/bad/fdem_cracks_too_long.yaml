# expect: 11:57 do not fit
problem: bad-cracks
dimension: 2
end_time: 1 us
bodies:
  plate:
    solver: fdem
    material: {preset: westerly-granite, failure: {type: none}}
    resolution: 1 mm
    box: {min: [0, 0], max: [10 mm, 5 mm]}
    cracks: {count: 10, min_length: 0.5 mm, max_length: 30 mm}
