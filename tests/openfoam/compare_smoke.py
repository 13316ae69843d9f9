#!/usr/bin/python3
"""CI: the comparison end to end on a smoke run — run_capillary.py (which today reports
that this solver cannot run the case yet, exit status 3) then compare.py, which must
write the report with the capillary side shown as missing or present, not crash.

  tests/openfoam/compare_smoke.py CASE --work DIR      (DIR holds the case's smoke run)
"""
import argparse
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]
PY = "/usr/bin/python3"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("case")
    ap.add_argument("--work", required=True)
    args = ap.parse_args()
    cap = subprocess.run([PY, str(ROOT / "scripts/foam/run_capillary.py"), args.case, "--work", args.work],
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    print(cap.stdout.strip())
    if cap.returncode not in (0, 3):
        print(f"FAIL: run_capillary.py exited {cap.returncode}", file=sys.stderr)
        return 1
    report = pathlib.Path(args.work) / "report-smoke"
    cmp = subprocess.run([PY, str(ROOT / "scripts/foam/compare.py"), args.case, "--work", args.work,
                          "--report", str(report)], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    print(cmp.stdout.strip())
    if cmp.returncode != 0:
        print(f"FAIL: compare.py exited {cmp.returncode}", file=sys.stderr)
        return 1
    text = (report / "README.md").read_text()
    ok = f"## {args.case}" in text and "| metric |" in text and list(report.glob("*.png"))
    if cap.returncode == 3 and "capillary side missing: this solver cannot run case" not in text:
        ok = False
    if not ok:
        print("FAIL: the report lacks the case's table, its plots or the missing-side note", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
