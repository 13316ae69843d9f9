# capillary-rise — water rising between two vertical plates 1 mm apart, theta = 45 deg.
# Physics as the OpenFOAM side (openfoam/): sigma = 0.0707 N/m, g = 10 m/s^2,
# mu = 1e-3 Pa s, Jurin's height 2 sigma cos(theta) / (rho g w) = 10 mm above the
# reservoir's level, dx = 100 um (10 cells across the gap).
# Half the slot: the domain wall x = 0 is the symmetry plane midway between the plates
# (free-slip, and the fluid SDF is mirrored across it), x = 0.5 mm the plate's face. The
# slot is 0.4 mm (4 voxels) deep in z between free-slip walls: the 2-D slot of the OpenFOAM
# mesh. The reservoir is closed (OpenFOAM's slot has an inlet at p = 0): its surface starts
# at y = 2.5 mm, and the 1.5 mm strip outside the plate is a capillary channel too (its
# surface at ~-33 Pa), so the comparison reads the reservoir's level y0 where its
# hydrostatic pressure is zero (case.json's reservoir_probe, below the plate;
# scripts/foam/capfoam/metrics.py): y0 ~ 0.1-0.3 mm once the outer meniscus has formed
# (~10 ms). The column starts ~8 mm above that, rising, as OpenFOAM's. Why this small: the whole slot 1 mm deep in a 9 mm
# reservoir (31 000 liquid cells) ran 1.3 s a substep, 7.6 h for the 21 000 substeps of a
# second at the capillary time-step limit (47 us).
# The plate is 1 mm (10 voxels) thick: the contact-angle continuation reaches 4 voxels
# into a solid from each face, and a plate thinner than twice that is continued from its
# outer face too (README, limitations). Its foot is 1 mm above the floor, so the liquid
# reaches the slot from the outside without a narrow passage.
domain: {min: [0.0, 0.0, 0.0], max: [0.003, 0.014, 0.0004], dx: 1.0e-4, walls: free_slip}
# 0.6 s, not OpenFOAM's 1 s: 12 600 substeps at the capillary limit, ~1 h on 2 cores. The
# column's rocking decays as e^(-6 t) (12 nu / w^2 = 12 1/s), so the comparison takes its
# time mean over whole periods of 0.3-0.6 s (scripts/foam/capfoam/series.py).
time: {end: 0.6, fps: 100}
gravity: [0, -10, 0]
fluid:
  density: 1000
  surface_tension: 0.0707106
  viscosity: 1.0e-3
  bodies:
    - box: {min: [0.0, 0.0, 0.0], max: [0.003, 0.0025, 0.0004]}      # the reservoir
    - box: {min: [0.0, 0.0025, 0.0], max: [0.0005, 0.0082, 0.0004]}  # column ~8 mm above y0
colliders:
  - box: {min: [0.0005, 0.001, -0.0003], max: [0.0015, 0.0143, 0.0007], contact_angle: 45}   # the plate
output: {every: 1}
