# Aluminium 6061-T6: Mie-Grueneisen EOS with a linear Us-up Hugoniot, von Mises strength.
name: aluminium-6061-mie-gruneisen
density: {value: 2703 kg/m^3, source: "Meyers, Dynamic Behavior of Materials (1994), Table 4.1"}
elastic:
  bulk_modulus: {value: 77.4 GPa, source: "rho0 c0^2 with the Hugoniot below"}
  shear_modulus: {value: 27.6 GPa, source: "Steinberg, Equation of State and Strength Properties of Selected Materials, LLNL UCRL-MA-106439 (1996), Al 6061-T6 G0"}
eos:
  type: mie-gruneisen
  c0: {value: 5350 m/s, source: "Meyers (1994), Table 4.1"}
  s: {value: 1.34, source: "Meyers (1994), Table 4.1"}
  gamma0: {value: 2.0, source: "Meyers (1994), Table 4.1"}
strength:
  type: von-mises
  yield_stress: {value: 0.29 GPa, source: "Steinberg (1996), Al 6061-T6 Y0"}
citations:
  - "Hugoniot: Meyers (1994) Table 4.1; strength: Steinberg (1996)"
