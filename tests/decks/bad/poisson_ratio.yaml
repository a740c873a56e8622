# expect: 9:55 out of range
problem: bad-poisson
dimension: 1
end_time: 1 us
bodies:
  bar:
    material:
      density: 2700 kg/m^3
      elastic: {young_modulus: 70 GPa, poisson_ratio: 0.5}
      eos: {type: linear}
      strength: {type: elastic}
    resolution: 1 mm
    box: {min: [0], max: [10 mm]}
