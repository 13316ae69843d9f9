#!/usr/bin/python3
"""Run the OpenFOAM interFoam side of a case from a clean copy in a work folder.

  scripts/foam/run_openfoam.py sessile-drop --variant theta30          # full run, serial
  scripts/foam/run_openfoam.py capillary-rise --np 4                   # decomposePar + mpiexec
  scripts/foam/run_openfoam.py static-drop --steps 5 --work /tmp/w     # smoke: 5 time steps
  scripts/foam/run_openfoam.py inclined-drop --set theta0=70           # any caseParameters key
  scripts/foam/run_openfoam.py --all                                   # every case and variant, one at a time
  scripts/foam/run_openfoam.py --list

The copy goes to WORK/<case>-<variant>/openfoam (WORK = --work, $CAPILLARY_FOAM_WORK or
build/foam-work); cases/ is never written.  After a full run the metrics are computed
(scripts/foam/metrics.py) into WORK/<case>-<variant>/openfoam/metrics.json.
"""
import argparse
import sys

sys.path.insert(0, __file__.rsplit("/", 1)[0])
from capfoam.cases import Case, default_work_root, foam_case_names  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("case", nargs="?")
    ap.add_argument("--variant", help="case variant (default: the case's default_variant)")
    ap.add_argument("--all-variants", action="store_true", help="run every variant in turn")
    ap.add_argument("--work", default=str(default_work_root()), help="work root folder")
    ap.add_argument("--np", type=int, default=1, help="MPI ranks (decomposePar + mpiexec when > 1)")
    ap.add_argument("--steps", type=int, help="stop after this many time steps (smoke test)")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                    help="override a system/caseParameters entry in the copy")
    ap.add_argument("--no-metrics", action="store_true")
    ap.add_argument("--all", action="store_true", help="every case, every variant, one after another")
    ap.add_argument("--list", action="store_true", help="list cases and variants")
    args = ap.parse_args()
    if args.all:
        runs = [(name, v) for name in foam_case_names() for v in (Case(name).variants() or [None])]
    elif args.case:
        runs = [(args.case, v) for v in (Case(args.case).variants() if args.all_variants else [args.variant])]
    if args.list or not (args.case or args.all):
        for name in foam_case_names():
            print(name, " ".join(Case(name).variants()))
        return 0
    params = dict(kv.split("=", 1) for kv in args.set)
    from capfoam.foamrun import run_openfoam
    for name, v in runs:
        case = Case(name, v)
        dest, record = run_openfoam(case, args.work, np=args.np, steps=args.steps, params=params)
        if not args.steps and not args.no_metrics:
            from capfoam.series import openfoam_series, write_metrics
            out = write_metrics(case, openfoam_series(case, dest), dest / "metrics.json",
                                wall_seconds=record["wall_seconds"],
                                cpu_seconds=record.get("interfoam_cpu_seconds"))
            print(f"run_openfoam: metrics in {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
