# sessile-drop — a 1 mm-radius hemisphere of water relaxing on a plate, gravity off.
# Variants (case.json) set colliders.0.box.contact_angle to 30, 60, 90, 120 (the
# contact-angle stage, DESIGN.md stage 4, lib/capillary/levelset/contact_angle.h; past
# 90 deg by the plane continued beneath the liquid).
# The drop body is a sphere centred on the plate: the half inside the collider is not
# fluid.  Equilibrium: the spherical cap of the hemisphere's volume (README.md).
domain: {min: [-0.0026, -0.0003, -0.0026], max: [0.0026, 0.0026, 0.0026], dx: 1.0e-4}
time: {end: 0.1, fps: 500}
gravity: [0, 0, 0]
fluid:
  density: 1000
  surface_tension: 0.072
  bodies:
    - sphere: {center: [0, 0, 0], radius: 0.001}
colliders:
  - box: {min: [-0.003, -0.001, -0.003], max: [0.003, 0.0, 0.003], contact_angle: 60}  # the plate y <= 0
output: {every: 1}
