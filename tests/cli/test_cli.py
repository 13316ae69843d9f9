#!/usr/bin/python3
"""capillary-run's command-line behaviour (ctest label cli).

Asserts DESIGN's "Errors" contract: bad input (unknown key, wrong type, negative dx,
missing file, a grid whose estimated memory exceeds the machine, an unknown option, a
missing or absurdly sized mesh, keyframes out of order) is
rejected before the run starts, exits non-zero with a message naming the key or the
file, and writes nothing (the --out folder does not exist afterwards). And the good path:
the built-in scene to t = 0.05 s (one frame at 24 fps) exits 0 and writes frame.0000.vdb,
frame.0001.vdb, stats.csv (DESIGN's columns) and run.json (totals.wall_seconds), and the
frames open with pyopenvdb and vdb_print; `output.grids: diagnostic` adds the contact-angle
stage's grids, which hold what they must on a 90° hemisphere. `--help-scene --format
markdown` reproduces docs/scene-reference.md byte for byte, and an unknown --format is
rejected.

Usage: CAPILLARY_RUN=build/drivers/capillary-run /usr/bin/python3 test_cli.py [Test.name]
"""
import csv
import json
import os
import shutil
import subprocess
import tempfile
import unittest

DRIVER = os.environ.get("CAPILLARY_RUN", "capillary-run")
SCENES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "scenes")
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def run(*args, timeout=300):
    tmp = tempfile.mkdtemp(prefix="capillary-cli-")
    out = os.path.join(tmp, "out")
    p = subprocess.run([DRIVER, *args, "--out", out], capture_output=True, text=True,
                       timeout=timeout)
    return p, out, tmp


class BadInput(unittest.TestCase):
    def expect_rejected(self, args, *needles):
        p, out, tmp = run(*args)
        try:
            self.assertNotEqual(p.returncode, 0, p.stderr)
            for n in needles:
                self.assertIn(n, p.stderr, f"stderr does not name {n!r}")
            self.assertFalse(os.path.exists(out), f"{out} was written by a rejected run")
        finally:
            shutil.rmtree(tmp)

    def scene(self, name):
        return os.path.join(SCENES, name)

    def test_unknown_key(self):
        self.expect_rejected([self.scene("unknown_key.yaml")], "unknown_key.yaml", "solver.cfll")

    def test_wrong_type(self):
        self.expect_rejected([self.scene("wrong_type.yaml")], "wrong_type.yaml", "time.end")

    def test_negative_dx(self):
        self.expect_rejected([self.scene("negative_dx.yaml")], "negative_dx.yaml", "domain.dx")

    def test_missing_file(self):
        self.expect_rejected([self.scene("no_such_scene.yaml")], "no_such_scene.yaml")

    def test_memory(self):
        self.expect_rejected([self.scene("too_much_memory.yaml")], "too_much_memory.yaml",
                             "domain.dx", "memory")

    def test_mesh_missing(self):
        self.expect_rejected([self.scene("mesh_missing.yaml")], "no_such_mesh.obj",
                             "colliders[0].mesh")

    def test_mesh_unscaled(self):
        self.expect_rejected([self.scene("mesh_unscaled_head.yaml")], "head.off", "scale")

    def test_mesh_keyframe_order(self):
        self.expect_rejected([self.scene("mesh_keyframe_order.yaml")], "mesh_keyframe_order.yaml",
                             "colliders[0].mesh.keyframes[2].time")

    def test_unknown_set_key(self):
        self.expect_rejected(["--set", "solver.cfll=0.5"], "solver.cfll")

    def test_unknown_option(self):
        self.expect_rejected(["--frobnicate"], "--frobnicate")


class Help(unittest.TestCase):
    def test_help_scene(self):
        p = subprocess.run([DRIVER, "--help-scene"], capture_output=True, text=True, timeout=60)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertIn("domain.dx", p.stdout)

    def test_help_scene_unknown_format(self):
        # CLI11's IsMember check: the message names the option, the value and the choices.
        p = subprocess.run([DRIVER, "--help-scene", "--format", "html"], capture_output=True,
                           text=True, timeout=60)
        self.assertNotEqual(p.returncode, 0, p.stdout)
        self.assertEqual(p.stdout, "", "a rejected --format printed a reference")
        for n in ["--format", "html", "text", "markdown"]:
            self.assertIn(n, p.stderr, f"stderr does not name {n!r}")

    def test_scene_reference_is_current(self):
        # docs/scene-reference.md is generated from the schema; a key added, renamed or
        # re-documented in lib/capillary/core/scene_schema.cpp must be regenerated there.
        p = subprocess.run([DRIVER, "--help-scene", "--format", "markdown"], capture_output=True,
                           timeout=60)
        self.assertEqual(p.returncode, 0, p.stderr.decode())
        path = os.path.join(ROOT, "docs", "scene-reference.md")
        with open(path, "rb") as f:
            stored = f.read()
        if stored != p.stdout:
            old, new = stored.decode().splitlines(), p.stdout.decode().splitlines()
            first = next((i for i, (a, b) in enumerate(zip(old, new)) if a != b),
                         min(len(old), len(new)))
            self.fail(f"{path} is not the schema's current reference (first difference at "
                      f"line {first + 1}: {old[first] if first < len(old) else '<end>'!r} vs "
                      f"{new[first] if first < len(new) else '<end>'!r}); regenerate it with\n"
                      f"  build/drivers/capillary-run --help-scene --format markdown "
                      f"> docs/scene-reference.md\nand commit it")


class DefaultScene(unittest.TestCase):
    def test_default_scene(self):
        p, out, tmp = run("--set", "time.end=0.05", "--quiet")
        try:
            self.assertEqual(p.returncode, 0, p.stderr)
            for f in ["frame.0000.vdb", "frame.0001.vdb", "stats.csv", "run.json"]:
                self.assertTrue(os.path.isfile(os.path.join(out, f)), f"no {f}")
            self.assertEqual([f for f in os.listdir(out) if f.endswith(".tmp")], [])
            with open(os.path.join(out, "stats.csv")) as f:
                rows = list(csv.DictReader(f))
            self.assertGreater(len(rows), 0)
            for col in ["step", "time", "dt", "particles", "fluid_cells", "volume",
                        "kinetic_energy", "max_speed", "pressure_iterations",
                        "pressure_residual", "viscosity_iterations"]:
                self.assertIn(col, rows[0], f"stats.csv has no column {col}")
            self.assertEqual(list(rows[0])[:3], ["step", "time", "dt"])
            self.assertAlmostEqual(float(rows[-1]["time"]), 1 / 24, places=9)
            with open(os.path.join(out, "run.json")) as f:
                record = json.load(f)
            self.assertGreater(record["totals"]["wall_seconds"], 0)
            frame = os.path.join(out, "frame.0001.vdb")
            # Debian's pyopenvdb 10.0 has no PointDataGrid type: readAllGridMetadata and
            # read(..., 'particles') raise TypeError on our frames, so Python sees only the
            # level set; the points grid is checked with vdb_print below.
            check = ("import pyopenvdb as vdb, sys\n"
                     "g = vdb.read(sys.argv[1], 'surface')\n"
                     "assert g.gridClass == vdb.GridClass.LEVEL_SET, g.gridClass\n"
                     "assert g.activeVoxelCount() > 0\n"
                     "assert vdb.readGridMetadata(sys.argv[1], 'surface').name == 'surface'\n")
            c = subprocess.run(["/usr/bin/python3", "-c", check, frame], capture_output=True,
                               text=True)
            self.assertEqual(c.returncode, 0, c.stderr)
            v = subprocess.run(["vdb_print", "-l", frame], capture_output=True, text=True)
            self.assertEqual(v.returncode, 0, v.stderr)
            self.assertIn("Name: surface", v.stdout)
            self.assertIn("Name: particles", v.stdout)
            self.assertIn("ptdataidx", v.stdout)  # a PointDataGrid
        finally:
            shutil.rmtree(tmp)


class DiagnosticGrids(unittest.TestCase):
    def test_wetting_scene_writes_the_contact_angle_stage_grids(self):
        # output.grids: diagnostic adds stage 4's wetted surface, κ and κ⊥ (1/m), read back
        # for what they must hold on a θ = 90° hemisphere (R0 = 1 mm, its own equilibrium):
        # κ near the apex 2/R0 = 2000 1/m (the fit, within 10%; 2143 measured at 2 ms, the
        # inviscid drop rocking a little at the symmetry corner); inside the plate beneath
        # the drop the wetted surface reads liquid (Algorithm 1 continues it down); κ⊥
        # given beside the plate, where the ghosts read it.
        p, out, tmp = run(os.path.join(SCENES, "wetting_diagnostic.yaml"), "--quiet")
        try:
            self.assertEqual(p.returncode, 0, p.stderr)
            frame = os.path.join(out, "frame.0001.vdb")
            check = """
import pyopenvdb as vdb, sys
f = sys.argv[1]
grids = {n: vdb.read(f, n) for n in ("surface_wetted", "curvature", "curvature_across_walls")}
def at(name, x):
    g = grids[name]
    return g.getConstAccessor().getValue(g.transform.worldToIndexCellCentered(x))
assert grids["surface_wetted"].gridClass == vdb.GridClass.LEVEL_SET
k = at("curvature", (0.00005, 0.00095, 0.00005))
assert abs(k - 2000.0) < 200.0, ("apex curvature", k)
w = at("surface_wetted", (0.0002, -0.00015, 0.0002))
assert w < 0, ("wetted surface beneath the drop", w)
assert grids["curvature_across_walls"].activeVoxelCount() > 0
"""
            c = subprocess.run(["/usr/bin/python3", "-c", check, frame], capture_output=True,
                               text=True)
            self.assertEqual(c.returncode, 0, c.stderr)
        finally:
            shutil.rmtree(tmp)


if __name__ == "__main__":
    unittest.main()
