#!/usr/bin/python3
"""Compare OpenFOAM interFoam and capillary on the cases: a Markdown table and PNG plots.

  scripts/foam/compare.py --all                           # every case and variant found in WORK
  scripts/foam/compare.py sessile-drop --all-variants --report /tmp/report
  scripts/foam/compare.py static-drop --run               # run both sides first (full runs)

Reads WORK/<case>-<variant>/{openfoam,capillary}/metrics.json (computing it from the run
folder when missing) and writes REPORT/README.md (default WORK/report) with a table per
case — analytic answer, each solver's value and difference, each solver's wall time —
and plots of every metric against time and of the last shapes.  A side that has not run,
or that cannot run the case yet (capillary/status.json says why), shows as missing.
"""
import argparse
import json
import pathlib
import sys

sys.path.insert(0, __file__.rsplit("/", 1)[0])
from capfoam.cases import Case, default_work_root, foam_case_names  # noqa: E402


def load_side(case, work, side):
    """-> (metrics doc or None, why it is missing)."""
    folder = case.work_dir(work) / side
    path = folder / "metrics.json"
    if side == "capillary":
        status = folder / "status.json"
        if status.is_file():
            st = json.loads(status.read_text())
            if st.get("status") != "ok":
                return None, f"this solver cannot run case {case.label} yet: {st.get('reason')}"
    if not folder.is_dir():
        how = "run_openfoam.py" if side == "openfoam" else "run_capillary.py"
        return None, f"not run (scripts/foam/{how} {case.name}" + (f" --variant {case.variant})" if case.variant else ")")
    if side == "openfoam":
        rec = folder / "run.json"
        if not rec.is_file():
            return None, "run incomplete or still running (no run.json)"
        if json.loads(rec.read_text()).get("status") != "ok":
            return None, f"the OpenFOAM run failed (see {folder}/log.*)"
    if not path.is_file():
        sys.path.insert(0, str(pathlib.Path(__file__).parent))
        import metrics as metrics_cmd
        try:
            metrics_cmd.compute(case, side, folder)
        except Exception as err:  # noqa: BLE001 — a broken run folder is reported, not fatal
            return None, f"metrics failed: {err}"
    doc = json.loads(path.read_text())
    if not doc.get("series"):
        return None, "no output times"
    return doc, None


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("case", nargs="?")
    ap.add_argument("--variant")
    ap.add_argument("--all-variants", action="store_true")
    ap.add_argument("--all", action="store_true", help="every case and variant")
    ap.add_argument("--work", default=str(default_work_root()))
    ap.add_argument("--report", help="report folder (default WORK/report)")
    ap.add_argument("--run", action="store_true", help="run both sides first")
    ap.add_argument("--reference", action="store_true",
                    help="print the OpenFOAM reference tables (Markdown) instead of writing the report")
    args = ap.parse_args()
    if args.all:
        runs = [(n, v) for n in foam_case_names() for v in (Case(n).variants() or [None])]
    elif args.case:
        vs = Case(args.case).variants() if args.all_variants else [args.variant]
        runs = [(args.case, v) for v in (vs or [None])]
    else:
        ap.error("name a case or --all")
    entries = []
    for name, variant in runs:
        case = Case(name, variant)
        if args.run:
            from capfoam.foamrun import run_openfoam
            from capfoam.caprun import run_capillary
            run_openfoam(case, args.work)
            run_capillary(case, args.work)
        foam, why_foam = load_side(case, args.work, "openfoam")
        cap, why_cap = load_side(case, args.work, "capillary")
        if foam is None and cap is None and args.all and why_foam.startswith("not run"):
            continue                                     # --all: only what has been run
        entries.append({"case": case, "openfoam": foam, "openfoam_status": why_foam,
                        "capillary": cap, "capillary_status": why_cap})
    if args.reference:
        from capfoam.report import reference_table
        for e in entries:
            if e["openfoam"]:
                print(f"### {e['case'].label}\n\n{reference_table(e)}\n")
        return 0
    from capfoam.report import write_report
    notes = ["Values are the last written time unless the row says otherwise; "
             "brackets give the difference from the analytic answer (degrees for angles, else per cent).  "
             "Cases are described in cases/<name>/README.md."]
    path = write_report(entries, pathlib.Path(args.report or pathlib.Path(args.work) / "report"), notes)
    print(f"compare: {len(entries)} case(s) -> {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
