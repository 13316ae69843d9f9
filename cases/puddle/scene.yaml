# puddle: a wide 2-D ridge of water pressed flat by gravity on a plate at θ = 45°. Its
# top stands at H = 2 l_c sin(θ/2), l_c = √(σ/(ρg)) (README.md). Half the ridge: the
# domain wall x = 0 is its symmetry plane, 0.5 mm deep in z between free-slip walls (a
# 2-D section); g = 72 m/s² makes l_c = 1 mm with water's σ and ρ; 20× water's viscosity
# damps the sloshing (the shape at rest does not depend on μ). The liquid starts as a box
# 5 mm wide and H − l_c² sin θ / 5 mm tall: the area whose ridge at rest has its contact
# line where the box's edge stands (variants in case.json set the angle and the height).
domain: {min: [0, -0.0005, 0], max: [0.007, 0.00162, 0.0005], dx: 1.25e-4, walls: free_slip}
time: {end: 0.1, fps: 200}
gravity: [0, -72, 0]
fluid:
  density: 1000
  surface_tension: 0.072
  viscosity: 0.02
  bodies:
    - box: {min: [0, 0, 0], max: [0.005, 0.000624, 0.0005]}
colliders:
  - box: {min: [-0.001, -0.001, -0.001], max: [0.008, 0.0, 0.0015], contact_angle: 45}
output: {every: 1}
