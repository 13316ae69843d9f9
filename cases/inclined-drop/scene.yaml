# inclined-drop — a 1 mm-radius hemisphere of water on a plate tilted 30 deg, theta = 60 deg,
# g = 9.81 m/s^2: shape (front and back angles) and sliding speed over time.
# NEEDS the surface-tension and contact-angle features (fluid.surface_tension,
# colliders[].<shape>.contact_angle); until they land capillary-run rejects this file
# with an "unknown key" error and scripts/foam/run_capillary.py reports that.
# As on the OpenFOAM side the plate stays horizontal (y = 0) and gravity is turned:
# g = 9.81 (sin 30, -cos 30, 0), downhill is +x.  The drop body is a sphere centred on
# the plate; the half inside the collider is not fluid.
# A half, as the OpenFOAM side's mesh: the domain wall z = 0 is a free-slip symmetry
# plane (case.json's geometry.capillary names it for the metrics); water's viscosity as
# there.
domain: {min: [-0.0016, -0.0003, 0], max: [0.0086, 0.0016, 0.0016], dx: 1.0e-4, walls: free_slip}
time: {end: 0.06, fps: 250}
gravity: [4.905, -8.4957, 0]
fluid:
  density: 1000
  surface_tension: 0.072
  viscosity: 1.0e-3
  bodies:
    - sphere: {center: [0, 0, 0], radius: 0.001}
colliders:
  - box: {min: [-0.002, -0.001, -0.002], max: [0.009, 0.0, 0.002], contact_angle: 60}  # the plate y <= 0
output: {every: 1}
