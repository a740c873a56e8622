# Elastic-plastic piston (uniaxial strain): a rigid piston (a stonewall moving at 100 m/s)
# drives an elastic precursor and a plastic wave into a von Mises rod with a Mie-Grueneisen EOS.
# Parameters: the defaults of LANL ExactPack's ep_piston (Lieberman et al. 2019), listed in
# shared/VALIDATION.md: elastic wave about 6520 m/s, plastic wave about 5506 m/s, pressure
# behind the plastic wave about 1.446 GPa. Under a second on 1 core:
#   build/shatter run examples/piston-elastic-plastic-1d.yaml
problem: piston-elastic-plastic-1d
dimension: 1
end_time: 2.5 us
bodies:
  rod:
    material:
      density: 2790 kg/m^3
      elastic: {bulk_modulus: 79.26 GPa, shear_modulus: 28.6 GPa}
      eos: {type: mie-gruneisen, c0: 5330 m/s, s: 1.34, gamma0: 2.0}
      strength: {type: von-mises, yield_stress: 0.26 GPa}
    resolution: 0.02 mm
    box: {min: [0], max: [20 mm]}
boundaries:
  - {type: stonewall, plane: x = 0, velocity: 100 m/s, name: piston}
output: {every: 0.5 us, fields: [velocity, pressure, stress, plastic_strain]}
