# Plane Poiseuille flow: a slab of viscous liquid (mu = 1 Pa s) between two no-slip
# plates H = 1 mm apart falls under gravity and within a few viscous times
# rho H^2 / (pi^2 mu) = 0.1 ms reaches v(x) = rho g (x - x0)(x1 - x) / (2 mu), 1.23 mm/s at
# the middle. The plates' faces (x0 = 0.47 mm, x1 = 1.47 mm) sit off the face lattice at
# every resolution the case runs; the domain's free-slip walls make the slab infinite in
# z. The slab is 24 H long and read at mid-height, away from its free ends.
domain: {min: [0, 0, 0], max: [0.002, 0.030, 0.00025], dx: 6.25e-5, walls: free_slip}
time: {end: 0.002, fps: 1000}
gravity: [0, -9.81, 0]
fluid:
  density: 1000
  viscosity: 1.0
  bodies:
    - box: {min: [0, 0.002, 0], max: [0.002, 0.026, 0.00025]}
colliders:
  - box: {min: [-1, -1, -1], max: [0.00047, 1, 1]}
  - box: {min: [0.00147, -1, -1], max: [1, 1, 1]}
solver: {viscosity_rtol: 1.0e-10, density_correction: 0}
output: {grids: diagnostic}
