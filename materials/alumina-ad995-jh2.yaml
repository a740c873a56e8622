# AD995 alumina, JH-2 (values as commonly reproduced from Johnson & Holmquist 1994, AIP Conf.
# Proc. 309, 981-984, for AD995 alumina).
name: alumina-ad995-jh2
density: {value: 3890 kg/m^3, source: "Johnson & Holmquist (1994)"}
elastic:
  bulk_modulus: {value: 130.95 GPa, source: "K1, Johnson & Holmquist (1994)"}
  shear_modulus: {value: 90.16 GPa, source: "Johnson & Holmquist (1994)"}
eos:
  type: polynomial
  k1: {value: 130.95 GPa, source: "Johnson & Holmquist (1994)"}
  k2: {value: 0 GPa, source: "Johnson & Holmquist (1994)"}
  k3: {value: 0 GPa, source: "Johnson & Holmquist (1994)"}
strength:
  type: jh2
  a: {value: 0.93, source: "Johnson & Holmquist (1994)"}
  b: {value: 0.31, source: "Johnson & Holmquist (1994)"}
  c: {value: 0.0, source: "Johnson & Holmquist (1994)"}
  m: {value: 0.6, source: "Johnson & Holmquist (1994)"}
  n: {value: 0.6, source: "Johnson & Holmquist (1994)"}
  tension: {value: 0.2 GPa, source: "Johnson & Holmquist (1994)"}
  hel: {value: 2.79 GPa, source: "Johnson & Holmquist (1994)"}
  phel: {value: 1.46 GPa, source: "Johnson & Holmquist (1994)"}
  d1: {value: 0.005, source: "Johnson & Holmquist (1994)"}
  d2: {value: 1.0, source: "Johnson & Holmquist (1994)"}
  beta: {value: 1.0, source: "Johnson & Holmquist (1994)"}
citations:
  - "JH-2: Johnson & Holmquist (1994), AIP Conf. Proc. 309, 981-984"
