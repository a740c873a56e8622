# The elastic "rubber" of the colliding-rings test of Gray, Monaghan & Swift (2001), section 6.2:
# rho0 = 1010 kg/m^3, c0 = 852 m/s, p = c0^2 (rho - rho0) (bulk modulus rho0 c0^2), shear modulus
# 0.22 rho0 c0^2.
name: rubber-gray2001
density: {value: 1010 kg/m^3, source: "Gray, Monaghan & Swift (2001), section 6.2"}
elastic:
  bulk_modulus: {value: 733.17 MPa, source: "rho0 c0^2 = 1010 x 852^2 Pa, Gray et al. (2001)"}
  shear_modulus: {value: 161.30 MPa, source: "0.22 rho0 c0^2, Gray et al. (2001)"}
eos: {type: linear}
strength: {type: elastic}
citations:
  - "Gray, Monaghan & Swift (2001), Comput. Methods Appl. Mech. Engrg. 190, 6641-6662"
