"""Verification cases: a claim, its reference answer and tolerance, as data.

A case's case.json (cases.py) carries a "verify" block:

  "verify": {
    "claim": "one sentence: what the solver gets right",
    "reference": "the analytic or reference answer, as math",
    "scene": "scene.yaml",                                  the case's scene (default)
    "physics": {...}, "geometry": {...},                    merged over the case's (a scene
                                                            of its own needs its own)
    "resolution": {"label": "R0/dx", "length": 0.001},     dx = length / cells
    "set": {"fluid.viscosity": 0.02},                       scene keys of every run
    "modes": {"quick": {"cells": [8], "variants": ["theta60"], "set": {"time.end": 0.02}},
              "full":  {"cells": [8, 16], "variants": ["theta30", "theta60"],
                        "sweep": [{}, {"solver.capillary_cfl": 0.5}]}},
    "checks": [{"label": "contact angle", "metric": "summary.mean_last_quarter.theta_cap",
                "reference": "analytic.theta_cap", "abs_tol": 3, "unit": "deg"},
               {"label": "particles lost", "metric": "stats.particles_lost", "max": 0.01,
                "unit": "%"}]
  }

A variant of the case (case.json "variants") may carry "verify": {"checks": {label:
{...}}} to change a check's tolerance for that variant ("skip": true leaves it out); a
check's "by_cells": {"8": {"rel_tol": 0.1}} changes it at one resolution (a coarse grid's
looser bound, stated beside the claim's), and "report_only": true there shows the number in
the convergence table without deciding the run's pass (a resolution coarser than the
claim is made for). A case without a mode's entry
is not run in that mode. A run is one (variant, cells, sweep point). Its scene is cases/<name>/scene.yaml with,
in order, the variant's "capillary" keys, the block's "set", the mode's "set", the sweep
point's keys and domain.dx = length / cells; its frames go to a clean work folder. It
is measured by one code for every case: metrics.py on the frames (series.py's summary,
`summary.*`; a "pour" case's summary is retention.py's, the poured water still on its
collider), run_stats.py on stats.csv and run.json (`stats.*`) and the few derived
numbers below (`derived.*`). A check's reference is a number, "analytic.<key>"
(analytic.expected of the case's physics), "physics.<key>", or "variant:<name>": the same
metric measured by that variant's run at the same resolution, mode and sweep point (a
comparison of two runs, e.g. a moving plate against one at rest), or "openfoam:<metric>":
interFoam's value of the metric for the same variant, stored beside the case in
openfoam-reference.json by `scripts/verify.py --foam` (shown, not judged, while there is
none); it passes when

  |measured − reference| ≤ abs_tol,  |measured − reference| ≤ rel_tol·|reference|,
  measured − reference ≥ min_difference,
  measured ≤ max,  measured ≥ min      (whichever the check states; all of them).

min_difference states an order, not an accuracy: with "reference": "variant:a" and
"min_difference": 0 the run passes when its value is at least variant a's (a positive
value asks for that margin), e.g. one variant's retained water exceeding another's.

A sweep point is either scene keys or {"factor": "σ", "value": "10×", "set": {...},
"cells": N} (a labelled point of a one-factor-at-a-time map; "cells" changes the
resolution; "report_only": true shows the point's numbers without judging them, for a
setting the claim is not made at). Derived numbers: kinetic_energy_over_available of an "impact" case (its
largest kinetic energy over the most it can be given, available_energy), max_centroid_lag and mean_centroid_lag, over the second half, of a drop
carried by a plate translating at physics "plate_speed" from "plate_start" (x_c − x0 −
U t); u_star = |u|max,final √(ρ·2R0/σ) (a static drop's spurious-current
capillary number), laplace_relative_error (mean of the second half against 2σ/R0).

A case of kind "sdf" runs no flow: its block's "sdf" ({"mesh": path from the repository,
"scale", "offset", "band", "offset_voxels"}) is handed to capillary-sdf at dx = length /
cells (execute_sdf), and sdf_metrics.py measures the collider grid it writes against the
mesh (`sdf.*`; `stats.finite`, `stats.wall_seconds`).
"""
import datetime
import json
import math
import os
import pathlib
import platform
import subprocess
import time

import numpy as np

from . import analytic, channel, retention, run_stats, series
from .caprun import DEFAULT_BINARY, run_capillary, run_measured
from .cases import ROOT, Case, _merge, case_names

RESULTS = ROOT / "results"
UNITS = {"deg": (1.0, "°"), "mm": (1e3, "mm"), "um": (1e6, "µm"), "Pa": (1.0, "Pa"),
         "ms": (1e3, "ms"), "%": (100.0, "%"), "": (1.0, ""), "1/s": (1.0, "1/s"), "J": (1.0, "J")}


def verify_case_names():
    return [n for n in case_names() if "verify" in Case(n).spec]


class Run:
    """One planned run of a case."""

    def __init__(self, name, variant, cells, sweep, mode):
        self.case = Case(name, variant)
        self.spec = self.case.spec["verify"]
        point = sweep if "set" in sweep else {"set": sweep}   # a labelled point or bare keys
        self.factor, self.value = point.get("factor"), point.get("value")
        cells = point.get("cells", cells)
        self.variant, self.cells, self.sweep, self.mode = variant, cells, dict(point["set"]), mode
        res = self.spec["resolution"]
        self.dx = res["length"] / cells
        self.case.physics.update(self.spec.get("physics", {}))
        self.case.geometry = _merge(self.case.geometry, self.spec.get("geometry", {}))
        self.scene = self.case.dir / self.spec.get("scene", "scene.yaml")
        over = (self.case.spec.get("variants", {}).get(variant, {}).get("verify", {})).get("checks", {})
        self.checks = []
        for c in self.spec["checks"]:
            c = {**c, **over.get(c["label"], {})}
            c.update(c.pop("by_cells", {}).get(f"{cells:g}", {}))
            if point.get("report_only"):     # a study point: measured and shown, not judged
                c["report_only"] = True
            if not c.get("skip"):
                self.checks.append(c)
        self.sets = {**self.case.capillary_sets, **self.spec.get("set", {}),
                     **self.spec["modes"][mode].get("set", {}), **self.sweep, "domain.dx": self.dx}

    @property
    def key(self):
        parts = [self.variant or "default", f"c{self.cells:g}", self.mode]
        if self.factor:
            parts.append(f"{self.factor}={self.value}")
        else:
            parts += [f"{k}={v}" for k, v in sorted(self.sweep.items())]
        return "/".join(parts)

    @property
    def folder(self):
        return "".join(c if c.isalnum() or c in "._-" else "_" for c in self.key.replace("/", "__"))


def plan(name, mode, cells=None, variants=None):
    spec = Case(name).spec["verify"]
    if mode not in spec["modes"]:
        return []
    m = spec["modes"][mode]
    vs = variants or m.get("variants") or [Case(name).variant]
    return [Run(name, v, c, sw, mode) for v in vs for c in (cells or m["cells"]) for sw in m.get("sweep", [{}])]


def _get(doc, path):
    for part in path.split("."):
        if not isinstance(doc, dict) or part not in doc:
            return None
        doc = doc[part]
    return doc


def reference_value(case, ref, metric=None, peers=None):
    if isinstance(ref, (int, float)):
        return float(ref)
    if ref.startswith("openfoam:"):               # interFoam's stored side of the same case
        stored = openfoam_reference(case.name).get(case.variant or "default")
        value = _get(stored, ref.split(":", 1)[1])
        if value is None:
            raise KeyError(f"no interFoam reference for {case.label} in cases/{case.name}/openfoam-reference.json "
                           f"(scripts/verify.py --foam {case.name} runs it)")
        return float(value)
    if ref.startswith("variant:"):                # the same metric of another variant's run
        other = ref.split(":", 1)[1]
        value = _get((peers or {}).get(other), metric)
        if value is None:
            raise KeyError(f"case {case.name}: check on {metric} needs the variant '{other}' run "
                           f"at the same resolution first (scripts/verify.py runs it when listed before)")
        return float(value)
    source, _, key = ref.partition(".")
    table = {"analytic": analytic.expected(case), "physics": case.physics}.get(source)
    if table is None or key not in table:
        raise KeyError(f"case {case.name}: reference '{ref}' is not known (analytic: "
                       f"{', '.join(analytic.expected(case))}; physics: {', '.join(case.physics)})")
    return float(table[key])


def evaluate(check, case, measured, peers=None):
    value = _get(measured, check["metric"])
    out = {k: check[k] for k in ("label", "metric", "unit", "advice") if k in check}
    out["measured"] = None if value is None or not math.isfinite(float(value)) else float(value)
    ref = None
    if "reference" in check:
        try:
            ref = reference_value(case, check["reference"], check.get("reference_metric", check["metric"]), peers)
        except KeyError as e:
            # a missing interFoam run is shown, not judged; a missing peer run fails
            out.update(reference=None, note=str(e).strip("'\""), **{"pass": False})
            if check["reference"].startswith("openfoam:"):
                out["report_only"] = True
            return out
    out["reference"] = ref
    ok = out["measured"] is not None
    if ok and ref is not None:
        err = out["measured"] - ref
        out["error"] = err
        out["relative_error"] = err / ref if ref else None
        if "abs_tol" in check:
            out["abs_tol"] = check["abs_tol"]
            ok &= abs(err) <= check["abs_tol"]
        if "rel_tol" in check:
            out["rel_tol"] = check["rel_tol"]
            ok &= abs(err) <= check["rel_tol"] * abs(ref)
        if "min_difference" in check:
            out["min_difference"] = check["min_difference"]
            ok &= err >= check["min_difference"]
    if "min_difference" in check and ref is None:      # an order needs its reference
        ok = False
    for bound in ("max", "min"):
        if bound in check:
            out[bound] = check[bound]
            if ok:
                ok &= out["measured"] <= check[bound] if bound == "max" else out["measured"] >= check[bound]
    out["pass"] = bool(ok)
    if check.get("report_only"):
        out["report_only"] = True
    return out


def derived(case, rows, summary, stats, out_dir):
    ph, out = case.physics, {}
    if case.kind == "impact":
        out["kinetic_energy_over_available"] = stats["kinetic_energy_max"] / available_energy(case, out_dir)
    if "plate_speed" in ph and rows:             # a drop carried by a translating plate
        t = np.array([r["time"] for r in rows])
        lag = np.array([r["centroid"][0] for r in rows]) - (ph["plate_start"] + ph["plate_speed"] * t)
        late = t >= 0.5 * t[-1]
        out["max_centroid_lag"] = float(np.max(np.abs(lag[late])))
        out["mean_centroid_lag"] = float(np.mean(lag[late]))
    if case.kind == "sphere" and "R0" in ph:
        out["u_star"] = stats["max_speed_final"] * math.sqrt(ph["rho"] * 2 * ph["R0"] / ph["sigma"])
        lp = summary.get("laplace_pressure_mean_2nd_half")
        if lp is not None:
            exact = analytic.laplace_pressure(ph["sigma"], ph["R0"])
            out["laplace_relative_error"] = lp / exact - 1
    return out


def available_energy(case, out_dir):
    """The most energy a drop thrown onto a sliding plate can be given, from the run's own
    scene (run.json): its kinetic energy at the start, its weight's work falling to the
    plate, the surface energy of its free surface and of the plate area it can wet, and
    the kinetic energy of moving with the plate:
        E = KE(0) + m g h + sigma (4 pi R^2 + A_plate) + m U^2 / 2,
    m = rho V_liquid(0), h the drop centre's height (physics "drop_height"), R its radius
    ("R0"), A_plate the domain's floor, U the plate's keyframe translation over its time."""
    import yaml
    scene = yaml.safe_load(json.loads((pathlib.Path(out_dir) / "run.json").read_text())["scene"])
    s0 = run_stats.read_stats(out_dir)
    fluid, dom = scene["fluid"], scene["domain"]
    m = fluid.get("density", 1000) * s0["liquid_volume"][0]
    g = abs(scene.get("gravity", [0, -9.81, 0])[1])
    sigma = fluid.get("surface_tension", 0) or 0
    plate = (dom["max"][0] - dom["min"][0]) * (dom["max"][2] - dom["min"][2])
    keys = scene["colliders"][0]["mesh"].get("keyframes", [])
    U = abs(keys[-1].get("translation", [0, 0, 0])[0] / keys[-1]["time"]) if len(keys) > 1 else 0.0
    R = case.physics["R0"]
    return float(s0["kinetic_energy"][0] + m * g * case.physics["drop_height"]
                 + sigma * (4 * math.pi * R * R + plate) + 0.5 * m * U * U)


def machine():
    cpu = ""
    try:
        cpu = next((ln.split(":", 1)[1].strip() for ln in open("/proc/cpuinfo") if ln.startswith("model name")), "")
    except OSError:
        pass
    return {"host": platform.node(), "cpu": cpu, "cores": os.cpu_count(), "system": platform.platform()}


def commit():
    try:
        rev = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "HEAD"], capture_output=True, text=True).stdout.strip()
        dirty = subprocess.run(["git", "-C", str(ROOT), "status", "--porcelain", "--untracked-files=no"],
                               capture_output=True, text=True).stdout.strip()
        return rev + ("+dirty" if dirty else "")
    except OSError:
        return "unknown"


def execute(run, work_root, binary=None, keep=False, peers=None, extra_args=()):
    """Runs and measures one Run; returns its result record. peers: {variant: measured}
    of the runs at the same resolution, mode and sweep point, for "variant:" references;
    extra_args: more capillary-run arguments (--threads N, PETSc options)."""
    out = pathlib.Path(work_root) / run.case.name / run.folder
    if run.case.kind == "sdf":            # a collider's distance field, not a flow
        return execute_sdf(run, out, binary, keep)
    sets = [f"{k}={v}" for k, v in run.sets.items()]
    status = run_capillary(run.case, work_root, binary, extra_sets=sets, quiet=True, out=out, scene=run.scene,
                           extra_args=extra_args)
    rec = {"key": run.key, "mode": run.mode, "variant": run.variant, "cells": run.cells,
           "factor": run.factor, "value": run.value,
           "resolution": run.spec["resolution"]["label"], "dx": run.dx, "sweep": run.sweep,
           "set": run.sets, "command": status.get("command"), "status": status["status"],
           "peak_rss_bytes": status.get("peak_rss_bytes"), "commit": commit(), "machine": machine(),
           "finished": datetime.datetime.now().isoformat(timespec="seconds")}
    if status["status"] != "ok":
        rec.update(error=status.get("reason"), passed=False, checks=[])
        return rec
    run.case.geometry.setdefault("capillary", {})["dx"] = run.dx
    stats = run_stats.stats_metrics(out)
    fps = _fps(out)
    summary, rows = {}, []
    if run.case.kind in ("drop", "rise", "sphere", "slot", "puddle"):   # frame metrics
        rows = series.capillary_series(run.case, out, fps)
        summary = series.summarise(run.case, rows)
        summary.pop("final", None)
    if run.case.kind == "pour":            # the poured water on colliders.0 (retention.py)
        sdf = pathlib.Path(binary or DEFAULT_BINARY).parent / "capillary-sdf"
        summary = retention.summary(out, run.case.geometry, sdf)
    if run.case.kind == "channel":         # the velocity profile across a channel (channel.py)
        summary = channel.poiseuille_summary(run.case, out)
    measured = {"summary": summary, "stats": stats, "derived": derived(run.case, rows, summary, stats, out)}
    checks = [evaluate(c, run.case, measured, peers) for c in run.checks]
    rec.update(measured=measured, checks=checks, passed=all(c["pass"] or c.get("report_only") for c in checks) and stats["finite"],
               wall_seconds=stats.get("wall_seconds"), substeps=stats["substeps"],
               particles=stats["particles_final"], threads=stats.get("threads"))
    if not keep:
        for frame in out.glob("frame.*.vdb"):
            frame.unlink()
    return rec


def execute_sdf(run, out, binary=None, keep=False):
    """A case of kind "sdf": capillary-sdf (beside the capillary-run `binary`, by default
    build/drivers/) builds the mesh collider's band from the block's "sdf" inputs — "mesh"
    (relative to the repository), "scale", "offset", "band" — at the run's dx into the
    run's folder; sdf_metrics measures it against the mesh (`sdf.*`, and `stats.finite`).
    wall_seconds is the driver's (reading the mesh, the AABB tree, the band, writing)."""
    import shutil
    from . import sdf_metrics
    from .cases import check_outside_cases
    sdf = run.spec["sdf"]
    exe = (pathlib.Path(binary).parent if binary else ROOT / "build" / "drivers") / "capillary-sdf"
    mesh = ROOT / sdf["mesh"]
    offset = sdf.get("offset", [0, 0, 0])
    check_outside_cases(out)
    if out.exists():
        shutil.rmtree(out)
    out.mkdir(parents=True)
    vdb = out / "collider.vdb"
    cmd = [str(exe), str(mesh), "--scale", f"{sdf.get('scale', 1):.12g}", "--dx", f"{run.dx:.12g}",
           "--band", f"{sdf.get('band', 3):g}", "--offset", ",".join(f"{v:.12g}" for v in offset),
           "--out", str(vdb)]
    rec = {"key": run.key, "mode": run.mode, "variant": run.variant, "cells": run.cells,
           "factor": run.factor, "value": run.value,
           "resolution": run.spec["resolution"]["label"], "dx": run.dx, "sweep": run.sweep,
           "set": {**sdf, "dx": run.dx}, "command": cmd, "commit": commit(), "machine": machine(),
           "finished": datetime.datetime.now().isoformat(timespec="seconds")}
    missing = next((f"{p} is missing" + (" (scripts/setup.sh extracts the meshes)" if p == mesh else " (not built)")
                    for p in (exe, mesh) if not p.is_file()), None)
    if missing:
        rec.update(status="unavailable", error=missing, passed=False, checks=[])
        return rec
    t0 = time.monotonic()
    proc, rss = run_measured(cmd)
    wall = round(time.monotonic() - t0, 2)
    rec["peak_rss_bytes"] = rss
    (out / "capillary-sdf.log").write_text(proc.stdout + proc.stderr)
    if proc.returncode != 0:
        rec.update(status="failed", error=(proc.stderr or proc.stdout).strip()[-2000:], passed=False, checks=[],
                   wall_seconds=wall)
        return rec
    t0 = time.monotonic()
    m = sdf_metrics.measure(vdb, mesh, sdf.get("scale", 1), offset, offset_voxels=sdf.get("offset_voxels", 1.0))
    measured = {"sdf": m, "stats": {"finite": m["finite"], "wall_seconds": wall,
                                    "measure_seconds": round(time.monotonic() - t0, 2)}}
    checks = [evaluate(c, run.case, measured) for c in run.checks]
    rec.update(status="ok", measured=measured, checks=checks,
               passed=all(c["pass"] or c.get("report_only") for c in checks) and m["finite"],
               wall_seconds=wall, threads=len(os.sched_getaffinity(0)))   # TBB's default: every core it may use
    if not keep:
        vdb.unlink()
    return rec


def _fps(out):
    import yaml
    doc = json.loads((pathlib.Path(out) / "run.json").read_text())
    scene = yaml.safe_load(doc["scene"]) if isinstance(doc.get("scene"), str) else doc.get("scene") or {}
    return float((scene.get("time") or {}).get("fps", 24))


def openfoam_reference(name):
    """cases/<name>/openfoam-reference.json: {variant: interFoam's summary} (run_foam)."""
    path = ROOT / "cases" / name / "openfoam-reference.json"
    return json.loads(path.read_text()) if path.is_file() else {}


def run_foam(name, variants, work_root, np=1):
    """Runs interFoam on the case's variants (foamrun.py, hours each at full length),
    measures them with the same metrics as capillary's frames, and stores the summaries
    in cases/<name>/openfoam-reference.json, the case's stored reference data."""
    from .foamrun import run_openfoam
    path = ROOT / "cases" / name / "openfoam-reference.json"
    doc = openfoam_reference(name)
    for v in variants:
        case = Case(name, v)
        dest, record = run_openfoam(case, work_root, np=np)
        rows = series.openfoam_series(case, dest)
        summary = series.summarise(case, rows)
        summary.pop("final", None)
        doc[v or "default"] = {"summary": summary, "wall_seconds": record.get("wall_seconds"),
                               "cpu_seconds": record.get("interfoam_cpu_seconds"), "np": np,
                               "peak_rss_bytes": status.get("peak_rss_bytes"), "commit": commit(), "machine": machine(),
                               "finished": datetime.datetime.now().isoformat(timespec="seconds")}
        tmp = path.with_suffix(".json.tmp")
        tmp.write_text(dumps(doc) + "\n")
        tmp.replace(path)
    return path


def peers_of(run, results_dir=RESULTS):
    """{variant: measured} of the stored runs at run's resolution, mode and sweep point."""
    return {r["variant"]: r.get("measured") for r in load_results(run.case.name, results_dir)["runs"]
            if r["cells"] == run.cells and r["mode"] == run.mode and r.get("sweep", {}) == run.sweep}


def recheck(name, results_dir=RESULTS):
    """Re-evaluates the stored runs' checks against the case's current case.json (its
    tolerances and references), from the measurements already in results/<name>.json."""
    doc = load_results(name, results_dir)
    records = []
    for r in doc.get("runs", []):
        if r.get("status") != "ok":
            continue
        point = {"factor": r.get("factor"), "value": r.get("value"), "set": r.get("sweep", {}), "cells": r["cells"]}
        run = Run(name, r["variant"], r["cells"], point, r["mode"])
        peers = {q["variant"]: q.get("measured") for q in doc["runs"]
                 if q["cells"] == r["cells"] and q["mode"] == r["mode"] and q.get("sweep", {}) == r.get("sweep", {})}
        r["checks"] = [evaluate(c, run.case, r["measured"], peers) for c in run.checks]
        r["passed"] = all(c["pass"] or c.get("report_only") for c in r["checks"]) and r["measured"]["stats"]["finite"]
        records.append(r)
    return store(name, records, results_dir) if records else None


def results_path(name, results_dir=RESULTS):
    return pathlib.Path(results_dir) / f"{name}.json"


def load_results(name, results_dir=RESULTS):
    path = results_path(name, results_dir)
    return json.loads(path.read_text()) if path.is_file() else {"case": name, "runs": []}


def store(name, records, results_dir=RESULTS):
    """Merges records into results/<name>.json, replacing runs with the same key."""
    doc = load_results(name, results_dir)
    case = Case(name)
    spec = case.spec["verify"]
    doc.update(case=name, claim=spec["claim"], reference=spec["reference"], about=case.spec.get("about", ""))
    keep = {r["key"]: r for r in doc.get("runs", [])}
    for r in records:
        keep[r["key"]] = r
    doc["runs"] = sorted(keep.values(), key=lambda r: (r["mode"], r["variant"] or "", r["cells"], r["key"]))
    path = results_path(name, results_dir)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(".json.tmp")
    tmp.write_text(dumps(doc) + "\n")
    tmp.replace(path)
    return path


def dumps(obj, indent=0, width=100):
    """JSON with small lists and objects on one line, so that a run reads as a record."""
    pad = "  " * indent
    one = json.dumps(obj, ensure_ascii=False, default=float)
    if len(one) + len(pad) <= width or not isinstance(obj, (dict, list)) or not obj:
        return one
    if isinstance(obj, list):
        return "[\n" + ",\n".join(pad + "  " + dumps(v, indent + 1, width) for v in obj) + "\n" + pad + "]"
    return "{\n" + ",\n".join(f"{pad}  {json.dumps(k, ensure_ascii=False)}: {dumps(v, indent + 1, width)}"
                              for k, v in obj.items()) + "\n" + pad + "}"
