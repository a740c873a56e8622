# Validation V3, as comp-b-casing-3d.yaml but with Moxnes et al. (2014)'s fitted D4 = -0.077: the
# fracture strain falls with the strain rate (1 + D4 ln(rate / 1 /s): 0.15 of its quasi-static
# value at 6e4 /s, the casing's hoop rate here; no point fails before it strains plastically).
# Moxnes et al. (2014) found it gives more and smaller fragments, closer to their warhead's.
#   build/shatter run examples/comp-b-casing-3d-d4-fit.yaml
problem: comp-b-casing-3d-d4-fit
dimension: 3
end_time: 24 us
bodies:
  charge:
    material: comp-b-jwl
    resolution: 0.5 mm
    cylinder: {base: [0, 0, 0], axis: [0, 0, 1], radius: 10 mm, length: 60 mm}
    lattice: polar
  casing:
    material:
      preset: casing-steel-seed002
      erosion: {damage: 1, principal_strain: 1}
      failure: {type: johnson-cook, d1: 0.069, d2: 10.80, d3: -4.8, d4: -0.077,
                room_temperature: 300 K, melt_temperature: 1800 K}
    solver: fem
    resolution: 1 mm
    cylinder:
      {base: [0, 0, 0], axis: [0, 0, 1], radius: 12.5 mm, inner_radius: 10 mm, length: 60 mm}
detonation:
  - point: [0, 0, 0]
gauges:
  casing-mid: {type: velocity, body: casing, at: [12.5 mm, 0, 40 mm]}
output: {every: 2 us, fields: [velocity, pressure, damage, plastic_strain, body, eroded]}
fem: {contact_penalty: 3, contact_damping: 0.7}
analysis: {fragments: {}}
