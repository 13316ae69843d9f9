# slot-meniscus: liquid between vertical plates 1 mm apart, no gravity, settles with a
# free surface that is a circular arc of radius (w/2) / cos θ meeting the plates at θ
# (Young's angle and Laplace's pressure with nothing else acting). Half the slot: the
# domain wall x = 0 is the symmetry plane between the plates, 0.4 mm deep in z between
# free-slip walls (a 2-D slot). The plate is a box 2 mm thick (a solid thinner than twice
# the contact-angle depth is continued from both faces). 20× water's viscosity settles
# the meniscus within the run (a static shape does not depend on μ). Variants
# (case.json) set the angle.
domain: {min: [0, 0, 0], max: [0.0025, 0.002, 0.0004], dx: 1.0e-4, walls: free_slip}
time: {end: 0.03, fps: 1000}
gravity: [0, 0, 0]
fluid:
  density: 1000
  surface_tension: 0.072
  viscosity: 0.02
  bodies:
    - box: {min: [0, 0, 0], max: [0.0005, 0.001, 0.0004]}
colliders:
  - box: {min: [0.0005, -0.001, -0.001], max: [0.0035, 0.004, 0.0014], contact_angle: 45}
output: {every: 1}
