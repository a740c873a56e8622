# Colliding rubber rings (Gray, Monaghan & Swift 2001, Comput. Methods Appl. Mech. Engrg. 190,
# section 6.2): two elastic rings, inner radius 3 cm, outer 4 cm, each moving at 0.059 c0 =
# 50.3 m/s toward the other. With the artificial stress (epsilon = 0.3, n = 4) they bounce back
# whole; with `artificial_stress: 0` the tensile instability makes particles clump.
# Runs in under a minute on 2 cores:  build/shatter run examples/colliding-rubber-rings.yaml
problem: colliding-rubber-rings
dimension: 2
end_time: 2 ms
# The rings meet in contact (no tension between them), so they can part again.
sph: {artificial_stress: 0.3, artificial_stress_exponent: 4}
bodies:
  left:
    material: rubber-gray2001
    resolution: 1 mm
    sphere: {center: [-45 mm, 0], radius: 40 mm, inner_radius: 30 mm}
    velocity: [50.27 m/s, 0]
  right:
    material: rubber-gray2001
    resolution: 1 mm
    sphere: {center: [45 mm, 0], radius: 40 mm, inner_radius: 30 mm}
    velocity: [-50.27 m/s, 0]
gauges:
  left-ring: {type: velocity, body: left, at: [-85 mm, 0]}
output: {every: 0.1 ms, fields: [velocity, pressure, stress, body]}
