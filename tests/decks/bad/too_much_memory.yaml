# expect: 7:3 GB of memory this machine gives a run
# 10^9 particles in a 1 m cube at 1 mm: about 1 TB, more than the machines this runs on.
problem: bad-memory
dimension: 3
end_time: 1 us
bodies:
  block: {material: aluminium-flyer-seed003, resolution: 1 mm,
          box: {min: [0, 0, 0], max: [1 m, 1 m, 1 m]}}
