# expect: 6:3 needs a positive elastic modulus
problem: bad-gas-beside-fem
dimension: 2
end_time: 1 us
bodies:
  gas:
    material: {density: 1.2 kg/m^3, eos: {type: ideal-gas, gamma: 1.4}}
    internal_energy: 2.1e5 J/kg
    resolution: 0.5 mm
    box: {min: [0, 4 mm], max: [4 mm, 6 mm]}
  plate:
    solver: fem
    material: aluminium-flyer-seed003
    resolution: 0.5 mm
    box: {min: [0, 0], max: [4 mm, 4 mm]}
