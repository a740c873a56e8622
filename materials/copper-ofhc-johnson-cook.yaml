# OFHC copper, Johnson-Cook strength and fracture.
name: copper-ofhc-johnson-cook
density: {value: 8960 kg/m^3, source: "Johnson & Cook (1983), Table 1"}
elastic:
  young_modulus: {value: 124 GPa, source: "Johnson & Cook (1983), Table 1"}
  poisson_ratio: {value: 0.34, source: "Johnson & Cook (1983), Table 1"}
eos: {type: linear}
strength:
  type: johnson-cook
  a: {value: 90 MPa, source: "Johnson & Cook (1983), Table 3"}
  b: {value: 292 MPa, source: "Johnson & Cook (1983), Table 3"}
  n: {value: 0.31, source: "Johnson & Cook (1983), Table 3"}
  c: {value: 0.025, source: "Johnson & Cook (1983), Table 3"}
  m: {value: 1.09, source: "Johnson & Cook (1983), Table 3"}
  reference_strain_rate: {value: 1 /s, source: "Johnson & Cook (1983)"}
  room_temperature: 294 K
  melt_temperature: {value: 1356 K, source: "Johnson & Cook (1983), Table 1"}
  specific_heat: {value: 383 J/(kg K), source: "Johnson & Cook (1983), Table 1"}
  taylor_quinney: 0.9
failure:
  type: johnson-cook
  d1: {value: 0.54, source: "Johnson & Cook (1985), Table 2"}
  d2: {value: 4.89, source: "Johnson & Cook (1985), Table 2"}
  d3: {value: -3.03, source: "Johnson & Cook (1985), Table 2"}
  d4: {value: 0.014, source: "Johnson & Cook (1985), Table 2"}
  d5: {value: 1.12, source: "Johnson & Cook (1985), Table 2"}
  room_temperature: 294 K
  melt_temperature: 1356 K
citations:
  - "Johnson & Cook (1983), 7th Int. Symp. on Ballistics, 541-547; Johnson & Cook (1985), Eng. Fract. Mech. 21, 31-48"
