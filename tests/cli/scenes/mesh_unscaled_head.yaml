# Bad scene: head.off (17.4 units tall) read as metres at 0.4 mm voxels, 43 500 voxels
# tall. Expected: an error naming the file, its size and the `scale` to use.
domain: {min: [0, 0, 0], max: [0.02, 0.02, 0.02], dx: 0.0004}
fluid:
  bodies:
    - box: {min: [0, 0, 0], max: [0.01, 0.01, 0.02]}
colliders:
  - mesh: {file: ../../../build/data/meshes/head.off}
