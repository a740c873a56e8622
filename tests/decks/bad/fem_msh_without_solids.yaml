# expect: 6:3 holds no tetrahedron or hexahedron
problem: bad-fem-msh-triangles
dimension: 3
end_time: 1 us
bodies:
  plate:
    solver: fem
    mesh: {type: file, file: ../../data/square_msh41.msh}
    material: copper-ofhc-johnson-cook
    resolution: 1 mm
    box: {min: [0, 0, 0], max: [10 mm, 5 mm, 5 mm]}
