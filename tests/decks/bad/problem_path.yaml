# expect: 2:10 a file or folder name cannot hold '/'
problem: ../../x
dimension: 1
end_time: 1 us
bodies:
  bar: {material: copper-mie-gruneisen, resolution: 1 mm, box: {min: [0], max: [10 mm]}}
