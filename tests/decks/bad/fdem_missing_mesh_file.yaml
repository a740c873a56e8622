# expect: 10:30 does not exist
problem: bad-mesh-file
dimension: 2
end_time: 1 us
bodies:
  plate:
    solver: fdem
    material: {preset: westerly-granite, failure: {type: none}}
    resolution: 1 mm
    mesh: {type: file, file: no_such_mesh.msh}
    box: {min: [0, 0], max: [10 mm, 5 mm]}
