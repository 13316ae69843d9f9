# Bad scene: a mesh collider whose file does not exist. Expected: error naming the file.
domain: {min: [0, 0, 0], max: [0.02, 0.02, 0.02], dx: 0.002}
fluid:
  bodies:
    - box: {min: [0, 0, 0], max: [0.01, 0.01, 0.02]}
colliders:
  - mesh: {file: no_such_mesh.obj}
