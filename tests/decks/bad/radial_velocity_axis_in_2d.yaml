# expect: 9:39 unknown key 'axis'
problem: bad-radial
dimension: 2
end_time: 1 us
bodies:
  ring:
    material: casing-steel-seed002
    sphere: {center: [0, 0], radius: 50 mm, inner_radius: 49 mm}
    radial_velocity: {speed: 100 m/s, axis: [0, 1]}
    resolution: 0.5 mm
