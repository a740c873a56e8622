# expect: 11:25 contact_friction = -0.2 is out of range
problem: bad-fem-friction
dimension: 3
end_time: 1 us
bodies:
  block:
    solver: fem
    material: {density: 7850 kg/m^3, elastic: {young_modulus: 200 GPa, poisson_ratio: 0.29}, eos: {type: linear}, strength: {type: elastic}}
    resolution: 1 mm
    box: {min: [0, 0, 0], max: [2 mm, 2 mm, 2 mm]}
fem: {contact_friction: -0.2}
