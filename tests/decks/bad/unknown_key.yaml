# expect: 8:5 unknown key 'resolutoin'
problem: bad-key
dimension: 1
end_time: 1 us
bodies:
  bar:
    material: aluminium-flyer-seed003
    resolutoin: 1 mm
    box: {min: [0], max: [10 mm]}
