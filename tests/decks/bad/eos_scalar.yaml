# expect: 7:43 eos must be a map of keys such as {type: linear
problem: bad-eos-scalar
dimension: 1
end_time: 1 us
bodies:
  bar:
    material: {density: 2700 kg/m^3, eos: linear}
    resolution: 1 mm
    box: {min: [0], max: [10 mm]}
