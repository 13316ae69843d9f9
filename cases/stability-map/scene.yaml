# stability-map: a 2 mm water drop thrown at 0.5 m/s onto a wetting plate (θ = 60°) that
# slides along x, the baseline of the stability sweep (case.json varies one factor at a
# time: voxel size, σ, μ, θ, plate speed, capillary_cfl, and a few corners). The plate
# is a box mesh (plate.off: [−1, 0.02] × [−0.002, 0] × [−0.02, 0.02] m, long enough to
# span the domain while it slides 0.6 m at 20 m/s) moved by rigid keyframes; case.json's
# points set the translation. Free-slip domain walls keep every particle in the box.
domain: {min: [-0.008, -0.0005, -0.008], max: [0.008, 0.008, 0.008], dx: 2.5e-4, walls: free_slip}
time: {end: 0.02, fps: 100}
gravity: [0, -9.81, 0]
fluid:
  density: 1000
  surface_tension: 0.072
  viscosity: 1.0e-3
  bodies:
    - sphere: {center: [0, 0.003, 0], radius: 0.002, velocity: [0, -0.5, 0]}
colliders:
  - mesh:
      file: plate.off
      contact_angle: 60
      keyframes:
        - {time: 0}
        - {time: 0.02, translation: [0.02, 0, 0]}
solver:
  capillary_cfl: 1
output: {every: 1}
