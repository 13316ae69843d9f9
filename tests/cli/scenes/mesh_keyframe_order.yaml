# Bad scene: keyframe times that do not increase. Expected: error naming the keyframe.
domain: {min: [0, 0, 0], max: [0.02, 0.02, 0.02], dx: 0.002}
fluid:
  bodies:
    - box: {min: [0, 0, 0], max: [0.01, 0.01, 0.02]}
colliders:
  - mesh:
      file: ../../../build/data/meshes/head.off
      scale: 0.001
      keyframes:
        - {time: 0.0}
        - {time: 0.5, translation: [0.01, 0, 0]}
        - {time: 0.5, translation: [0.02, 0, 0]}
