# A 4340 steel sphere (Johnson-Cook strength and fracture) striking an AD995 alumina tile (JH-2
# with bulking), plane strain: a 6 mm disc at 800 m/s onto a 10 mm x 40 mm tile, no supports.
# Shows the comminuted cone under the impact and the damaged projectile. About 40 s on 2 cores:
#   build/shatter run examples/steel-sphere-into-alumina.yaml
problem: steel-sphere-into-alumina
dimension: 2
end_time: 12 us
bodies:
  sphere:
    material: steel-4340-johnson-cook
    resolution: 0.2 mm
    sphere: {center: [0, 13.2 mm], radius: 3 mm}
    velocity: [0, -800 m/s]
  tile:
    material: alumina-ad995-jh2
    resolution: 0.2 mm
    box: {min: [-20 mm, 0], max: [20 mm, 10 mm]}
gauges:
  sphere-rear: {type: velocity, body: sphere, at: [0, 16 mm]}
output: {every: 2 us, fields: [velocity, pressure, damage, plastic_strain, body]}
sph: {artificial_stress: 0.3}
