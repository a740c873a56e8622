# expect: 8:18 an unstructured FEM mesh is of tetrahedra, in 3D
problem: bad-fem-tet-2d
dimension: 2
end_time: 1 us
bodies:
  plate:
    solver: fem
    mesh: {type: unstructured}
    material: copper-ofhc-johnson-cook
    resolution: 1 mm
    box: {min: [0, 0], max: [10 mm, 5 mm]}
