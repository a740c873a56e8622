# OFHC copper: Mie-Grueneisen EOS with a linear Us-up Hugoniot, von Mises strength.
name: copper-mie-gruneisen
density: {value: 8930 kg/m^3, source: "Meyers, Dynamic Behavior of Materials (1994), Table 4.1"}
elastic:
  bulk_modulus: {value: 138.6 GPa, source: "rho0 c0^2 with the Hugoniot below"}
  shear_modulus: {value: 47.7 GPa, source: "Steinberg, LLNL UCRL-MA-106439 (1996), OFHC copper G0"}
eos:
  type: mie-gruneisen
  c0: {value: 3940 m/s, source: "Meyers (1994), Table 4.1"}
  s: {value: 1.49, source: "Meyers (1994), Table 4.1"}
  gamma0: {value: 1.99, source: "Meyers (1994), Table 4.1"}
strength:
  type: von-mises
  yield_stress: {value: 0.12 GPa, source: "Steinberg (1996), OFHC copper Y0"}
citations:
  - "Hugoniot: Meyers (1994) Table 4.1; strength: Steinberg (1996)"
