# expect: 7:56 duplicate key 'resolution'
problem: bad-duplicate-nested
dimension: 1
end_time: 1 us
bodies:
  bar:
    {material: copper-mie-gruneisen, resolution: 1 mm, resolution: 2 mm, box: {min: [0], max: [10 mm]}}
