# capillary-rise — water rising between two vertical plates 1 mm apart, theta = 45 deg.
# NEEDS the surface-tension and contact-angle features (fluid.surface_tension,
# colliders[].<shape>.contact_angle); until they land capillary-run rejects this file
# with an "unknown key" error and scripts/foam/run_capillary.py reports that.
# Physics as the OpenFOAM side (openfoam/): sigma = 0.0707 N/m, g = 10 m/s^2,
# Jurin's height 2 sigma cos(theta) / (rho g w) = 10 mm above the reservoir's surface
# (y = 3 mm here).  The OpenFOAM side also has mu_water = 1e-3 Pa s (no key here yet).
# The slot is 1 mm deep in z, closed by two neutral (90 deg) walls so that it is
# close to the 2-D slot of the OpenFOAM mesh.
domain: {min: [-0.004, 0.0, -0.0006], max: [0.005, 0.016, 0.0006], dx: 1.0e-4}
time: {end: 1.0, fps: 100}
gravity: [0, -10, 0]
fluid:
  density: 1000
  surface_tension: 0.0707106
  bodies:
    - box: {min: [-0.004, 0.0, -0.0005], max: [0.005, 0.003, 0.0005]}   # the reservoir
    - box: {min: [0.0, 0.003, -0.0005], max: [0.001, 0.008, 0.0005]}    # column up to 8 mm
colliders:
  - box: {min: [-0.0003, 0.001, -0.0006], max: [0.0, 0.016, 0.0006], contact_angle: 45}  # plate x = 0
  - box: {min: [0.001, 0.001, -0.0006], max: [0.0013, 0.016, 0.0006], contact_angle: 45} # plate x = 1 mm
  - box: {min: [-0.004, 0.0, -0.0006], max: [0.005, 0.016, -0.0005], contact_angle: 90}  # back wall
  - box: {min: [-0.004, 0.0, 0.0005], max: [0.005, 0.016, 0.0006], contact_angle: 90}    # front wall
output: {every: 1}
