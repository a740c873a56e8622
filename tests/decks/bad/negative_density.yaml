# expect: 7:25 out of range
problem: bad-density
dimension: 1
end_time: 1 us
bodies:
  bar:
    material: {density: -2700 kg/m^3, eos: {type: linear, bulk_modulus: 70 GPa}}
    resolution: 1 mm
    box: {min: [0], max: [10 mm]}
