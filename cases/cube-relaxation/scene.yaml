# cube-relaxation: a cube of water (side 3.2 mm, volume-equivalent radius 1.98 mm) with no
# gravity is pulled by surface tension toward the sphere of its volume. Whole (not an
# octant), in the middle of a box 2.5× its half side; inviscid.
domain: {min: [-0.004, -0.004, -0.004], max: [0.004, 0.004, 0.004], dx: 2.0e-4}
time: {end: 0.048, fps: 250}
gravity: [0, 0, 0]
fluid:
  density: 1000
  surface_tension: 0.072
  bodies:
    - box: {min: [-0.0016, -0.0016, -0.0016], max: [0.0016, 0.0016, 0.0016]}
output: {every: 1}
