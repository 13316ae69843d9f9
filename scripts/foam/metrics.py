#!/usr/bin/python3
"""Compute a case's metrics from a finished run (either solver) into metrics.json.

  scripts/foam/metrics.py sessile-drop --variant theta30                # both sides found in WORK
  scripts/foam/metrics.py static-drop --side openfoam --dir /tmp/w/static-drop/openfoam

Prints the summary (final values beside the analytic answers).
"""
import argparse
import json
import pathlib
import sys

sys.path.insert(0, __file__.rsplit("/", 1)[0])
from capfoam.cases import Case, default_work_root  # noqa: E402
from capfoam import series as S  # noqa: E402


def capillary_fps(cap_dir):
    run = pathlib.Path(cap_dir) / "run.json"
    if run.is_file():
        doc = json.loads(run.read_text())
        for path in (("scene", "time", "fps"), ("resolved_scene", "time", "fps")):
            node = doc
            for k in path:
                node = node.get(k) if isinstance(node, dict) else None
            if isinstance(node, (int, float)):
                return float(node)
    return None


def compute(case, side, folder, fps=None):
    folder = pathlib.Path(folder)
    rec = folder / "run.json"
    wall = cpu = None
    if rec.is_file():
        doc = json.loads(rec.read_text())
        wall = doc.get("wall_seconds") or doc.get("totals", {}).get("wall_seconds")
        cpu = doc.get("interfoam_cpu_seconds") or doc.get("totals", {}).get("cpu_seconds")
    if side == "openfoam":
        series = S.openfoam_series(case, folder)
    else:
        series = S.capillary_series(case, folder, fps or capillary_fps(folder) or case.spec.get("capillary_fps", 24))
    return S.write_metrics(case, series, folder / "metrics.json", wall_seconds=wall, side=side,
                           cpu_seconds=cpu)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("case")
    ap.add_argument("--variant")
    ap.add_argument("--side", choices=["openfoam", "capillary", "both"], default="both")
    ap.add_argument("--dir", help="the run folder (default WORK/<case>-<variant>/<side>)")
    ap.add_argument("--work", default=str(default_work_root()))
    ap.add_argument("--fps", type=float, help="capillary frames per second (default from run.json/scene)")
    args = ap.parse_args()
    case = Case(args.case, args.variant)
    sides = ["openfoam", "capillary"] if args.side == "both" else [args.side]
    for side in sides:
        folder = pathlib.Path(args.dir) if args.dir else case.work_dir(args.work) / side
        if not folder.is_dir():
            print(f"metrics: {case.label}: no {side} run in {folder}")
            continue
        out = compute(case, side, folder, args.fps)
        doc = json.loads(out.read_text())
        print(f"metrics: {case.label} [{side}] -> {out}")
        print(json.dumps({"analytic": doc["analytic"], "summary": doc["summary"]}, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
