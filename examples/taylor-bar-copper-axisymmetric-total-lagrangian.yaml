# The copper Taylor bar of taylor-bar-copper-axisymmetric.yaml (OFHC copper, Johnson-Cook,
# 7.6 mm diameter, 25.4 mm, 190 m/s onto a stonewall, as a body of revolution in the meridian
# plane (r, z) = (x, y)) in the total-Lagrangian SPH formulation: the reference kernels make the
# (r, z) gradient exact for any linear field, and the hoop stretch r / R is exact, so the
# lateral release that the updated form gets too stiff near the axis is right here.
# At 80 us: length 17.53 mm, foot diameter 13.46 mm (FEM quadrilaterals at 0.25 mm:
# 17.31 mm, 13.10 mm; the 3D quarter total-Lagrangian model at 0.5 mm: 17.65 mm, 13.04 mm);
# 17.71 / 12.53 mm at 0.5 mm and 17.43 / 14.04 mm at 0.125 mm. Energy holds to 1e-4. About
# 15 s on 2 cores:
#   build/shatter run examples/taylor-bar-copper-axisymmetric-total-lagrangian.yaml
problem: taylor-bar-copper-axisymmetric-total-lagrangian
dimension: axisymmetric
end_time: 80 us
bodies:
  bar:
    material: copper-ofhc-johnson-cook
    resolution: 0.25 mm
    box: {min: [0, 0], max: [3.8 mm, 25.4 mm]}
    velocity: [0, -190 m/s]
boundaries:
  - {type: stonewall, plane: y = 0, name: anvil}
gauges:
  tail: {type: velocity, body: bar, at: [0, 25.3 mm]}
output: {every: 10 us, fields: [velocity, pressure, plastic_strain, damage, stress]}
sph: {formulation: total-lagrangian, shear_limiter: balsara}
