# expect: 12:42 two walls are named 'anvil'
problem: bad-wall-names
dimension: 1
end_time: 1 us
bodies:
  rod:
    material: copper-ofhc-johnson-cook
    resolution: 0.1 mm
    box: {min: [0], max: [5 mm]}
boundaries:
  - {type: stonewall, plane: x = 0, name: anvil}
  - {type: fixed, plane: x = 5 mm, name: anvil}
