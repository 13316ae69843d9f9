#!/usr/bin/python3
"""scripts/bench.py's arithmetic (capfoam/benchmarks.py) against written-down answers."""
import pathlib
import sys
import unittest

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "scripts" / "foam"))
from capfoam import benchmarks as B  # noqa: E402
from capfoam import performance_report as P  # noqa: E402


def record(name, group, s, particles, band):
    return {"name": name, "group": group, "status": "ok", "seconds_per_substep": s,
            "particles_mean": particles, "band_voxels_mean": band}


class Growth(unittest.TestCase):
    def test_linear_cost_has_exponent_one(self):
        # twice the particles and the band, twice the seconds: k = 1 against each
        g = B.growth([record("a", "g", 0.5, 1000, 4000), record("b", "g", 1.0, 2000, 8000)])["g"]
        for k in ("particles", "band_voxels", "particles_and_band"):
            self.assertAlmostEqual(g[k], 1.0, places=12)

    def test_quadratic_cost_and_mixed_growth(self):
        # 8x the particles, 4x the band, 16x the seconds: k = 4/3 and 2, and against the sum
        # ln 16 / ln((8000 + 4000) / (1000 + 1000)) = ln 16 / ln 6
        g = B.growth([record("a", "g", 1.0, 1000, 1000), record("b", "g", 16.0, 8000, 4000)])["g"]
        self.assertAlmostEqual(g["particles"], 4 / 3, places=12)
        self.assertAlmostEqual(g["band_voxels"], 2.0, places=12)
        self.assertAlmostEqual(g["particles_and_band"], 1.5474112289381663, places=12)

    def test_single_resolution_or_failed_run_has_no_growth(self):
        bad = {**record("b", "g", 2.0, 2000, 2000), "status": "failed"}
        self.assertEqual(B.growth([record("a", "g", 1.0, 1000, 1000), bad]), {})


class PerfReport(unittest.TestCase):
    def test_rows_are_parsed_and_sorted(self):
        text = """# Samples: 10K of event 'cpu-clock'
#
# Overhead  Shared Object        Symbol
# ........  ...................  ......
#
     3.50%  libopenvdb.so.10.0   [.] openvdb::v10_0::tools::FastSweeping::sweep
    41.25%  capillary-run        [.] capillary::gatherFace(int, openvdb::Coord const&)
     0.10%  [kernel.kallsyms]    [k] clear_page_erms
"""
        rows = B.parse_perf_report(text)
        self.assertEqual(rows[0], (41.25, "capillary-run", "capillary::gatherFace(int, openvdb::Coord const&)"))
        self.assertEqual([r[0] for r in rows], [41.25, 3.50, 0.10])


class Symbols(unittest.TestCase):
    def test_templates_and_signatures_fold(self):
        sym = ("openvdb::v10_0::tools::FastSweeping<openvdb::v10_0::Grid<openvdb::v10_0::tree::Tree<int> >, "
               "float>::SweepingKernel::sweep()::{lambda(tbb::blocked_range<unsigned long> const&)#1}::operator()")
        self.assertEqual(P._short(sym), "openvdb::tools::FastSweeping<…>::SweepingKernel::sweep()::{lambda(…)#1}::operator()")

    def test_perf_padding_columns_are_dropped(self):
        rows = B.parse_perf_report("    19.21%  capillary-run   [.] capillary::MacSampler::component    -      -  \n")
        self.assertEqual(rows, [(19.21, "capillary-run", "capillary::MacSampler::component")])


class SdfSummary(unittest.TestCase):
    def test_summary_line(self):
        log = ("capillary-sdf: AABB tree in 0.04 s; mesh is closed (0 border edges)\n"
               "capillary-sdf: band 3 voxels at dx 0.001 m: 11807825 active voxels, 5917 candidate "
               "leaves (1724 skipped), 19903118 queries (168707 signed by the winding number), 0 rim "
               "voxels cut, 12.5 s\n"
               "capillary-sdf: wrote /tmp/m.vdb")
        self.assertEqual(B._sdf_summary(log), {"active_voxels": 11807825, "queries": 19903118,
                                               "winding_signed": 168707, "build_seconds": 12.5})


class Render(unittest.TestCase):
    def test_blocks_are_filled_and_missing_ones_say_the_command(self):
        doc = {"benchmarks": [{**record("dam", "dam break", 0.25, 1e5, 2e5), "resolution": "dx = 2.5 mm",
                               "substeps": 100, "fluid_cells_mean": 16000.0, "particle_substeps_per_second": 4e5,
                               "peak_rss_bytes": 2**30, "bytes_per_particle": 10737.0, "threads": 2,
                               "stage_seconds_per_substep": {"pressure": 0.05, "fluid_sdf": 0.2}}],
               "suites": [], "profiles": [], "growth": {}}
        body = P.scenes_block(doc)
        self.assertIn("| dam | dx = 2.5 mm | 100 | 100 000 | 16 000 | 200 000 | 0.25 | 400 000 | 1 024 | 10 737 | — |", body)
        self.assertIn("50 (20%)", P.stages_block(doc))     # 50 ms of 250: 20%
        self.assertIn("`scripts/bench.py pressure`", P.suite_block(doc, "pressure"))


if __name__ == "__main__":
    unittest.main()
