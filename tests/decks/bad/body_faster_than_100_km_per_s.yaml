# expect: 9:15 moves at 4.83e+06 m/s
problem: bad-speed
dimension: 2
end_time: 1 us
bodies:
  sphere:
    material: s2-tool-steel-seed001
    resolution: 0.5 mm
    velocity: [0, -4830000.0 m/s]
    sphere: {center: [0, 3 mm], radius: 2 mm}
