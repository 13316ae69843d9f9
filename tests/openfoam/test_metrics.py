#!/usr/bin/python3
"""The metric code (scripts/foam/capfoam/metrics.py) against analytic spherical caps.

For theta in {30, 60, 90, 120} deg and base radius a = 1 mm, a cap is written
  (a) as capillary output: a .vdb file with the level set `surface` (dx = 100 um), and
  (b) as OpenFOAM output: the sessile-drop wedge mesh (variant theta60-wedge, dx = 40 um)
      with exact alpha,
and read back by the same readers the comparison uses.  Tolerances:
  spherical-cap angle +-1 deg; near-wall angle +-1.5 deg; base radius (cap fit and near
  wall) and height +-1 %; volume +-5 % (level set: voxel fractions from the distance)
  and +-0.5 % (OpenFOAM: exact fractions).
Also: the period detectors, the l = 2 amplitude and the analytic formulas on known inputs.

  /usr/bin/python3 tests/openfoam/test_metrics.py [-v]     (work files in $CAPFOAM_TEST_WORK or a temp dir)
"""
import math
import os
import pathlib
import sys
import tempfile
import unittest

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "scripts" / "foam"))
from capfoam import analytic, metrics, readers, synthetic  # noqa: E402
from capfoam.cases import Case  # noqa: E402

ANGLES = (30, 60, 90, 120)
A = 1e-3


def work_dir():
    base = os.environ.get("CAPFOAM_TEST_WORK")
    if base:
        pathlib.Path(base).mkdir(parents=True, exist_ok=True)
    return pathlib.Path(tempfile.mkdtemp(prefix="capfoam-metrics-", dir=base))


class CapChecks:
    volume_tol = 0.05

    def check(self, m, theta):
        R, hc = synthetic.cap_sphere(theta, A)
        c = math.cos(math.radians(theta))
        volume = math.pi * R ** 3 * (2 + c) * (1 - c) ** 2 / 3
        self.assertAlmostEqual(m["theta_cap"], theta, delta=1.0)
        self.assertAlmostEqual(m["theta_wall"], theta, delta=1.5)
        self.assertAlmostEqual(m["base_cap"] / A, 1.0, delta=0.01)
        self.assertAlmostEqual(m["base_wall"] / A, 1.0, delta=0.01)
        self.assertAlmostEqual(m["height"] / (R + hc), 1.0, delta=0.01)
        self.assertAlmostEqual(m["volume"] / volume, 1.0, delta=self.volume_tol)


class VdbCaps(CapChecks, unittest.TestCase):
    def test_caps(self):
        work = work_dir()
        geom = {"wall_point": [0, 0, 0], "wall_normal": [0, 1, 0], "near_wall_band": 3e-4,
                "capillary": {"dx": 1e-4}}
        for theta in ANGLES:
            with self.subTest(theta=theta):
                path = synthetic.write_vdb_cap(work / f"cap{theta}.vdb", theta, A, dx=1e-4)
                m = metrics.drop_metrics(readers.read_vdb(path, 0.0), geom, "capillary")
                self.check(m, theta)


class FoamCaps(CapChecks, unittest.TestCase):
    volume_tol = 0.005

    def test_caps(self):
        work = work_dir()
        case = Case("sessile-drop", "theta60-wedge")
        for theta in ANGLES:
            with self.subTest(theta=theta):
                d = synthetic.write_foam_cap(case, work / f"theta{theta}", theta, A)
                snap = readers.read_openfoam(d, [0.0])[0]
                self.check(metrics.drop_metrics(snap, case.geometry, "openfoam"), theta)


class Series(unittest.TestCase):
    def test_period_of_damped_cosine(self):
        t = np.linspace(0, 0.035, 176)
        s = 1e-3 + 5e-5 * np.exp(-t / 0.05) * np.cos(2 * math.pi * t / 8.28e-3)
        T, n = metrics.period(t, s)
        self.assertGreaterEqual(n, 6)
        self.assertAlmostEqual(T, 8.28e-3, delta=0.02 * 8.28e-3)
        self.assertAlmostEqual(metrics.period_fit(t, s), 8.28e-3, delta=0.02 * 8.28e-3)

    def test_period_fit_with_offset_and_noise(self):
        rng = np.random.default_rng(5)
        t = np.linspace(0, 0.03, 151)
        s = 0.025 + 0.025 * np.cos(2 * math.pi * t / 9.6e-3) + 0.003 * rng.standard_normal(t.size)
        self.assertAlmostEqual(metrics.period_fit(t, s), 9.6e-3, delta=0.03 * 9.6e-3)

    def test_p2_amplitude_of_a_deformed_sphere(self):
        phi = np.linspace(0, math.pi / 2, 400)
        rho = 1e-3 * (1 + 0.05 * 0.5 * (3 * np.cos(phi) ** 2 - 1))
        pts = np.column_stack([rho * np.sin(phi), rho * np.cos(phi), np.zeros_like(phi)])
        snap = readers.Snapshot(time=0.0, points=pts, centres=np.zeros((1, 3)), volumes=np.ones(1),
                                fraction=np.ones(1))
        geom = {"wall_point": [0, 0, 0], "wall_normal": [0, 1, 0], "axis_point": [0, 0, 0],
                "openfoam": {"axisymmetric": True, "dx": 4e-5}}
        self.assertAlmostEqual(metrics.drop_metrics(snap, geom, "openfoam")["p2_amplitude"], 0.05, delta=1e-3)

    def test_rise_above_a_closed_reservoirs_hydrostatic_level(self):
        # A slot x in [0, 1] mm whose liquid stands to h = 10 mm above a reservoir whose
        # pressure is hydrostatic about y0 = 2.7 mm (p = rho g (y0 - y)), its surface
        # elsewhere raised by menisci: the height is read from y0, not from the surface
        # or the column's base (2 mm), to the voxel fraction's rounding.
        dx, rho, g, y0, h = 1e-4, 1000.0, 10.0, 2.7e-3, 10e-3
        xs = (np.arange(-40, 50) + 0.5) * dx
        ys = (np.arange(0, 160) + 0.5) * dx
        X, Y = np.meshgrid(xs, ys, indexing="ij")
        in_slot = (X > 0) & (X < 1e-3)
        top = np.where(in_slot, y0 + h, 3.1e-3)              # reservoir surface above y0
        frac = np.clip((top - Y) / dx + 0.5, 0.0, 1.0)
        keep = frac > 0
        centres = np.column_stack([X[keep], Y[keep], np.zeros(keep.sum())])
        snap = readers.Snapshot(time=0.0, points=np.zeros((0, 3)), centres=centres,
                                volumes=np.full(keep.sum(), dx * dx * 1e-3), fraction=frac[keep],
                                pressure=rho * g * (y0 - Y[keep]))
        geom = {"capillary": {"dx": dx, "column_min": [0, 2e-3, -5e-4], "column_max": [1e-3, 1, 5e-4],
                              "reservoir_probe": [[-4e-3, 2e-4, -1], [-2e-3, 8e-4, 1]]}}
        m = metrics.rise_metrics(snap, geom, "capillary", {"rho": rho, "g": g})
        self.assertAlmostEqual(m["reservoir_level"], y0, delta=1e-9)
        self.assertAlmostEqual(m["mean_height"], h, delta=0.5 * dx)
        without = metrics.rise_metrics(snap, {"capillary": {k: v for k, v in geom["capillary"].items()
                                                             if k != "reservoir_probe"}}, "capillary")
        self.assertAlmostEqual(without["mean_height"], h + y0 - 2e-3, delta=0.5 * dx)

    def test_half_slot_meniscus(self):
        # A 45 deg meniscus in half a slot 1 mm wide (the plane midway at x = 0, the plate
        # at x = 0.5 mm): a circular arc of radius R = a / cos 45 deg whose foot stands
        # R (1 - sin 45 deg) above its centre.
        a, theta, yc = 0.5e-3, math.radians(45), 9.0e-3
        R = a / math.cos(theta)
        x = np.linspace(0, a, 400)
        y = yc + R - np.sqrt(R * R - x * x)
        pts = np.column_stack([x, y, np.full_like(x, 2e-4)])
        snap = readers.Snapshot(time=0.0, points=pts, centres=np.zeros((1, 3)), volumes=np.zeros(1),
                                fraction=np.zeros(1))
        geom = {"capillary": {"dx": 1e-4, "column_min": [0, 1.5e-3, 0], "column_max": [a, 1, 4e-4],
                              "symmetry_at_column_min_x": True}}
        m = metrics.rise_metrics(snap, geom, "capillary")
        self.assertAlmostEqual(m["meniscus_centre_height"], yc - 1.5e-3, delta=0.01e-3)
        # both heights are means over a band: the contact line's over the half voxel at
        # the plate (slope cot theta there), the centre's over the voxel at the plane
        dx = 1e-4
        rise = R * (1 - math.sin(theta)) - 0.25 * dx / math.tan(theta) - dx * dx / (6 * R)
        self.assertAlmostEqual(m["contact_line_height"] - m["meniscus_centre_height"], rise, delta=0.005e-3)
        # The near-wall angle's quadratic over 3 voxels of an arc of 7 reads 47.1 deg: the
        # metric's own bias at this curvature, the same on both sides.
        self.assertAlmostEqual(m["theta_wall"], 45.0, delta=2.5)

    def test_analytic(self):
        self.assertAlmostEqual(analytic.jurin_height(0.0707106, 45, 1000, 10, 1e-3), 0.01, delta=1e-6)
        cap = analytic.cap_from_volume(2 / 3 * math.pi * 1e-9, 90)       # hemisphere stays one
        self.assertAlmostEqual(cap["R"], 1e-3, delta=1e-9)
        self.assertAlmostEqual(cap["centroid_height"], 3e-3 / 8, delta=1e-7)
        self.assertAlmostEqual(analytic.rayleigh_period(0.072, 1e-3, 1000, 1.0), 8.28e-3, delta=0.01e-3)


if __name__ == "__main__":
    unittest.main()
