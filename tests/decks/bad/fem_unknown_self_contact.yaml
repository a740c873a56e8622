# expect: 11:21 unknown self_contact
problem: bad-fem-self-contact
dimension: 3
end_time: 1 us
bodies:
  a:
    solver: fem
    material: copper-ofhc-johnson-cook
    resolution: 1 mm
    box: {min: [0, 0, 0], max: [5 mm, 5 mm, 5 mm]}
fem: {self_contact: yes}
