#!/usr/bin/python3
"""CI smoke test of one OpenFOAM case: blockMesh, checkMesh and 5 interFoam time steps.

  tests/openfoam/smoke_case.py CASE [--variant V] [--np N] --work DIR

Runs scripts/foam/run_openfoam.py's machinery on a clean copy in DIR (never in cases/)
with --steps 5 and fails unless checkMesh says "Mesh OK.", interFoam ran exactly 5 time
steps and ended normally, and the metrics of the last written time can be computed.
"""
import argparse
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "scripts" / "foam"))
from capfoam.cases import Case  # noqa: E402
from capfoam.foamrun import run_openfoam  # noqa: E402
from capfoam import series  # noqa: E402

STEPS = 5


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("case")
    ap.add_argument("--variant")
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--work", required=True)
    args = ap.parse_args()
    case = Case(args.case, args.variant)
    dest, record = run_openfoam(case, args.work, np=args.np, steps=STEPS)
    failures = []
    if "Mesh OK." not in (dest / "log.checkMesh").read_text():
        failures.append("checkMesh did not report 'Mesh OK.'")
    log = (dest / "log.interFoam").read_text()
    steps = len(re.findall(r"^Time = ", log, flags=re.M))
    if steps != STEPS:
        failures.append(f"interFoam ran {steps} time steps, expected {STEPS}")
    if not re.search(r"^End\s*$", log, flags=re.M):
        failures.append("interFoam did not end normally")
    rows = series.openfoam_series(case, dest)
    if len(rows) != 2 or not all(r.get("time") is not None for r in rows):
        failures.append(f"metrics: expected the times 0 and step {STEPS}, got {len(rows)} rows")
    for f in failures:
        print(f"FAIL {case.label}: {f}", file=sys.stderr)
    print(f"{case.label}: {STEPS} steps, np={args.np}, {record['wall_seconds']} s"
          + ("" if failures else ", ok"))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
