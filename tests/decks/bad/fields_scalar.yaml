# expect: 7:18 fields must be a list
problem: bad-fields-scalar
dimension: 1
end_time: 1 us
bodies:
  bar: {material: copper-mie-gruneisen, resolution: 1 mm, box: {min: [0], max: [10 mm]}}
output: {fields: stress}
