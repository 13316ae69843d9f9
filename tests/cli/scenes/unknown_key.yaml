# Bad scene: 'solver.cfll' is not a key (a typo of solver.cfl). Expected: error naming solver.cfll.
domain: {min: [0, 0, 0], max: [0.02, 0.02, 0.02], dx: 0.002}
fluid:
  bodies:
    - box: {min: [0, 0, 0], max: [0.01, 0.01, 0.02]}
solver:
  cfll: 0.5
