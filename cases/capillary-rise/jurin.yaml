# capillary-rise, the verification scene (case.json "verify"): water between vertical
# plates 1 mm apart at θ = 45° rises to Jurin's height h = 2σ cos θ / (ρ g w) above the
# reservoir. Half the slot: the domain wall x = 0 is the symmetry plane between the
# plates, 0.8 mm deep in z between free-slip walls (a 2-D slot). Gravity is 98.1 m/s² so
# that h is ~1 mm and the column settles within tens of milliseconds (Jurin's law holds
# for any g); 20× water's viscosity damps the slosh with the reservoir (the height does
# not depend on μ). The plate is 2 mm thick: a solid thinner than twice the contact-angle
# depth (4 voxels) is continued from both faces, which meet inside it. The slot's 0.8 mm
# depth is 4 voxels at 5 cells across the gap.
domain: {min: [0, 0, 0], max: [0.006, 0.0035, 0.0008], dx: 1.0e-4, walls: free_slip}
time: {end: 0.2, fps: 100}
gravity: [0, -98.1, 0]
fluid:
  density: 1000
  surface_tension: 0.072
  viscosity: 0.02
  bodies:
    - box: {min: [0, 0, 0], max: [0.006, 0.001, 0.0008]}
colliders:
  - box: {min: [0.0005, 0.0004, -0.001], max: [0.0025, 0.004, 0.0018], contact_angle: 45}
output: {every: 1}
