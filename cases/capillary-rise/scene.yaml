# capillary-rise — water rising between two vertical plates 1 mm apart, theta = 45 deg.
# Physics as the OpenFOAM side (openfoam/): sigma = 0.0707 N/m, g = 10 m/s^2,
# mu = 1e-3 Pa s, Jurin's height 2 sigma cos(theta) / (rho g w) = 10 mm above the
# reservoir's level. The reservoir is closed (no inlet at p = 0 as OpenFOAM's): its
# surface starts at y = 3 mm and falls as the column and the plates' outer menisci fill,
# so the comparison reads the level as where its hydrostatic pressure is zero
# (case.json's reservoir_probe; scripts/foam/capfoam/metrics.py). The column starts 8 mm
# above it, as OpenFOAM's.
# The slot is 1 mm deep in z between the domain walls, free-slip symmetry planes (the
# fluid SDF is mirrored across them: a neutral wall), the 2-D slot of the OpenFOAM mesh.
# The plates are 1 mm (10 voxels) thick: the contact-angle continuation reaches 4 voxels
# into a solid from each face, and a plate thinner than twice that is continued from its
# outer face too (README, limitations).
domain: {min: [-0.004, 0.0, -0.0005], max: [0.005, 0.016, 0.0005], dx: 1.0e-4, walls: free_slip}
time: {end: 1.0, fps: 100}
gravity: [0, -10, 0]
fluid:
  density: 1000
  surface_tension: 0.0707106
  viscosity: 1.0e-3
  bodies:
    - box: {min: [-0.004, 0.0, -0.0005], max: [0.005, 0.003, 0.0005]}   # the reservoir
    - box: {min: [0.0, 0.003, -0.0005], max: [0.001, 0.011, 0.0005]}   # column 8 mm above it
colliders:
  - box: {min: [-0.001, 0.001, -0.001], max: [0.0, 0.017, 0.001], contact_angle: 45}   # plate x = 0
  - box: {min: [0.001, 0.001, -0.001], max: [0.002, 0.017, 0.001], contact_angle: 45}  # plate x = 1 mm
output: {every: 1}
