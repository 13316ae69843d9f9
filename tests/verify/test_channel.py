#!/usr/bin/python3
"""capfoam/channel.py against a velocity field written down: the exact Poiseuille profile
written as a `velocity` grid reads back with no error; a profile 10% slow reads 10%."""
import pathlib
import sys
import tempfile
import unittest

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "scripts" / "foam"))
from capfoam import analytic, channel  # noqa: E402


class FakeCase:
    kind = "channel"
    physics = {"rho": 1000, "mu": 1.0, "g": 9.81, "x0": 0.00047, "x1": 0.00147, "y_read": 0.014}


def write_frame(folder, scale):
    import pyopenvdb as vdb
    dx = 1e-4
    ph = FakeCase.physics
    n = (20, 300, 3)
    arr = np.zeros(n + (3,), dtype=np.float32)
    x = np.arange(n[0]) * dx                              # cell centres at i dx
    v = np.where((x > ph["x0"]) & (x < ph["x1"]),
                 analytic.poiseuille(x, ph["x0"], ph["x1"], ph["rho"], ph["g"], ph["mu"]), 0.0)
    arr[:, :, :, 1] = -scale * v[:, None, None]          # falling: v_y < 0
    grid = vdb.Vec3SGrid()
    grid.copyFromArray(arr, ijk=(0, 0, 0), tolerance=(0, 0, 0))
    grid.transform = vdb.createLinearTransform(voxelSize=dx)
    grid.name = "velocity"
    vdb.write(str(pathlib.Path(folder) / "frame.0002.vdb"), grids=[grid])


class Poiseuille(unittest.TestCase):
    def test_exact_profile_reads_back_exact(self):
        with tempfile.TemporaryDirectory() as d:
            write_frame(d, 1.0)
            s = channel.poiseuille_summary(FakeCase(), d)
        self.assertLess(s["profile_error"], 1e-6)
        # the cell centre nearest the middle (x = 0.97 mm) is 1.0 mm: 1 − (0.03/0.5)² = 0.9964
        peak = analytic.expected(FakeCase())["poiseuille_peak"]
        self.assertAlmostEqual(s["peak_speed"] / peak, 0.9964, places=5)
        self.assertEqual(len(s["profile"]), 10)

    def test_slow_profile_reads_its_deficit(self):
        with tempfile.TemporaryDirectory() as d:
            write_frame(d, 0.9)
            s = channel.poiseuille_summary(FakeCase(), d)
        self.assertAlmostEqual(s["profile_error"], 0.1 * 0.9964, places=5)


if __name__ == "__main__":
    unittest.main()
