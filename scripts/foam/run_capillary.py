#!/usr/bin/python3
"""Run this solver's (capillary's) side of a case and compute its metrics.

  scripts/foam/run_capillary.py sessile-drop --variant theta30
  scripts/foam/run_capillary.py static-drop --set solver.cfl=0.5 --binary build/drivers/capillary-run
  scripts/foam/run_capillary.py --all

Runs build/drivers/capillary-run cases/<name>/scene.yaml --out WORK/<case>-<variant>/capillary
with the variant's --set overrides, then writes metrics.json there.  When the solver
cannot run the case (not built, or it rejects the scene — e.g. the surface-tension and
contact-angle keys before those features land) it says so, "this solver cannot run case
X yet: <its error>", records it in status.json for compare.py, and exits with status 3.
"""
import argparse
import sys

sys.path.insert(0, __file__.rsplit("/", 1)[0])
from capfoam.cases import Case, default_work_root, foam_case_names  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("case", nargs="?")
    ap.add_argument("--variant")
    ap.add_argument("--all", action="store_true", help="every case and variant")
    ap.add_argument("--work", default=str(default_work_root()))
    ap.add_argument("--binary", help="capillary-run (default build/drivers/capillary-run)")
    ap.add_argument("--set", action="append", default=[], metavar="KEY.PATH=VALUE")
    args = ap.parse_args()
    if args.all:
        runs = [(n, v) for n in foam_case_names() for v in (Case(n).variants() or [None])]
    elif args.case:
        runs = [(args.case, args.variant)]
    else:
        ap.error("name a case or --all")
    from capfoam.caprun import run_capillary
    from capfoam import series
    failed = 0
    for name, variant in runs:
        case = Case(name, variant)
        status = run_capillary(case, args.work, args.binary, args.set)
        if status["status"] != "ok":
            failed += 1
            continue
        out = case.work_dir(args.work) / "capillary"
        rows = series.capillary_series(case, out, status["fps"])
        path = series.write_metrics(case, rows, out / "metrics.json",
                                    wall_seconds=status.get("wall_seconds"), side="capillary")
        print(f"run_capillary: metrics in {path}")
    return 3 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
