#!/usr/bin/python3
"""Run the verification cases, check them against their references, render the report.

  scripts/verify.py --quick                      every case, small and short (CI, minutes)
  scripts/verify.py --full                       every case at every resolution (hours)
  scripts/verify.py --full sessile-drop --cells 8 16 --variant theta30
  scripts/verify.py --full stability-map --factor baseline σ        a map's rows
  scripts/verify.py --render                     docs/validation.md + README summary from results/
  scripts/verify.py --render --check             exit 1 when those files differ from results/
  scripts/verify.py --recheck                    re-judge stored runs by the current case.json
  scripts/verify.py --list                       the cases, their variants and resolutions
  scripts/verify.py --foam sessile-drop          interFoam's side, stored beside the case

A case is a folder in cases/ whose case.json has a "verify" block (scripts/foam/capfoam/
verification.py explains it): the claim, the reference answer and each check's
tolerance. A run's record — inputs, resolution, measured values, reference, tolerance,
pass/fail, wall seconds, substeps, particles, threads, commit, machine — goes to
results/<case>.json (--full; runs with the same variant, resolution and sweep point
are replaced, others kept) or results/quick/<case>.json (--quick, not rendered).
--full re-renders the docs from every results/*.json. The exit status is 1 when any
run missed a tolerance or failed, 2 on bad arguments.

Frames go to build/verify-work/<case>/<run>/ and are deleted after measuring unless
--keep-frames. The solver is build/drivers/capillary-run (--binary to choose); a collider
case (kind "sdf") runs capillary-sdf from the same folder and keeps its .vdb with
--keep-frames.
"""
import argparse
import sys
import time

sys.path.insert(0, str(__import__("pathlib").Path(__file__).resolve().parent / "foam"))
from capfoam import verification as V  # noqa: E402
from capfoam import verification_report as R  # noqa: E402
from capfoam.cases import ROOT, Case  # noqa: E402


def render(check):
    texts = R.render()
    stale = [p for p, t in texts.items() if not p.is_file() or p.read_text() != t]
    if check:
        for p in stale:
            print(f"verify: {p.relative_to(ROOT)} does not match results/*.json; "
                  f"run scripts/verify.py --render and commit it", file=sys.stderr)
        return 1 if stale else 0
    for p, t in texts.items():
        p.write_text(t)
    R.figure()
    print(f"verify: rendered {', '.join(str(p.relative_to(ROOT)) for p in texts)} and {R.FIGURE.relative_to(ROOT)}")
    return 0


def list_cases():
    for name in V.verify_case_names():
        spec = Case(name).spec["verify"]
        modes = "; ".join(f"{m}: {spec['resolution']['label']} {' '.join(f'{c:g}' for c in d['cells'])}"
                          f", variants {' '.join(d.get('variants') or ['default'])}"
                          for m, d in spec["modes"].items())
        print(f"{name}: {spec['claim']}\n    {modes}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    mode = ap.add_mutually_exclusive_group()
    mode.add_argument("--quick", action="store_const", dest="mode", const="quick")
    mode.add_argument("--full", action="store_const", dest="mode", const="full")
    ap.add_argument("cases", nargs="*", metavar="CASE")
    ap.add_argument("--cells", nargs="+", type=float, help="resolutions (cells per the case's length)")
    ap.add_argument("--variant", nargs="+", help="variants (default: the mode's)")
    ap.add_argument("--factor", nargs="+", help="only the sweep points of these factors (a map's rows)")
    ap.add_argument("--render", action="store_true", help="only render the docs from results/")
    ap.add_argument("--check", action="store_true", help="with --render: fail if the docs are stale")
    ap.add_argument("--recheck", action="store_true",
                    help="re-evaluate the stored runs against the cases' current tolerances, then render")
    ap.add_argument("--list", action="store_true")
    ap.add_argument("--foam", action="store_true",
                    help="run interFoam's side of the cases' variants (hours) and store it in "
                         "cases/<case>/openfoam-reference.json")
    ap.add_argument("--np", type=int, default=1, help="with --foam: MPI ranks for interFoam")
    ap.add_argument("--binary", help="capillary-run (default build/drivers/capillary-run)")
    ap.add_argument("--work", default=str(ROOT / "build" / "verify-work"))
    ap.add_argument("--results", help="results folder (default results/, results/quick for --quick)")
    ap.add_argument("--keep-frames", action="store_true")
    args = ap.parse_args()
    if args.list:
        return list_cases()
    if args.recheck:
        for name in args.cases or V.verify_case_names():
            V.recheck(name)
        return render(check=False)
    if args.render:
        return render(args.check)
    known = V.verify_case_names()
    if args.foam:
        from capfoam.cases import foam_case_names
        names = [n for n in (args.cases or known) if n in foam_case_names()]
        for name in names:
            spec = V.Case(name).spec
            variants = args.variant or spec["verify"]["modes"]["full"].get("variants") or [V.Case(name).variant]
            variants = [v for v in variants if v is None or "openfoam" in spec["variants"].get(v, {})]
            print(f"verify: interFoam reference of {name}: {V.run_foam(name, variants, ROOT / 'build' / 'foam-work', args.np)}")
        return 0
    if not args.mode:
        ap.error("say --quick or --full (or --render, --list, --foam)")
    for name in args.cases:
        if name not in known:
            ap.error(f"no verification case '{name}' (known: {', '.join(known)})")
    results = args.results or (V.RESULTS / "quick" if args.mode == "quick" else V.RESULTS)
    failed = []
    t0 = time.monotonic()
    for name in args.cases or known:
        try:
            runs = V.plan(name, args.mode, args.cells, args.variant)
            if args.factor:
                runs = [r for r in runs if r.factor in args.factor]
        except KeyError as e:
            ap.error(f"case {name}: {e}")
        for run in runs:
            print(f"verify: {name} {run.key} ...", end="", flush=True)
            rec = V.execute(run, args.work, args.binary, keep=args.keep_frames, peers=V.peers_of(run, results))
            V.store(name, [rec], results)
            verdict = "passed" if rec["passed"] else ("FAILED" if rec["status"] == "ok" else "RUN FAILED")
            print(f" {verdict} ({rec.get('wall_seconds') or 0:.0f} s)")
            for c in rec.get("checks", []):
                if not c["pass"] and not c.get("report_only"):
                    print(f"    {c.get('label', c['metric'])}: measured {c['measured']}, reference "
                          f"{c.get('reference')}, tolerance {R._tolerance(c)}")
            if rec["status"] != "ok":
                print(f"    {rec.get('error')}")
            if not rec["passed"]:
                failed.append(f"{name} {run.key}")
    if args.mode == "full" and not args.results:
        render(check=False)
    print(f"verify: {len(failed)} failed in {time.monotonic() - t0:.0f} s" + (": " + "; ".join(failed) if failed else ""))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
