#!/usr/bin/python3
"""Surface-tension study: static drop, time step, oscillating drop, curvature smoothing.

Every drop is one octant (tests/physics/drop_util.h): centred on the domain's lower
corner, domain [0, L]^3, zero gravity; the free-slip walls mirror the fluid SDF, so the
octant is the whole drop at 1/8 of the cost (stats.csv volume x 8 is the drop's).
Water, R = 2 mm, sigma = 0.072 N/m, rho = 1000 kg/m^3; dt_cap = sqrt(rho dx^3/(2 pi sigma)),
a substep is c dt_cap (solver.capillary_cfl = c; the study runs at C_STUDY = 0.5, the
default until 2026-12-17, which is 1 since).

  static   R/dx = 8, 12.8, 16, 24; 200 substeps at C_STUDY (100 dt_cap). Laplace jump =
           mean pressure over fluid cells within R/2 of the origin, averaged over the second
           half of the frames, vs 2 sigma/R = 72 Pa; U* = max_speed sqrt(rho D/sigma), D = 2R.
  long     R/dx = 16, 24 (--long-res) for the simulated time of R/dx = 8's 200 substeps
           (18.4-18.6 ms; 560 and 1040 substeps in whole frames): equal time, not equal steps.
  dt       R/dx = 8, capillary_cfl = 0.25, 0.5, 0.7, 1, 2, 4, each for the simulated time of
           2000 substeps at c = 0.5 (1000 dt_cap = 186 ms; the CFL limit may cut steps).
  smooth   R/dx = 8, fluid.curvature.smoothing_iterations = 1, otherwise the dt c = 0.5 run.
  osc      R/dx = 8, 16, 24: union of spheres radius 0.95258 R at y = +-0.1 R (the mirror
           makes the second), L = 1.6 R, 1.5 Rayleigh periods at C_STUDY; period from
           the zero crossings of (polar - equatorial extent) - mean, vs
           T = 2 pi sqrt(rho R^3/(8 sigma)).

Frames are written every k substeps (frame length k c dt_cap (1 - 1e-9), so frames never
shorten a step). Results: results/surface_tension_study.json, and PNG plots in docs/figures;
the JSON records the commit and whether lib/ or drivers/ had uncommitted changes.

Usage:
  /usr/bin/python3 scripts/surface_tension_study.py                 # everything (~20 min wall and CPU)
  /usr/bin/python3 scripts/surface_tension_study.py --only static,osc --work /tmp/st
  /usr/bin/python3 scripts/surface_tension_study.py --reuse         # re-analyse finished runs
  /usr/bin/python3 scripts/surface_tension_study.py --static-res 8 12.8 16 --osc-res 8 16
"""
import argparse
import csv
import hashlib
import json
import math
import subprocess
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
DRIVER = ROOT / "build/drivers/capillary-run"
RHO, SIGMA, R = 1000.0, 0.072, 0.002
LAPLACE = 2 * SIGMA / R                                        # 72 Pa
RAYLEIGH = 2 * math.pi * math.sqrt(RHO * R ** 3 / (8 * SIGMA))  # 23.42 ms
C_STUDY = 0.5   # the c of the resolution runs: the default when the study was designed (1 since 2026-12-17)


def dt_cap(dx):
    return math.sqrt(RHO * dx ** 3 / (2 * math.pi * SIGMA))


def u_star(speed):
    return speed * math.sqrt(RHO * 2 * R / SIGMA)


def scene_yaml(extent, dx, bodies, frame_steps, frames, c=C_STUDY):
    """An octant scene whose frames are `frame_steps` substeps of c dt_cap long."""
    frame = frame_steps * c * dt_cap(dx) * (1 - 1e-9)
    body_lines = "\n".join(f"    - sphere: {{center: {x}, radius: {r!r}}}" for x, r in bodies)
    return (f"domain: {{min: [0, 0, 0], max: [{extent!r}, {extent!r}, {extent!r}], dx: {dx!r}}}\n"
            f"time: {{end: {frames * frame!r}, fps: {1 / frame!r}}}\n"
            "gravity: [0, 0, 0]\n"
            f"fluid:\n  density: {RHO}\n  surface_tension: {SIGMA}\n  bodies:\n{body_lines}\n"
            f"solver: {{capillary_cfl: {c!r}}}\n")


def run(work, name, yaml, sets=(), reuse=False, timeout=900):
    """Run capillary-run on `yaml` into WORK/name/out; returns (out dir, status dict)."""
    d = Path(work) / name
    out = d / "out"
    d.mkdir(parents=True, exist_ok=True)
    (d / "scene.yaml").write_text(yaml)
    cmd = [str(DRIVER), str(d / "scene.yaml"), "--out", str(out), "--quiet"]
    for s in sets:
        cmd += ["--set", s]
    status_file = d / "status.json"
    if reuse and status_file.exists():
        status = json.loads(status_file.read_text())
        if status["command"] == cmd:
            return out, status
    print("running", " ".join(cmd), flush=True)
    # the driver can be relinked under us (others build in build/): record which one ran
    driver_id = {"sha256": hashlib.sha256(DRIVER.read_bytes()).hexdigest()[:16],
                 "mtime": time.strftime("%Y-%m-%d %H:%M:%S", time.gmtime(DRIVER.stat().st_mtime))}
    t0 = time.time()
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
        rc, err = p.returncode, p.stderr.strip()
    except subprocess.TimeoutExpired:
        rc, err = None, f"timed out after {timeout} s"
    status = {"command": cmd, "returncode": rc, "stderr": err[-2000:],
              "wall_seconds": time.time() - t0, "driver": driver_id}
    status_file.write_text(json.dumps(status, indent=1))
    print(f"  {status['wall_seconds']:.1f} s, rc {rc}: {err[-200:]}", flush=True)
    return out, status


def read_stats(out):
    with open(out / "stats.csv") as f:
        rows = list(csv.DictReader(f))
    cols = ["time", "dt", "volume", "kinetic_energy", "max_speed"]
    return {c: np.array([float(r[c]) for r in rows]) for c in cols} | {"steps": len(rows)}


def frames(out):
    return sorted(out.glob("frame.*.vdb"))


def mean_pressure_within(path, radius):
    import pyopenvdb as vdb
    g = vdb.read(str(path), "pressure")
    vals = [it.value for it in g.citerOnValues()
            if np.linalg.norm(g.transform.indexToWorld(it.min)) < radius]
    return float(np.mean(vals)) if vals else float("nan")


def surface_extent(acc, dx, axis, n):
    """Distance to the phi = 0 crossing along the cells next to the origin on `axis`."""
    for j in range(n - 1):
        a, b = [0, 0, 0], [0, 0, 0]
        a[axis], b[axis] = j, j + 1
        pa, pb = acc.getValue(tuple(a)), acc.getValue(tuple(b))
        if pa < 0 <= pb:
            return (j + 0.5) * dx + dx * pa / (pa - pb)
    return float("nan")


def summary(out, status):
    """Common numbers of one run: wall time, volume radius, U*, blow-up signs."""
    s = {"returncode": status["returncode"], "error": status["returncode"] != 0,
         "wall_seconds": status["wall_seconds"], "driver": status.get("driver")}
    if status["returncode"] != 0:
        s["stderr"] = status["stderr"]
    if (out / "run.json").exists():
        s["wall_seconds"] = json.loads((out / "run.json").read_text())["totals"]["wall_seconds"]
    if not (out / "stats.csv").exists():
        return s, None
    st = read_stats(out)
    vol8 = 8 * st["volume"]
    s |= {"substeps": st["steps"], "simulated_time": float(st["time"][-1]),
          "volume_radius_initial_mm": 1e3 * float(np.cbrt(3 * vol8[0] / (4 * np.pi))),
          "volume_radius_final_mm": 1e3 * float(np.cbrt(3 * vol8[-1] / (4 * np.pi))),
          "volume_drift": float(vol8[-1] / vol8[0] - 1),
          "volume_drift_max": float(vol8.max() / vol8[0] - 1),
          "u_star_end": u_star(st["max_speed"][-1]), "u_star_max": u_star(st["max_speed"].max()),
          "nan": bool(np.isnan(st["kinetic_energy"]).any() or np.isnan(st["max_speed"]).any())}
    return s, st


def static_drop(work, n, duration, reuse, sets=(), name=None, c=C_STUDY, nframes=40):
    """A static drop for `duration` seconds at capillary_cfl c, ~nframes frames of whole
    substeps (the simulated time is rounded to whole frames)."""
    dx = R / n
    steps = round(duration / (c * dt_cap(dx)))
    frame_steps = max(1, round(steps / nframes))
    yaml = scene_yaml(1.5 * R, dx, [([0, 0, 0], R)], frame_steps, round(steps / frame_steps), c)
    out, status = run(work, name or f"static-{n:g}", yaml, sets, reuse)
    s, st = summary(out, status)
    s |= {"R_over_dx": n, "dx": dx, "dt_cap": dt_cap(dx), "sets": list(sets), "capillary_cfl": c,
          "frame_steps": frame_steps}
    fs = frames(out)[1:]
    if fs:
        late = fs[len(fs) // 2:]
        jumps = [mean_pressure_within(p, 0.5 * R) for p in late]
        s["laplace_jump_pa"] = float(np.mean(jumps))
        s["laplace_jump_frame_std_pa"] = float(np.std(jumps))
        s["laplace_error"] = s["laplace_jump_pa"] / LAPLACE - 1
        s["laplace_jump_frames"] = [int(p.name.split(".")[1]) for p in (late[0], late[-1])]
        if st is not None:
            half = st["time"] >= st["time"][-1] / 2
            r_surf = np.cbrt(3 * 8 * st["volume"][half] / (4 * np.pi)).mean()
            s["volume_radius_late_mm"] = 1e3 * float(r_surf)
            s["laplace_for_volume_radius_pa"] = 2 * SIGMA / float(r_surf)
    if st is not None:
        ke = st["kinetic_energy"]
        early = st["time"] <= 0.1 * st["time"][-1]
        s["ke_early_peak"] = float(np.nanmax(ke[early]))
        s["ke_max_later"] = float(np.nanmax(ke[~early])) if (~early).any() else float("nan")
        s["ke_final"] = float(ke[-1])
        s["ke_later_over_early"] = s["ke_max_later"] / s["ke_early_peak"]
        s["blew_up"] = bool(s["error"] or s["nan"] or s["ke_later_over_early"] > 100)
        s["series"] = {"time": st["time"].tolist(), "kinetic_energy": ke.tolist(),
                       "u_star": [u_star(v) for v in st["max_speed"]],
                       "volume_rel": (st["volume"] / st["volume"][0]).tolist()}
    return s


def oscillating_drop(work, n, reuse, periods=1.5):
    dx = R / n
    step = C_STUDY * dt_cap(dx)
    k = max(1, round(5e-4 / step))                        # a frame every ~0.5 ms
    nframes = math.ceil(periods * RAYLEIGH / (k * step))
    yaml = scene_yaml(1.6 * R, dx, [([0, 0.1 * R, 0], 0.95258 * R)], k, nframes)
    out, status = run(work, f"osc-{n:g}", yaml, (), reuse)
    s, st = summary(out, status)
    s |= {"R_over_dx": n, "dx": dx, "dt_cap": dt_cap(dx), "frame_steps": k}
    import pyopenvdb as vdb
    cells = math.ceil(1.6 * R / dx - 1e-9)
    t, d = [], []
    for p in frames(out):
        acc = vdb.read(str(p), "surface").getConstAccessor()
        t.append(int(p.name.split(".")[1]) * k * step * (1 - 1e-9))
        d.append(surface_extent(acc, dx, 1, cells) - surface_extent(acc, dx, 0, cells))
    t, d = np.array(t), np.array(d)
    a = d - np.nanmean(d)
    crossings = []
    for i in range(1, len(a)):
        if a[i - 1] * a[i] < 0:
            c = t[i - 1] + (t[i] - t[i - 1]) * a[i - 1] / (a[i - 1] - a[i])
            if not crossings or c - crossings[-1] > 0.1 * RAYLEIGH:   # particle noise grazing
                crossings.append(c)
    s["crossings_ms"] = [1e3 * c for c in crossings]
    # one l = 2 mode crosses its mean twice a period: more crossings are noise
    # ... and half periods of one mode are alike: uneven spacings are noise too
    gaps = np.diff(crossings)
    s["oscillation_clean"] = bool(len(crossings) <= 2 * periods + 1
                                  and (len(gaps) < 2 or gaps.max() < 1.5 * gaps.min()))
    if len(crossings) >= 2:
        s["period_ms"] = 1e3 * 2 * (crossings[-1] - crossings[0]) / (len(crossings) - 1)
        s["period_error"] = s["period_ms"] / (1e3 * RAYLEIGH) - 1
        if "volume_radius_initial_mm" in s:
            r0 = 1e-3 * s["volume_radius_initial_mm"]
            s["rayleigh_for_volume_radius_ms"] = 1e3 * 2 * math.pi * math.sqrt(RHO * r0 ** 3 / (8 * SIGMA))
    s["initial_deformation_over_R"] = float(d[0] / R)
    s["series"] = {"time": t.tolist(), "deformation": d.tolist()}
    return s


def rounded_series(res):
    """The time series at 5 significant digits (the JSON stays small)."""
    for part in ("static", "long", "dt", "smooth", "osc"):
        for r in res.get(part, []):
            for k, v in r.get("series", {}).items():
                r["series"][k] = [float(f"{x:.5g}") for x in v]
    return res


def plots(res, figdir):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    if res.get("static"):
        st = [r for r in res["static"] if "laplace_error" in r]
        n = [r["R_over_dx"] for r in st]
        fig, ax = plt.subplots(1, 2, figsize=(9, 3.6))
        # equal simulated time: R/dx = 8's 200-substep run and the long runs
        lg = [r for r in st if r["R_over_dx"] == 8][:1] + [r for r in res.get("long", [])
                                                          if "laplace_error" in r]
        nl = [r["R_over_dx"] for r in lg]
        ax[0].plot(n, [100 * r["laplace_error"] for r in st], "o-", label="200 substeps")
        if len(lg) > 1:
            ax[0].plot(nl, [100 * r["laplace_error"] for r in lg], "^--", ms=8,
                       label=f"equal time, {1e3 * lg[0]['simulated_time']:.1f} ms")
        ax[0].axhline(0, color="k", lw=0.5)
        ax[0].set(xlabel="R/dx", ylabel="Laplace jump error [%]", title="static drop, c = 0.5")
        ax[0].legend(fontsize=8)
        ax[1].semilogy(n, [r["u_star_end"] for r in st], "o-", label="end, 200 substeps")
        ax[1].semilogy(n, [r["u_star_max"] for r in st], "s--", label="max, 200 substeps")
        if len(lg) > 1:
            ax[1].semilogy(nl, [r["u_star_end"] for r in lg], "^:", ms=8, label="end, equal time")
            ax[1].semilogy(nl, [r["u_star_max"] for r in lg], "v:", ms=8, label="max, equal time")
        ax[1].axhline(1e-3, color="g", lw=0.8, ls=":", label="aim 1e-3")
        ax[1].set(xlabel="R/dx", ylabel="U* = |u|max sqrt(rho D/sigma)", title="spurious currents")
        ax[1].legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(figdir / "st_static_drop.png", dpi=110)
    runs = [(f"c = {r['capillary_cfl']:g}", r) for r in res.get("dt", [])]
    runs += [("c = 0.5, smoothing 1", r) for r in res.get("smooth", [])]
    if runs:
        fig, ax = plt.subplots(1, 2, figsize=(9, 3.6))
        for label, r in runs:
            if "series" in r:
                t = 1e3 * np.array(r["series"]["time"])
                ax[0].semilogy(t, r["series"]["kinetic_energy"], label=label, lw=0.8)
                ax[1].plot(t, 100 * (np.array(r["series"]["volume_rel"]) - 1), label=label, lw=0.8)
        ax[0].set(xlabel="t [ms]", ylabel="kinetic energy (octant) [J]", title="static drop R/dx = 8")
        ax[1].set(xlabel="t [ms]", ylabel="volume change [%]")
        ax[0].legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(figdir / "st_dt_study.png", dpi=110)
    if res.get("osc"):
        fig, ax = plt.subplots(figsize=(7, 3.6))
        for r in res["osc"]:
            if "series" in r:
                ax.plot(1e3 * np.array(r["series"]["time"]), np.array(r["series"]["deformation"]) / R,
                        label=f"R/dx = {r['R_over_dx']:g}")
        for m in (0.5, 1.0, 1.5):
            ax.axvline(1e3 * m * RAYLEIGH, color="k", ls=":", lw=0.8)
        ax.text(1e3 * RAYLEIGH, ax.get_ylim()[1], " T/2, T, 3T/2 (Rayleigh)", va="top", fontsize=8)
        ax.set(xlabel="t [ms]", ylabel="(polar - equatorial) / R", title="oscillating drop (l = 2)")
        ax.legend()
        fig.tight_layout()
        fig.savefig(figdir / "st_oscillating_drop.png", dpi=110)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--work", default="/tmp/capillary-st-study", help="scenes and outputs")
    ap.add_argument("--figures", default=str(ROOT / "docs/figures"), help="JSON and PNG folder")
    ap.add_argument("--only", default="static,long,dt,smooth,osc", help="comma-separated parts")
    ap.add_argument("--static-res", type=float, nargs="+", default=[8, 12.8, 16, 24])
    ap.add_argument("--long-res", type=float, nargs="+", default=[16, 24])
    ap.add_argument("--dt-c", type=float, nargs="+", default=[0.25, 0.5, 0.7, 1, 2, 4])
    ap.add_argument("--osc-res", type=float, nargs="+", default=[8, 16, 24])
    ap.add_argument("--reuse", action="store_true", help="skip runs whose command already ran")
    args = ap.parse_args()
    parts = args.only.split(",")
    figdir = Path(args.figures)
    figdir.mkdir(parents=True, exist_ok=True)
    path = ROOT / "results" / "surface_tension_study.json"   # data beside the other results
    res = json.loads(path.read_text()) if path.exists() else {}
    res["constants"] = {"R": R, "rho": RHO, "sigma": SIGMA, "laplace_pa": LAPLACE,
                        "rayleigh_ms": 1e3 * RAYLEIGH, "capillary_cfl_default": C_STUDY}
    git = lambda *a: subprocess.run(["git", "-C", str(ROOT), *a], capture_output=True,
                                    text=True).stdout.strip()
    # Uncommitted lib/ or drivers/ files older than the driver may be in it; newer ones are not.
    changed = [ln[3:] for ln in git("status", "--porcelain", "lib", "drivers").splitlines()]
    older = [f for f in changed if (ROOT / f).exists()
             and (ROOT / f).stat().st_mtime < DRIVER.stat().st_mtime]
    res["build"] = {"commit": git("rev-parse", "HEAD"),
                    "driver_sha256": hashlib.sha256(DRIVER.read_bytes()).hexdigest()[:16],
                    "driver_mtime": time.strftime("%Y-%m-%d %H:%M:%S", time.gmtime(DRIVER.stat().st_mtime)),
                    "uncommitted_changes_older_than_driver": older}
    short = 200 * C_STUDY * dt_cap(R / 8)                   # R/dx = 8's 200 substeps
    if "static" in parts:
        res["static"] = [static_drop(args.work, n, 200 * C_STUDY * dt_cap(R / n), args.reuse)
                         for n in args.static_res]
    if "long" in parts:
        res["long"] = [static_drop(args.work, n, short, args.reuse, name=f"static-{n:g}-long")
                       for n in args.long_res]
    long_time = 2000 * C_STUDY * dt_cap(R / 8)              # 2000 substeps at c = 0.5
    if "dt" in parts:
        res["dt"] = [static_drop(args.work, 8, long_time, args.reuse, name=f"dt-c{c:g}", c=c,
                                 nframes=100) for c in args.dt_c]
    if "smooth" in parts:
        res["smooth"] = [static_drop(args.work, 8, long_time, args.reuse,
                                     ["fluid.curvature.smoothing_iterations=1"], "smooth-1",
                                     nframes=100)]
    if "osc" in parts:
        res["osc"] = [oscillating_drop(args.work, n, args.reuse) for n in args.osc_res]
    path.write_text(json.dumps(rounded_series(res), indent=1))
    plots(res, figdir)
    for part in ("static", "long", "dt", "smooth", "osc"):
        for r in res.get(part, []):
            print(part, {k: (float(f"{v:.4g}") if isinstance(v, float) else v)
                         for k, v in r.items() if k not in ("series", "crossings_ms", "stderr")})


if __name__ == "__main__":
    main()
