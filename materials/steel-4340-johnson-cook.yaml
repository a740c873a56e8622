# 4340 steel, Johnson-Cook strength and fracture.
name: steel-4340-johnson-cook
density: {value: 7830 kg/m^3, source: "Johnson & Cook (1983), Table 1"}
elastic:
  young_modulus: {value: 200 GPa, source: "Johnson & Cook (1983), Table 1"}
  poisson_ratio: {value: 0.29, source: "Johnson & Cook (1983), Table 1"}
eos: {type: linear}
strength:
  type: johnson-cook
  a: {value: 792 MPa, source: "Johnson & Cook (1983), Table 3"}
  b: {value: 510 MPa, source: "Johnson & Cook (1983), Table 3"}
  n: {value: 0.26, source: "Johnson & Cook (1983), Table 3"}
  c: {value: 0.014, source: "Johnson & Cook (1983), Table 3"}
  m: {value: 1.03, source: "Johnson & Cook (1983), Table 3"}
  reference_strain_rate: 1 /s
  room_temperature: 294 K
  melt_temperature: {value: 1793 K, source: "Johnson & Cook (1983), Table 1"}
  specific_heat: {value: 477 J/(kg K), source: "Johnson & Cook (1983), Table 1"}
  taylor_quinney: 0.9
failure:
  type: johnson-cook
  d1: {value: 0.05, source: "Johnson & Cook (1985), Table 2"}
  d2: {value: 3.44, source: "Johnson & Cook (1985), Table 2"}
  d3: {value: -2.12, source: "Johnson & Cook (1985), Table 2"}
  d4: {value: 0.002, source: "Johnson & Cook (1985), Table 2"}
  d5: {value: 0.61, source: "Johnson & Cook (1985), Table 2"}
  room_temperature: 294 K
  melt_temperature: 1793 K
citations:
  - "Johnson & Cook (1983), 7th Int. Symp. on Ballistics; Johnson & Cook (1985), Eng. Fract. Mech. 21, 31-48"
