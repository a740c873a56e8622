# expect: 12:3 which move as updated-Lagrangian SPH
problem: bad-to-particles-total-lagrangian
dimension: 2
end_time: 1 us
sph: {formulation: total-lagrangian}
bodies:
  rod:
    solver: fem
    material: s2-tool-steel-seed001
    resolution: 0.5 mm
    box: {min: [0, 4 mm], max: [1 mm, 6 mm]}
  plate:
    solver: fem
    material: {preset: aluminium-6061-mie-gruneisen, erosion: {plastic_strain: 0.5, to_particles: true}}
    resolution: 0.5 mm
    box: {min: [0, 0], max: [4 mm, 4 mm]}
