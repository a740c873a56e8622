# Westerly granite of the plate-impact shots (seed 003): linear elastic with tensile crack
# softening (Clegg & Hayhurst 1999). The fracture energy is the area of seed 003's linear
# softening branch: G_f = 1/2 sigma_t delta_max = 1/2 x 12.5 MPa x 0.018 mm = 112.5 J/m^2.
name: westerly-granite
description: Westerly granite, seed 003 Table 1
density: {value: 2630 kg/m^3, source: "not given in seed 003; within the 2620-2650 kg/m^3 commonly reported for Westerly granite"}
elastic:
  young_modulus: {value: 59.3 GPa, source: "seed 003, Table 1"}
  poisson_ratio: {value: 0.28, source: "seed 003, Table 1"}
eos: {type: linear}
strength: {type: elastic}
failure:
  type: crack-softening
  tensile_strength: {value: 12.5 MPa, source: "seed 003, Table 1"}
  fracture_energy: {value: 112.5 J/m^2, source: "1/2 x tensile strength x maximum normal opening 0.018 mm, seed 003 Table 1"}
citations:
  - "elastic and cohesive constants: seed 003, Table 1; crack softening after Clegg & Hayhurst (1999)"
