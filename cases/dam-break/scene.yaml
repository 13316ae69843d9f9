# capillary's built-in scene: a dam break around a sphere.
# A column of water in the left corner of a 16 x 8 x 8 cm tank collapses and runs into a
# half-buried ball on the floor. At dx = 2.5 mm the tank is 64 x 32 x 32 cells and the
# water about 100 k particles: about a minute on one core.
# The same scene is built into capillary-run (run it with no scene file).
domain:
  min: [0, 0, 0]          # m
  max: [0.16, 0.08, 0.08] # m
  dx: 0.0025              # m, cell size
time:
  end: 0.5                # s
  fps: 24                 # frames per simulated second
gravity: [0, -9.81, 0]    # m/s^2
fluid:
  density: 1000           # kg/m^3, water
  bodies:
    - box: {min: [0, 0, 0], max: [0.05, 0.05, 0.08]}   # the water column, at rest
colliders:
  - sphere: {center: [0.11, 0.0, 0.04], radius: 0.02}  # a ball sitting half in the floor
solver:
  transfer: apic
  cfl: 1.0
output:
  dir: out
  every: 1
