# Regression case: a 2.5 x 5 x 4 cm water column collapses in an 8 x 4 x 4 cm tank
# (dx = 2.5 mm: 32 x 16 x 16 cells, ~2.6 k fluid cells) for 2 frames (0.083 s): the
# front has run across the floor. Exercises gravity, free surface, walls, reseeding.
domain: {min: [0, 0, 0], max: [0.08, 0.04, 0.04], dx: 0.0025}
time: {end: 0.0834, fps: 24}
fluid:
  bodies:
    - box: {min: [0, 0, 0], max: [0.025, 0.035, 0.04]}
