# A quarter hemisphere of water on a 90° plate (its equilibrium), for the diagnostic grids' CLI test.
domain: {min: [0, -0.0003, 0], max: [0.0016, 0.0013, 0.0016], dx: 1.0e-4, walls: free_slip}
time: {end: 0.002, fps: 500}
gravity: [0, 0, 0]
fluid:
  surface_tension: 0.072
  bodies:
    - sphere: {center: [0, 0, 0], radius: 0.001}
colliders:
  - box: {min: [-0.001, -0.001, -0.001], max: [0.002, 0.0, 0.002], contact_angle: 90}
output: {grids: diagnostic}
