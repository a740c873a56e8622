# expect: 4:77 parentheses nested deeper than 64
problem: bad-unit-nesting
dimension: 1
end_time: 1 ((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((us))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))
bodies:
  bar: {material: copper-mie-gruneisen, resolution: 1 mm, box: {min: [0], max: [10 mm]}}
