# sessile-drop — a 1 mm-radius hemisphere of water relaxing on a plate, gravity off.
# Variants (case.json) set colliders.0.box.contact_angle to 30, 60, 90, 120 (the
# contact-angle stage, DESIGN.md stage 4, lib/capillary/levelset/contact_angle.h; past
# 90 deg by the plane continued beneath the liquid).
# The drop body is a sphere centred on the plate: the half inside the collider is not
# fluid.  Equilibrium: the spherical cap of the hemisphere's volume (README.md).
# A quarter, as the OpenFOAM side's 3-D mesh: the domain walls x = 0 and z = 0 are
# free-slip symmetry planes (case.json's geometry.capillary names them for the metrics);
# water's viscosity and 50 ms as there.
domain: {min: [0, -0.0003, 0], max: [0.0026, 0.0026, 0.0026], dx: 1.0e-4, walls: free_slip}
time: {end: 0.05, fps: 500}
gravity: [0, 0, 0]
fluid:
  density: 1000
  surface_tension: 0.072
  viscosity: 1.0e-3
  bodies:
    - sphere: {center: [0, 0, 0], radius: 0.001}
colliders:
  - box: {min: [-0.003, -0.001, -0.003], max: [0.003, 0.0, 0.003], contact_angle: 60}  # the plate y <= 0
output: {every: 1}
