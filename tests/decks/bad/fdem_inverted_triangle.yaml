# expect: 10:30 inverted
problem: bad-mesh-inverted
dimension: 2
end_time: 1 us
bodies:
  plate:
    solver: fdem
    material: {preset: westerly-granite, failure: {type: none}}
    resolution: 1 mm
    mesh: {type: file, file: ../../data/inverted_msh22.msh}
    box: {min: [0, 0], max: [10 mm, 5 mm]}
