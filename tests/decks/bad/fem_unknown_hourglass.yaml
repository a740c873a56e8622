# expect: 11:18 unknown hourglass control
problem: bad-fem-hourglass
dimension: 3
end_time: 1 us
bodies:
  a:
    solver: fem
    material: copper-ofhc-johnson-cook
    resolution: 1 mm
    box: {min: [0, 0, 0], max: [5 mm, 5 mm, 5 mm]}
fem: {hourglass: stiff}
