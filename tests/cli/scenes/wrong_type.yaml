# Bad scene: time.end must be a number. Expected: error naming time.end.
domain: {min: [0, 0, 0], max: [0.02, 0.02, 0.02], dx: 0.002}
time:
  end: soon
fluid:
  bodies:
    - box: {min: [0, 0, 0], max: [0.01, 0.01, 0.02]}
