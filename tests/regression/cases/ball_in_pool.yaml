# Regression case: a 1 cm ball thrown down into a 1 cm deep pool beside a half-buried
# sphere collider (dx = 2 mm, ~2.5 k fluid cells), 2 frames (0.083 s): impact, splash
# and the wave meeting the collider. Exercises solid fractions and a moving body.
domain: {min: [0, 0, 0], max: [0.04, 0.03, 0.03], dx: 0.002}
time: {end: 0.0834, fps: 24}
fluid:
  bodies:
    - box: {min: [0, 0, 0], max: [0.04, 0.01, 0.03]}
    - sphere: {center: [0.012, 0.02, 0.015], radius: 0.005, velocity: [0.2, -0.5, 0.0]}
colliders:
  - sphere: {center: [0.028, 0.006, 0.015], radius: 0.006}
