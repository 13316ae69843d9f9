# face-pour — water poured over a face, the talk's Figure 2 (issue 6), the theta = 45 deg variant.
# head.off (Debian's libcgal-demo, extracted into build/data by scripts/setup.sh) scaled by
# 0.0138 to a 24 cm head: y up (neck cut at y = 0, crown at y = 0.240 m), the face towards
# -x (nose tip at x = -0.1006 m, y = 0.152 m), z across the face (ears at z = +-0.063 m).
# A 6 x 6 mm stream leaves a box 4 mm in front of the forehead's midline at 0.2 m/s for
# the whole run (1 s, 7.2 ml), lands on the forehead at y ~ 0.19 m and runs down over the
# nose, lips and chin (or, without extrapolation, leaves the face at the nose tip);
# measured at 1 s, the issue's time, while the water still pours (README.md).
# The domain is only the front of the face (x < -0.035 m, chin to above the forehead):
# 1 mm voxels, 80 x 165 x 90 cells; the water that leaves the face collects on the floor.
# Variants (case.json, README.md): "no-extrapolation" replaces colliders.0 with
# the same mesh without contact_angle (the talk's Fig. 2a); "theta45" is this file (2b);
# "theta45-rough" adds roughness {viscosity_multiplier: 10, band_voxels: 1} (2c).
domain: {min: [-0.115, 0.050, -0.045], max: [-0.035, 0.215, 0.045], dx: 0.001, walls: free_slip}
time: {end: 1.0, fps: 20}
gravity: [0, -9.81, 0]
fluid:
  density: 1000
  surface_tension: 0.072
  viscosity: 1.0e-3
  emitters:
    # 6 x 6 mm at 0.2 m/s is 7.2e-6 m^3/s: the box's cross-section times its speed.
    - box: {min: [-0.069, 0.205, -0.003], max: [-0.063, 0.211, 0.003], velocity: [0, -0.2, 0],
            start: 0, end: 1.0, rate: 7.2e-6}
colliders:
  - mesh: {file: ../../build/data/meshes/head.off, scale: 0.0138, contact_angle: 45}
output: {every: 1}
