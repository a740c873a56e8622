# expect: 14:12 out of range
problem: bad-jc
dimension: 1
end_time: 1 us
bodies:
  bar:
    material:
      density: 7830 kg/m^3
      elastic: {young_modulus: 200 GPa, poisson_ratio: 0.29}
      eos: {type: linear}
      strength:
        type: johnson-cook
        a: 792 MPa
        n: -0.26
        b: 510 MPa
        melt_temperature: 1793 K
    resolution: 1 mm
    box: {min: [0], max: [10 mm]}
