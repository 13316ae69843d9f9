# oscillating-drop — a free drop (volume of a 1 mm-radius sphere) oscillating in its
# l = 2 mode, gravity off: Rayleigh's period 2 pi / sqrt(24 sigma / (R^3 (3 rho + 2 rho_air)))
# = 8.3 ms (README.md).
# NEEDS the surface-tension feature (fluid.surface_tension); until it lands capillary-run
# rejects this file with an "unknown key" error and scripts/foam/run_capillary.py reports that.
# The OpenFOAM side starts at rest from r = R (1 + 0.05 P2(cos phi)).  Scenes have boxes
# and spheres only, so this one starts at rest from the union of two spheres of radius
# 0.962 mm whose centres are 0.162 mm apart along y: a prolate drop, polar radius 1.043 mm,
# equatorial 0.959 mm (epsilon ~ 0.057), volume-equivalent radius 1.00 mm.  Higher modes
# are excited a little too; the period of the top height is dominated by l = 2.
domain: {min: [-0.0016, -0.0016, -0.0016], max: [0.0016, 0.0016, 0.0016], dx: 1.0e-4}
time: {end: 0.035, fps: 2000}
gravity: [0, 0, 0]
fluid:
  density: 1000
  surface_tension: 0.072
  bodies:
    - sphere: {center: [0, 0.000081, 0], radius: 0.000962}
    - sphere: {center: [0, -0.000081, 0], radius: 0.000962}
output: {every: 1}
