# oscillating-drop — a free drop (volume of a 1 mm-radius sphere) oscillating in its
# l = 2 mode, gravity off: Rayleigh's period 2 pi / sqrt(24 sigma / (R^3 (3 rho + 2 rho_air)))
# = 8.3 ms (README.md).
# The OpenFOAM side starts at rest from r = R (1 + 0.15 P2(cos phi)).  Scenes have boxes
# and spheres only, so this one starts at rest from the union of two spheres of radius
# 0.912 mm whose centres are 0.392 mm apart along y: a prolate drop, polar radius 1.108 mm,
# equatorial 0.891 mm (epsilon ~ 0.15), volume-equivalent radius 1.00 mm.  Higher modes
# are excited too; the l = 2 amplitude (a Legendre fit of the surface) filters them.
domain: {min: [-0.0016, -0.0016, -0.0016], max: [0.0016, 0.0016, 0.0016], dx: 1.0e-4}
time: {end: 0.035, fps: 2000}
gravity: [0, 0, 0]
fluid:
  density: 1000
  surface_tension: 0.072
  bodies:
    - sphere: {center: [0, 0.000196, 0], radius: 0.000912}
    - sphere: {center: [0, -0.000196, 0], radius: 0.000912}
output: {every: 1}
