# static-drop — a free 1 mm-radius drop at rest, gravity off: Laplace pressure
# 2 sigma / R = 144 Pa and the spurious currents that a discrete surface tension leaves.
domain: {min: [-0.0016, -0.0016, -0.0016], max: [0.0016, 0.0016, 0.0016], dx: 1.0e-4}
time: {end: 0.05, fps: 200}
gravity: [0, 0, 0]
fluid:
  density: 1000
  surface_tension: 0.072
  bodies:
    - sphere: {center: [0, 0, 0], radius: 0.001}
output: {every: 1}
