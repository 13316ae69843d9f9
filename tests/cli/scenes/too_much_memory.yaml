# Bad scene: a 1 m cube of water at dx = 0.1 mm is 1e12 fluid cells (~900 TiB at the
# driver's estimate) — more than any machine has, yet within the index limits, so the
# memory check is what must reject it. Expected: error naming domain.dx and memory.
domain: {min: [0, 0, 0], max: [1, 1, 1], dx: 0.0001}
fluid:
  bodies:
    - box: {min: [0, 0, 0], max: [1, 1, 1]}
