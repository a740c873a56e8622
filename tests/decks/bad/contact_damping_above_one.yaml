# expect: 16:24 contact_damping
problem: bad-damping
dimension: 2
end_time: 1 us
bodies:
  charge:
    material: comp-b-jwl
    sphere: {center: [0, 0], radius: 10 mm}
    resolution: 0.5 mm
  casing:
    material: casing-steel-seed002
    solver: fem
    sphere: {center: [0, 0], radius: 12.5 mm, inner_radius: 10 mm}
    resolution: 0.5 mm
detonation: [{point: [0, 0]}]
fem: {contact_damping: 1.5}
