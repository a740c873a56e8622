# expect: 10:30 cannot read mesh file
problem: bad-mesh-content
dimension: 2
end_time: 1 us
bodies:
  plate:
    solver: fdem
    material: {preset: westerly-granite, failure: {type: none}}
    resolution: 1 mm
    mesh: {type: file, file: ../../data/not_a_mesh.msh}
    box: {min: [0, 0], max: [10 mm, 5 mm]}
