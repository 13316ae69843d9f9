# Bad scene: a negative cell size. Expected: error naming domain.dx.
domain: {min: [0, 0, 0], max: [0.02, 0.02, 0.02], dx: -0.002}
fluid:
  bodies:
    - box: {min: [0, 0, 0], max: [0.01, 0.01, 0.02]}
