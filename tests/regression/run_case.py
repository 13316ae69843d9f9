#!/usr/bin/python3
"""Regression harness: run one small case, compare its metrics with a stored reference.

  run_case.py --driver build/drivers/capillary-run --frame-metrics build/tests/regression/
      capillary-frame-metrics tests/regression/cases/dam_break.yaml [--regenerate]

Runs capillary-run on the case into a temporary folder and computes, at the final time:
particles, fluid_cells, volume, kinetic_energy and max_speed (the last row of stats.csv),
substeps and pressure_iterations (totals over stats.csv) and the particle centroid (the
last frame's `particles` grid). Each is compared with references/<case>.json, which holds
per metric the value, the tolerance and why that tolerance: |value − ref| must be within
rtol·|ref| + atol (centroid: every component within atol_dx·dx). Prints a table and exits
1 on any miss. --regenerate writes the reference from this run instead, keeping the
tolerances (and their reasons) already in the file; new metrics get DEFAULTS below.
Regenerated references must be reviewed (git diff) before they are committed.
"""
import argparse
import csv
import datetime
import json
import os
import subprocess
import sys
import tempfile
import time

import yaml

HERE = os.path.dirname(os.path.abspath(__file__))

# Default tolerances. The runs are deterministic on one machine; the tolerances absorb
# what changes between compilers, BLAS/hypre builds and TBB thread counts (round-off,
# amplified over a few hundred substeps of a free-surface flow), while catching real
# changes in the solver.
DEFAULTS = {
    "volume": {"rtol": 0.01, "why": "fluid volume is conserved by the projection and "
               "density correction; a 1% drift is a real change, round-off is far below"},
    "kinetic_energy": {"rtol": 0.05, "why": "energy follows the flow's dissipation (APIC/"
                       "FLIP, CFL); round-off moves it well under 5%"},
    "max_speed": {"rtol": 0.10, "why": "a maximum over particles is set by a single "
                  "splash particle, so it is the noisiest metric"},
    "particles": {"rtol": 0, "why": "no particle is created or deleted without emitters: "
                  "reseeding adds none by default and passes a crowded cell's excess to its "
                  "neighbours; the count is exact"},
    "fluid_cells": {"rtol": 0.02, "why": "cells under the rebuilt surface; surface "
                    "position within ~0.1 dx gives ~1% for these small bodies"},
    "centroid": {"atol_dx": 0.5, "why": "the centre of mass moves ballistically/with the "
                 "flow; half a cell is far above round-off and below any real change"},
    "substeps": {"rtol": 0.05, "why": "dt follows max speed (CFL); a few % of steps"},
    "pressure_iterations": {"rtol": 0.15, "why": "AMG-CG counts shift by one iteration "
                            "on round-off; totals over the run within 15%"},
}


def run_case(driver, frame_metrics, case, workdir):
    out = os.path.join(workdir, "out")
    t0 = time.time()
    p = subprocess.run([driver, case, "--out", out, "--quiet"], capture_output=True, text=True)
    seconds = time.time() - t0
    if p.returncode != 0:
        sys.exit(f"capillary-run failed ({p.returncode}) on {case}:\n{p.stderr}")
    with open(os.path.join(out, "stats.csv")) as f:
        rows = list(csv.DictReader(f))
    last = rows[-1]
    frames = sorted(f for f in os.listdir(out) if f.startswith("frame.") and f.endswith(".vdb"))
    q = subprocess.run([frame_metrics, os.path.join(out, frames[-1])], capture_output=True,
                       text=True, check=True)
    particles = json.loads(q.stdout)
    metrics = {
        "particles": int(last["particles"]),
        "fluid_cells": int(last["fluid_cells"]),
        "volume": float(last["volume"]),
        "kinetic_energy": float(last["kinetic_energy"]),
        "max_speed": float(last["max_speed"]),
        "centroid": particles["centroid"],
        "substeps": len(rows),
        "pressure_iterations": sum(int(r["pressure_iterations"]) for r in rows),
    }
    if particles["particles"] != metrics["particles"]:
        sys.exit(f"{frames[-1]} holds {particles['particles']} particles, stats.csv says "
                 f"{metrics['particles']}")
    with open(os.path.join(out, "run.json")) as f:
        record = json.load(f)
    info = {"time": float(last["time"]), "frame": frames[-1], "seconds": round(seconds, 2),
            "dx": yaml.safe_load(record["scene"])["domain"]["dx"],
            "capillary": record.get("capillary"), "versions": record.get("versions"),
            "threads": record.get("threads"), "ranks": record.get("ranks")}
    return metrics, info


def git_commit():
    p = subprocess.run(["git", "-C", HERE, "rev-parse", "--short", "HEAD"],
                       capture_output=True, text=True)
    return p.stdout.strip() or "unknown"


def compare(metrics, reference, dx):
    ok = True
    print(f"{'metric':<20} {'reference':>26} {'value':>26} {'diff':>10} {'tolerance':>10}  ")
    for name, ref in reference["metrics"].items():
        value, want = metrics[name], ref["value"]
        if isinstance(want, list):
            diff = max(abs(a - b) for a, b in zip(value, want))
            tol = ref.get("atol_dx", 0) * dx + ref.get("atol", 0)
            show = lambda v: "[" + ", ".join(f"{x:.5g}" for x in v) + "]"
        else:
            diff = abs(value - want)
            tol = ref.get("rtol", 0) * abs(want) + ref.get("atol", 0)
            show = lambda v: f"{v:.8g}"
        good = diff <= tol
        ok &= good
        print(f"{name:<20} {show(want):>26} {show(value):>26} {diff:10.3g} {tol:10.3g}  "
              f"{'ok' if good else 'MISS'}")
    return ok


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--driver", required=True)
    ap.add_argument("--frame-metrics", required=True)
    ap.add_argument("--regenerate", action="store_true")
    ap.add_argument("case")
    a = ap.parse_args()
    name = os.path.splitext(os.path.basename(a.case))[0]
    ref_path = os.path.join(HERE, "references", name + ".json")
    with tempfile.TemporaryDirectory(prefix=f"capillary-regression-{name}-") as tmp:
        metrics, info = run_case(a.driver, a.frame_metrics, a.case, tmp)
    print(f"case {name}: t = {info['time']:.4g} s, {metrics['substeps']} substeps, "
          f"{info['seconds']} s wall")
    old = {}
    if os.path.exists(ref_path):
        with open(ref_path) as f:
            old = json.load(f)
    if a.regenerate:
        ref = {"case": name,
               "note": "generated by scripts/regenerate_references.sh; review before commit",
               "generated": {"date": datetime.date.today().isoformat(), "commit": git_commit(),
                             **info},
               "metrics": {}}
        for k, v in metrics.items():
            tol = {t: w for t, w in old.get("metrics", {}).get(k, DEFAULTS[k]).items()
                   if t != "value"}
            ref["metrics"][k] = {"value": v, **tol}
        with open(ref_path, "w") as f:
            json.dump(ref, f, indent=2)
            f.write("\n")
        print(f"wrote {ref_path}")
        return 0
    if not old:
        sys.exit(f"no reference {ref_path}; create it with scripts/regenerate_references.sh")
    ok = compare(metrics, old, info["dx"])
    print(f"case {name}: {'PASS' if ok else 'FAIL'} against {ref_path} "
          f"(generated {old['generated']['date']} at {old['generated']['commit']})")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
