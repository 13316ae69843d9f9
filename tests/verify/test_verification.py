#!/usr/bin/python3
"""The verification harness's own arithmetic (scripts/foam/capfoam: verification,
metrics step 7, ridge, retention, sdf_metrics), against answers written down here.

  /usr/bin/python3 tests/verify/test_verification.py -v
"""
import math
import pathlib
import sys
import tempfile
import unittest

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "scripts" / "foam"))
from capfoam import metrics, retention, ridge, sdf_metrics, verification  # noqa: E402
from capfoam.cases import Case  # noqa: E402


class Checks(unittest.TestCase):
    def setUp(self):
        self.case = Case("sessile-drop", "theta60")

    def test_relative_tolerance_passes_inside_and_fails_outside(self):
        base = verification.reference_value(self.case, "analytic.base_cap")
        # the cap of the hemisphere's volume at 60 deg: (2 R0^3 / ((2 + c)(1 - c)^2))^(1/3) sin 60
        c = 0.5
        self.assertAlmostEqual(base, 1e-3 * (2 / ((2 + c) * (1 - c) ** 2)) ** (1 / 3) * math.sin(math.pi / 3), 12)
        check = {"label": "base", "metric": "summary.base", "reference": "analytic.base_cap", "rel_tol": 0.05}
        self.assertTrue(verification.evaluate(check, self.case, {"summary": {"base": 1.04 * base}})["pass"])
        self.assertFalse(verification.evaluate(check, self.case, {"summary": {"base": 1.06 * base}})["pass"])

    def test_absolute_tolerance_and_bounds(self):
        angle = {"label": "a", "metric": "m", "reference": "physics.theta", "abs_tol": 3}
        self.assertTrue(verification.evaluate(angle, self.case, {"m": 62.9})["pass"])
        self.assertFalse(verification.evaluate(angle, self.case, {"m": 63.1})["pass"])
        bound = {"label": "lost", "metric": "m", "max": 0.0}
        self.assertTrue(verification.evaluate(bound, self.case, {"m": 0.0})["pass"])
        self.assertFalse(verification.evaluate(bound, self.case, {"m": 1e-6})["pass"])

    def test_a_missing_or_nan_measurement_fails(self):
        check = {"label": "a", "metric": "summary.x", "reference": 1.0, "abs_tol": 10}
        self.assertFalse(verification.evaluate(check, self.case, {"summary": {}})["pass"])
        self.assertFalse(verification.evaluate(check, self.case, {"summary": {"x": math.nan}})["pass"])

    def test_a_reference_to_another_variant_reads_its_run_or_fails_clearly(self):
        check = {"label": "vs rest", "metric": "m", "reference": "variant:rest", "abs_tol": 2}
        self.assertTrue(verification.evaluate(check, self.case, {"m": 61.0}, {"rest": {"m": 59.5}})["pass"])
        out = verification.evaluate(check, self.case, {"m": 61.0}, {})
        self.assertFalse(out["pass"])
        self.assertIn("rest", out["note"])

    def test_an_order_passes_when_the_difference_reaches_its_minimum(self):
        order = {"label": "more than a", "metric": "m", "reference": "variant:a", "min_difference": 0}
        self.assertTrue(verification.evaluate(order, self.case, {"m": 0.45}, {"a": {"m": 0.10}})["pass"])
        self.assertTrue(verification.evaluate(order, self.case, {"m": 0.10}, {"a": {"m": 0.10}})["pass"])
        self.assertFalse(verification.evaluate(order, self.case, {"m": 0.09}, {"a": {"m": 0.10}})["pass"])
        margin = {**order, "min_difference": 0.05}
        out = verification.evaluate(margin, self.case, {"m": 0.14}, {"a": {"m": 0.10}})
        self.assertFalse(out["pass"])
        self.assertAlmostEqual(out["error"], 0.04)
        self.assertEqual(out["min_difference"], 0.05)
        self.assertTrue(verification.evaluate(margin, self.case, {"m": 0.16}, {"a": {"m": 0.10}})["pass"])
        # without the other variant's run, or without a reference at all, an order fails
        self.assertFalse(verification.evaluate(order, self.case, {"m": 0.45}, {})["pass"])
        self.assertFalse(verification.evaluate({"label": "x", "metric": "m", "min_difference": 0},
                                               self.case, {"m": 0.45})["pass"])

    def test_face_pour_runs_each_variant_after_the_one_it_is_ordered_against(self):
        runs = verification.plan("face-pour", "full")
        self.assertEqual([r.variant for r in runs], ["no-extrapolation", "theta45", "theta45-rough"])
        self.assertEqual(verification.plan("face-pour", "quick"), [])
        for i, run in enumerate(runs):
            self.assertAlmostEqual(run.sets["domain.dx"], 0.001)
            orders = [c for c in run.checks if "min_difference" in c]
            self.assertEqual([c["reference"] for c in orders], [f"variant:{runs[i - 1].variant}"] if i else [])

    def test_every_case_plans_its_runs_and_names_known_references(self):
        for name in verification.verify_case_names():
            for mode in ("quick", "full"):
                for run in verification.plan(name, mode):
                    self.assertAlmostEqual(run.sets["domain.dx"], run.spec["resolution"]["length"] / run.cells)
                    for c in run.checks:
                        ref = c.get("reference")
                        if isinstance(ref, str) and not ref.startswith(("variant:", "openfoam:")):
                            verification.reference_value(run.case, ref)   # raises if unknown


class SlotArc(unittest.TestCase):
    def test_an_exact_arc_gives_its_radius(self):
        half, R = 5e-4, 5e-4 / math.cos(math.radians(45))
        x = np.linspace(0, half, 40)
        h = 1e-3 + R - np.sqrt(R * R - x * x)
        self.assertAlmostEqual(metrics.arc_radius(x, h, half) / R, 1.0, delta=1e-3)


class RiseSurface(unittest.TestCase):
    def test_the_column_surface_mean_is_the_arc_mean_above_the_flat_reservoir(self):
        # a half slot 0.5 mm wide at dx 0.2 mm (2.5 cells): a meniscus arc h(x) = c + R - sqrt(R^2 - x^2)
        # over 0 <= x <= 0.5 mm, the reservoir flat at y0 = 0.8 mm over 3.5-6 mm
        from capfoam.readers import Snapshot
        R, c, y0 = 0.5e-3 / math.cos(math.radians(45)), 1.7e-3, 0.8e-3
        x = np.linspace(0, 0.5e-3, 501)
        arc = np.column_stack([x, c + R - np.sqrt(R * R - x * x), np.full_like(x, 2e-4)])
        flat = np.column_stack([np.linspace(3.5e-3, 6e-3, 200), np.full(200, y0), np.full(200, 2e-4)])
        snap = Snapshot(time=0.0, points=np.vstack([arc, flat]), centres=np.zeros((1, 3)),
                        volumes=np.ones(1), fraction=np.zeros(1))
        geom = {"capillary": {"dx": 2e-4, "column_min": [0, 4e-4, 0], "column_max": [5e-4, 1, 8e-4],
                              "symmetry_at_column_min_x": True, "reservoir_surface_x": [3.5e-3, 6e-3]}}
        out = metrics.rise_metrics(snap, geom, "capillary", {})
        # the bins' means of a uniformly sampled arc: [0, 0.2), [0.2, 0.4), [0.4, 0.5] mm
        edges = [(0, 0.2e-3), (0.2e-3, 0.4e-3), (0.4e-3, 0.5e-3 + 1e-12)]
        want = np.mean([arc[(x >= a) & (x < b), 1].mean() for a, b in edges]) - y0
        self.assertAlmostEqual(out["mean_surface_height"], want, delta=1e-9)
        self.assertAlmostEqual(out["reservoir_level"], y0, delta=1e-12)


class Retention(unittest.TestCase):
    def test_trilinear_reads_a_linear_field_exactly_and_clamps_at_the_edges(self):
        i, j, k = np.meshgrid(np.arange(4), np.arange(5), np.arange(6), indexing="ij")
        a = (1 + 2 * i - 3 * j + 0.5 * k).astype(np.float32)
        g = np.array([[0.25, 1.5, 2.75], [2.9, 3.1, 0.0], [-1.0, 0.0, 0.0]])
        want = [1 + 0.5 - 4.5 + 1.375, 1 + 5.8 - 9.3, 1.0]
        np.testing.assert_allclose(retention.trilinear(a, g), want, atol=1e-5)

    def test_every_emitted_particle_is_accounted_for(self):
        rows = [{"emitted": "10", "reseed_added": "0", "particles": "10"},
                {"emitted": "10", "reseed_added": "2", "particles": "22"},
                {"emitted": "0", "reseed_added": "0", "particles": "21"}]
        self.assertEqual(retention.accounting(rows), (20, 2, 0, 21, 1))


class Ridge(unittest.TestCase):
    lc = 1e-3

    def test_a_wide_ridge_stands_at_twice_the_capillary_length_times_sin_half_theta(self):
        for theta in (30.0, 45.0, 90.0):
            H = ridge.flat_top_height(theta, self.lc)
            area = 10 * self.lc * H
            x, y, a = ridge.ridge_of_area(theta, area, self.lc)
            self.assertAlmostEqual(y[0] / H, 1.0, delta=1e-4)
            self.assertAlmostEqual(a / area, 1.0, delta=1e-6)
            # half-width (area + l_c^2 sin theta) / H: the edge's deficit below the flat top
            self.assertAlmostEqual(x[-1], (area + self.lc ** 2 * math.sin(math.radians(theta))) / H, delta=1e-3 * self.lc)

    def test_the_angle_under_load_reads_back_a_ridges_own_height(self):
        cols = (np.arange(25) + 0.5) * 1e-4
        x, y, _ = ridge.ridge_of_area(41.0, 3e-6, self.lc)
        h = ridge.mean_height_over(x, y, cols)
        self.assertAlmostEqual(ridge.angle_under_load(45.0, 3e-6, cols, h, self.lc), 41.0, delta=0.01)

    def test_a_narrow_ridge_is_an_arc_standing_lower(self):
        _, y, _ = ridge.ridge_of_area(45.0, 0.05 * self.lc ** 2, self.lc)
        self.assertLess(y[0], 0.6 * ridge.flat_top_height(45.0, self.lc))


class ColliderSdf(unittest.TestCase):
    """sdf_metrics on a box, whose signed distance is written down: outside |max(q, 0)|,
    inside max_a q_a, q = |x − c| − h per axis. The mesh is its 12 triangles, wound
    inward (the metrics orient it by its volume); the grid is that distance at voxel
    centres i·dx, clipped to the band, through pyopenvdb — and broken three ways."""
    dx, band, c = 0.002, 3, np.array([0.0, 0.0, 0.0])
    h = np.array([0.0502, 0.0302, 0.0402])     # corners 0.1 voxel past a centre: t_a(1 - t_a) = 0.09

    @classmethod
    def setUpClass(cls):
        import pyopenvdb as vdb
        cls.tmp = tempfile.TemporaryDirectory()
        d = pathlib.Path(cls.tmp.name)
        lo, hi = cls.c - cls.h, cls.c + cls.h
        v = [[(hi if i & 1 << a else lo)[a] for a in range(3)] for i in range(8)]
        f = [(0, 2, 3), (0, 3, 1), (4, 5, 7), (4, 7, 6), (0, 1, 5), (0, 5, 4),
             (2, 6, 7), (2, 7, 3), (0, 4, 6), (0, 6, 2), (1, 3, 7), (1, 7, 5)]
        f = [t[::-1] for t in f]                 # inward: the metrics must turn it
        cls.off = d / "box.off"
        cls.off.write_text("OFF\n8 12 0\n" + "".join("%.17g %.17g %.17g\n" % tuple(p) for p in v)
                           + "".join("3 %d %d %d\n" % t for t in f))
        n0 = np.floor(lo / cls.dx).astype(int) - cls.band - 2
        n1 = np.ceil(hi / cls.dx).astype(int) + cls.band + 2
        ijk = np.stack(np.meshgrid(*[np.arange(a, b + 1) for a, b in zip(n0, n1)], indexing="ij"), axis=-1)
        q = np.abs(ijk * cls.dx - cls.c) - cls.h
        phi = np.linalg.norm(np.maximum(q, 0), axis=-1) + np.minimum(q.max(axis=-1), 0)

        def write(name, field):
            g = vdb.FloatGrid(background=cls.band * cls.dx)
            g.transform = vdb.createLinearTransform(voxelSize=cls.dx)
            g.gridClass, g.name = vdb.GridClass.LEVEL_SET, "collider"
            g.copyFromArray(np.clip(field, -cls.band * cls.dx, cls.band * cls.dx).astype(np.float32),
                            ijk=tuple(int(a) for a in n0))
            vdb.write(str(d / name), grids=[g])
            return sdf_metrics.measure(d / name, cls.off, samples=4000, exact=400)

        cls.exact = write("exact.vdb", phi)
        cls.flipped = write("flipped.vdb", -phi)
        cls.eroded = write("eroded.vdb", phi + 0.6 * cls.dx)    # the surface 0.6 voxel in
        cls.steep = write("steep.vdb", 1.1 * phi)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_the_exact_field_passes_every_check_of_the_case(self):
        m = self.exact
        self.assertEqual(m["vertices"], 8)
        self.assertLessEqual(m["vertex_bound_excess"], 0.0)
        self.assertLess(m["exact_error_max"], 1e-4)          # float32 of values up to 3 dx
        self.assertEqual(m["exact_wrong_sign"], 0.0)
        self.assertAlmostEqual(m["gradient_median"], 1.0, delta=1e-5)
        self.assertAlmostEqual(m["volume_mesh"], 8 * np.prod(self.h), delta=1e-12)
        self.assertLess(abs(m["volume_relative"]), 5e-3)     # the mesher cuts the box's edges
        self.assertGreater(m["gradient_samples"], 3000)
        self.assertTrue(m["finite"])

    def test_a_corner_reads_the_trilinear_value_of_the_exact_field(self):
        # at a corner, t = 0.1 or 0.9 on every axis: the bound is dx (3 * 0.09)^(1/2)
        bound = math.sqrt(3 * 0.09)
        self.assertAlmostEqual(self.exact["vertex_abs_max"] - bound, self.exact["vertex_bound_excess"], delta=1e-6)

    def test_a_flipped_sign_fails_the_exact_and_volume_checks(self):
        self.assertGreater(self.flipped["exact_wrong_sign"], 0.99)
        self.assertGreater(self.flipped["exact_error_max"], 1.0)
        self.assertGreater(abs(self.flipped["volume_relative"]), 0.1)

    def test_a_surface_moved_by_0_6_voxel_fails_the_vertex_bound(self):
        # the exact field's trilinear value at a corner is positive (the box is convex
        # there); 0.6 dx more takes it past the bound, 0.52 dx
        self.assertGreater(self.exact["vertex_abs_max"], 0.0)
        self.assertGreater(self.eroded["vertex_bound_excess"], 0.6 - math.sqrt(3 * 0.09))
        self.assertAlmostEqual(self.eroded["exact_error_max"], 0.6, delta=1e-3)

    def test_a_field_of_slope_1_1_fails_the_gradient_check(self):
        self.assertAlmostEqual(self.steep["gradient_median"], 1.1, delta=1e-4)

    def test_a_collider_case_runs_capillary_sdf_beside_capillary_run(self):
        run = verification.plan("man-sdf", "quick")[0]
        with tempfile.TemporaryDirectory() as work:
            rec = verification.execute(run, work, binary=pathlib.Path(work) / "bin" / "capillary-run")
        self.assertEqual(rec["status"], "unavailable")
        self.assertIn(str(pathlib.Path(work) / "bin" / "capillary-sdf"), rec["error"])
        self.assertFalse(rec["passed"])
        self.assertEqual(rec["command"][rec["command"].index("--dx") + 1], f"{1.8 / run.cells:.12g}")

    def test_the_winding_number_is_one_inside_zero_outside(self):
        pts, tris = sdf_metrics.read_off(self.off)
        tris = sdf_metrics.oriented(pts, tris)
        w = sdf_metrics.winding_number(np.array([[0.01, 0.0, 0.0], [0.06, 0.0, 0.0], [0.0, 0.0, -0.045]]), pts, tris)
        np.testing.assert_allclose(w, [1.0, 0.0, 0.0], atol=1e-12)
        # inside: the nearest face, y = 0.0302; outside past an edge: the edge
        d = sdf_metrics.mesh_distance(np.array([[0.01, 0.0, 0.0], [0.06, 0.04, 0.0]]), pts, tris)
        np.testing.assert_allclose(d, [0.0302, math.hypot(0.06 - 0.0502, 0.04 - 0.0302)], atol=1e-12)


if __name__ == "__main__":
    unittest.main()
