#!/usr/bin/python3
"""CI: the comparison end to end on a smoke run — run_capillary.py (a short run of this
solver, one frame: --set time.end=<one frame>; or, for a case it cannot run yet, the
report of that, exit status 3) then compare.py, which must write the report with the
capillary side shown as missing or present, not crash.

  tests/openfoam/compare_smoke.py CASE --work DIR      (DIR holds the case's smoke run)
  tests/openfoam/compare_smoke.py sessile-drop --work DIR --fake-capillary

--fake-capillary stands in for the solver (drop cases): it writes what capillary-run
writes — frame.NNNN.vdb with a `surface` level set (analytic caps relaxing from 90 deg to
the variant's angle), run.json with totals.wall_seconds — and checks that the capillary
column of the report is filled from them by the same metric code.
"""
import argparse
import json
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]
PY = "/usr/bin/python3"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("case")
    ap.add_argument("--work", required=True)
    ap.add_argument("--fake-capillary", action="store_true")
    args = ap.parse_args()
    if args.fake_capillary:
        fake_capillary(args.case, args.work)
        cap = subprocess.CompletedProcess([], 0)
    else:
        import yaml
        scene = yaml.safe_load((ROOT / "cases" / args.case / "scene.yaml").read_text())
        frame = 1.0 / float((scene.get("time") or {}).get("fps", 24))
        cap = subprocess.run([PY, str(ROOT / "scripts/foam/run_capillary.py"), args.case, "--work", args.work,
                              "--set", f"time.end={frame:.9g}"],
                             stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        print(cap.stdout.strip())
        if cap.returncode not in (0, 3):
            print(f"FAIL: run_capillary.py exited {cap.returncode}", file=sys.stderr)
            return 1
    # one report directory per case: the smoke tests of two cases may run at once
    report = pathlib.Path(args.work) / f"report-smoke-{args.case}"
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
    if args.fake_capillary and "capillary side missing" in text:
        ok = False
    if not ok:
        print("FAIL: the report lacks the case's table, its plots or the missing-side note", file=sys.stderr)
        return 1
    return check_reservoir_level(args.case, args.work) if cap.returncode == 0 else 0


def check_reservoir_level(name, work):
    """A case with a reservoir probe (capillary-rise): the level is read from this solver's
    pressure, so the last frame must carry it and it must be hydrostatic in the probe —
    its vertical gradient within 10 % of -rho g (0.01 s in, the column still rising)."""
    sys.path.insert(0, str(ROOT / "scripts" / "foam"))
    import numpy as np
    from capfoam import readers
    from capfoam.cases import Case
    from capfoam.metrics import reservoir_probe_cells
    case = Case(name)
    geom = {**case.geometry, **case.geometry.get("capillary", {})}
    if "reservoir_probe" not in geom:
        return 0
    out = case.work_dir(work) / "capillary"
    last = readers.capillary_frames(out)[-1][1]
    snap = readers.read_vdb(last, 0.0)
    if snap.pressure is None:
        print(f"FAIL: {last} has no pressure grid", file=sys.stderr)
        return 1
    sel = reservoir_probe_cells(snap, geom)
    if sel.sum() < 2:
        print(f"FAIL: {last} has {sel.sum()} liquid cells in the reservoir probe", file=sys.stderr)
        return 1
    slope = np.polyfit(snap.centres[sel, 1], snap.pressure[sel], 1)[0]
    rho_g = case.physics["rho"] * case.physics["g"]
    level = json.loads((out / "metrics.json").read_text())["series"][-1].get("reservoir_level")
    print(f"reservoir probe: dp/dy = {slope:.1f} Pa/m (-rho g = {-rho_g:.0f}); level {level * 1e3:.3f} mm")
    if not abs(slope / -rho_g - 1) < 0.1:
        print("FAIL: the reservoir's pressure is not hydrostatic", file=sys.stderr)
        return 1
    return 0


def fake_capillary(name, work):
    sys.path.insert(0, str(ROOT / "scripts" / "foam"))
    from capfoam.cases import Case
    from capfoam.caprun import scene_fps
    from capfoam import synthetic
    case = Case(name)
    out = case.work_dir(work) / "capillary"
    out.mkdir(parents=True, exist_ok=True)
    for old in out.glob("frame.*.vdb"):
        old.unlink()
    theta = case.physics["theta"]
    for n in range(6):                       # 90 deg relaxing to theta
        angle = theta + (90 - theta) * 0.5 ** n
        synthetic.write_vdb_cap(out / f"frame.{n:04d}.vdb", angle, 1e-3, dx=1e-4)
    (out / "run.json").write_text(json.dumps({"totals": {"wall_seconds": 1.5}}))
    (out / "status.json").write_text(json.dumps({"status": "ok", "fps": scene_fps(case.dir / "scene.yaml"),
                                                 "wall_seconds": 1.5}))
    if (out / "metrics.json").exists():
        (out / "metrics.json").unlink()


if __name__ == "__main__":
    sys.exit(main())
