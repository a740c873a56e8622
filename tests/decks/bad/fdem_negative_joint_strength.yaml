# expect: 12:34 tensile_strength
problem: bad-joint
dimension: 2
end_time: 1 us
bodies:
  plate:
    solver: fdem
    resolution: 1 mm
    box: {min: [0, 0], max: [10 mm, 5 mm]}
    material:
      preset: westerly-granite
      joints: {tensile_strength: -12.5 MPa, shear_strength: 56.9 MPa, max_opening: 0.018 mm, max_slip: 0.018 mm}
