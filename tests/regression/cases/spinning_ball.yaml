# Regression case: a 1 cm ball of water spinning at 20 rad/s about z without gravity
# (dx = 2 mm, ~500 fluid cells), 2 frames (0.083 s, 0.27 turns). Exercises the APIC
# transfers' angular momentum and rotation without any boundary but the free surface.
domain: {min: [0, 0, 0], max: [0.03, 0.03, 0.03], dx: 0.002}
time: {end: 0.0834, fps: 24}
gravity: [0, 0, 0]
fluid:
  bodies:
    - sphere: {center: [0.015, 0.015, 0.015], radius: 0.01, angular_velocity: [0, 0, 20]}
