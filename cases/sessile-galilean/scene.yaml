# sessile-galilean: the 60° sessile drop (a hemisphere R0 = 1 mm of water, σ = 0.072 N/m,
# no gravity, inviscid) on a plate that is a box *mesh* collider (plate.off, the box
# [−9.6, 5.6] × [−1, 0] × [−3.6, 3.6] mm) translating along x at U = 0.2 m/s by rigid
# keyframes. The drop starts at x0 = −U·end/2 with the plate's velocity, so in the plate's
# frame it is the static sessile drop. The whole drop: 2.5 mm between its axis and the
# domain walls at either end of its travel; the domain reaches 0.5 mm into the plate (the
# contact-angle stage reads 4 voxels into the solid, and a domain floor cutting that
# biases the angle). Variant "rest" (case.json) holds the same mesh plate still with the
# drop at x = 0: the difference isolates the motion.
domain: {min: [-0.0045, -0.0005, -0.0025], max: [0.0045, 0.002, 0.0025], dx: 1.25e-4, walls: free_slip}
time: {end: 0.02, fps: 1000}
gravity: [0, 0, 0]
fluid:
  density: 1000
  surface_tension: 0.072
  bodies:
    - sphere: {center: [-0.002, 0, 0], radius: 0.001, velocity: [0.2, 0, 0]}
colliders:
  - mesh:
      file: plate.off
      contact_angle: 60
      keyframes:
        - {time: 0}
        - {time: 0.02, translation: [0.004, 0, 0]}
output: {every: 1}
