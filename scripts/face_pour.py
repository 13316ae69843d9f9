#!/usr/bin/python3
"""face-pour: the talk's Figure 2 — water poured over a face in three variants.

Runs (with --run) and measures cases/face-pour/scene.yaml in the three variants of the
talk's Figure 2, renders a still of each with OpenVDB's vdb_render, plots the retained
fraction against time and prints a table of the variants' retained water and cost.

The variants are cases/face-pour/case.json's, each its "capillary" --set overrides (the
same runs as scripts/verify.py --full face-pour, which judges their order):

  no-extrapolation  colliders.0 replaced by the same mesh without contact_angle (Fig. 2a)
  theta45           scene.yaml as it is: contact_angle 45 (Fig. 2b)
  theta45-rough     + roughness {viscosity_multiplier: 10, band_voxels: 1} (Fig. 2c)

Retained fraction (what "still on the head" means here), per output frame: the
particles within 3 mm of the head's surface and at least 10 mm above the domain's floor
over the particles emitted so far, and the same ratio from the level set `surface`. The
code and its full definition are scripts/foam/capfoam/retention.py's, the one the
verification uses; the two distances are case.json's geometry (near_collider,
floor_layer). The head's SDF is built by capillary-sdf once per output folder
(collider-sdf.vdb there). The table's "unaccounted" is emitted + reseeding's additions −
the final particles: 0 when no particle went missing.

The still: the head's and the frame's water level sets united into one level set (min
of the two distances on the simulation lattice, the front of the head only), with a
colour grid (water blue, skin grey), rendered by vdb_render from the front-left.

Usage (from anywhere; the system /usr/bin/python3 has numpy, pyopenvdb, matplotlib, yaml):
  scripts/face_pour.py --run                       # run what has no finished output, then measure
  scripts/face_pour.py                             # measure and render finished output
  scripts/face_pour.py --variant theta45 --no-render
  scripts/face_pour.py --run --set time.end=0.1    # extra --set overrides for every variant
  scripts/face_pour.py --images docs/images        # the PNGs as docs/images/face-pour-<variant>.png
Output folders: OUT/<variant>/ (default OUT = build/face-pour), each capillary-run's
frames, stats.csv and run.json, plus retained.csv (per frame) and, for all variants,
OUT/summary.json and OUT/face-pour-retained.png.
"""
import argparse
import json
import shutil
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "scripts" / "foam"))
from capfoam.cases import Case  # noqa: E402

CASE = "face-pour"
SCENE = ROOT / "cases" / CASE / "scene.yaml"

# Each variant: the --set overrides applied to scene.yaml, its case.json variant's
# "capillary" entries (the same runs as scripts/verify.py --full face-pour).
VARIANTS = {name: {"figure": v.get("figure", "?"), "about": v.get("about", ""),
                   "set": [f"{k}={val}" for k, val in Case(CASE, name).capillary_sets.items()]}
            for name, v in Case(CASE).spec["variants"].items()}
GEOMETRY = Case(CASE).geometry          # near_collider, floor_layer: what "on the head" means


def load_modules():
    global np, vdb, yaml, R
    try:
        import numpy as np
        import pyopenvdb as vdb
        import yaml
        from capfoam import retention as R
    except ImportError as e:
        raise Fail(f"{e}: run this script with the system /usr/bin/python3 (Debian's python3-numpy, "
                   f"python3-openvdb, python3-yaml), not a python3 earlier on PATH")


class Fail(Exception):
    """An ordinary error: printed as one message, no traceback."""


def need_file(path, what, hint=""):
    p = Path(path)
    if not p.is_file():
        raise Fail(f"{p}: not found — expected {what}" + (f" ({hint})" if hint else ""))
    return p


# --- running ----------------------------------------------------------------------------

def run_variant(name, out, binary, extra_sets, force):
    d = out / name
    if (d / "run.json").is_file() and not force:
        print(f"face_pour: {name}: finished output in {d} (--force to run again)")
        return
    need_file(binary, "capillary-run", "build it, or pass --binary")
    mesh = yaml.safe_load(SCENE.read_text())["colliders"][0]["mesh"]["file"]
    need_file(SCENE.parent / mesh, "head.off from Debian's libcgal-demo",
              "scripts/setup.sh extracts it into build/data/meshes")
    d.mkdir(parents=True, exist_ok=True)
    cmd = [str(binary), str(SCENE), "--out", str(d), "--quiet"]
    for s in VARIANTS[name]["set"] + extra_sets:
        cmd += ["--set", s]
    print("face_pour: " + " ".join(_quote(c) for c in cmd), flush=True)
    t0 = time.monotonic()
    with open(d / "capillary-run.log", "w") as log:
        rc = subprocess.call(cmd, stdout=log, stderr=subprocess.STDOUT)
    wall = time.monotonic() - t0
    if rc != 0:
        tail = (d / "capillary-run.log").read_text().strip().splitlines()[-5:]
        raise Fail(f"{name}: capillary-run exited with status {rc} after {wall:.0f} s; "
                   f"the end of {d / 'capillary-run.log'}:\n  " + "\n  ".join(tail))
    print(f"face_pour: {name}: {wall:.0f} s", flush=True)


def _quote(s):
    return s if all(c.isalnum() or c in "/._-=:" for c in s) else "'" + s + "'"


# --- measuring --------------------------------------------------------------------------

def frame_rate(d):
    """(fps, output.every) of a finished run."""
    _, scene, _ = R.read_run(d)
    return float(scene["time"]["fps"]), int(scene["output"]["every"])


def measure(name, d, sdf_binary, at_time=None):
    """capfoam/retention.py's retained fraction of every frame (retained.csv) and the
    run's cost and particle accounting; the row at at_time (default: the last frame)."""
    run, scene, rows = R.read_run(d)
    fps, every = float(scene["time"]["fps"]), int(scene["output"]["every"])
    series = R.retention_series(d, GEOMETRY["near_collider"], GEOMETRY["floor_layer"], sdf_binary)
    R.write_csv(series, d / "retained.csv")
    emitted_total, added, relocated, final, unaccounted = R.accounting(rows)
    dts = [float(r["dt"]) for r in rows]
    limits = {}
    for r in rows:
        limits[r.get("dt_limit", "?")] = limits.get(r.get("dt_limit", "?"), 0) + 1
    totals = run.get("totals", {})
    last = series[-1]
    if at_time is not None:
        near_t = [e for e in series if abs(e["time"] - at_time) <= 0.25 / fps * every]
        if not near_t:
            times = ", ".join("%g" % e["time"] for e in series)
            raise Fail(f"{d}: no frame at t = {at_time:g} s (frames at {times})")
        last = near_t[0]
    return {
        "variant": name, "figure": VARIANTS.get(name, {}).get("figure", "?"),
        "wall_seconds": totals.get("wall_seconds"), "substeps": totals.get("substeps", len(rows)),
        "threads": run.get("threads"), "stage_seconds": totals.get("stage_seconds", {}),
        "simulated_seconds": float(rows[-1]["time"]), "dt_min": min(dts), "dt_max": max(dts),
        "dt_limits": limits,
        "peak_particles": max(int(r["particles"]) for r in rows), "final_particles": final,
        "emitted_particles": emitted_total, "reseed_added": added, "reseed_relocated": relocated,
        "particles_unaccounted": unaccounted,
        "frame": last["frame"], "time": last["time"], "emitted_m3": last["emitted_m3"], "on_head_m3": last["on_head_m3"],
        "on_floor": last["on_floor"], "on_head": last["on_head"], "retained": last["retained"],
        "levelset_retained": last["levelset_retained"], "series": series,
    }


# --- rendering --------------------------------------------------------------------------

def render(name, d, sdf_binary, png, res, frame=None):
    vdb_render = shutil.which("vdb_render")
    if not vdb_render:
        raise Fail("vdb_render not found on PATH (Debian package libopenvdb-tools); "
                   "pass --no-render to measure without the stills")
    run, scene, _ = R.read_run(d)
    origin, dx, n = R.lattice(scene)
    head, k0 = R.collider_sdf(d, run, scene, sdf_binary)
    # The render box: the front of the head (x below 0.02 m) and the whole domain, in
    # simulation indices.
    hlo, hhi = head.evalActiveVoxelBoundingBox()
    lo = np.minimum(np.array(hlo) - k0, 0) - 2
    hi = np.maximum(np.array(hhi) - k0, n - 1) + 2
    hi[0] = min(hi[0], int(round((0.02 - origin[0]) / dx)))
    shape = hi - lo + 1
    band = float(head.background)
    phi_h = R.dense(head, lo + k0, shape)
    frames = dict(R.frames_of(d))
    k = max(frames) if frame is None else frame
    if k not in frames:
        raise Fail(f"{d}: no frame.{k:04d}.vdb")
    last = frames[k]
    water = vdb.read(str(last), "surface")
    phi_w = R.dense(water, lo, shape)
    # Only the water in the domain (the SDF continues, mirrored, beyond the walls) and
    # outside the head.
    idx = [np.arange(lo[a], hi[a] + 1) for a in range(3)]
    indomain = ((idx[0] >= 0) & (idx[0] < n[0]))[:, None, None] & \
               ((idx[1] >= 0) & (idx[1] < n[1]))[None, :, None] & \
               ((idx[2] >= 0) & (idx[2] < n[2]))[None, None, :]
    phi_w = np.where(indomain, phi_w, band)
    phi = np.clip(np.minimum(phi_h, phi_w), -band, band).astype(np.float32)
    wet = (phi_w <= 0.5 * dx) & (phi_w <= phi_h + 0.5 * dx)
    colour = np.empty(tuple(shape) + (3,), dtype=np.float32)
    colour[...] = (0.80, 0.68, 0.60)                     # skin
    colour[wet] = (0.15, 0.40, 0.95)                     # water
    xf = vdb.createLinearTransform(voxelSize=dx)
    xf.translate(tuple(float(v) for v in origin))
    g = vdb.FloatGrid(background=band)
    g.copyFromArray(phi, ijk=tuple(int(v) for v in lo), tolerance=0.0)
    g.transform = xf
    g.gridClass = vdb.GridClass.LEVEL_SET
    g.name = "scene"
    c = vdb.Vec3SGrid()
    c.copyFromArray(colour, ijk=tuple(int(v) for v in lo), tolerance=(0.0, 0.0, 0.0))
    c.transform = xf
    c.name = "colour"
    combined = d / f"render.{k:04d}.vdb"
    vdb.write(str(combined), grids=[g, c])
    cmd = [vdb_render, str(combined), str(png), "-name", "scene", "-color", "colour",
           "-res", res, "-translate", "-0.42,0.20,-0.26", "-lookat", "-0.075,0.135,0.0",
           "-up", "0,1,0", "-fov", "26", "-samples", "2", "-shader", "diffuse", "-cpus", "1"]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0 or not Path(png).is_file():
        raise Fail(f"vdb_render failed ({' '.join(cmd)}):\n{(r.stderr or r.stdout).strip()}")
    return png


def plot(results, png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 3.6))
    for r in results:
        t = [s["time"] for s in r["series"] if s["emitted_m3"] > 0]
        y = [s["retained"] for s in r["series"] if s["emitted_m3"] > 0]
        ax.plot(t, y, marker="o", ms=3, label=f"{r['variant']} (Fig. {r['figure']})")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("on the head / emitted")
    ax.set_ylim(0, 1.05)
    ax.grid(alpha=0.3)
    ax.legend()
    ax.set_title("face-pour: water within 3 mm of the head")
    fig.tight_layout()
    fig.savefig(png, dpi=90)
    plt.close(fig)


def table(results):
    lines = ["| variant | wall (s) | substeps | peak particles | emitted (ml) | on the head (ml) | "
             "retained (particles) | retained (level set) |",
             "|---|---:|---:|---:|---:|---:|---:|---:|"]
    for r in results:
        lines.append(f"| {r['variant']} (Fig. {r['figure']}) | {r['wall_seconds']:.0f} | {r['substeps']} | "
                     f"{r['peak_particles']} | {r['emitted_m3'] * 1e6:.3f} | {r['on_head_m3'] * 1e6:.3f} | "
                     f"{r['retained']:.3f} | {r['levelset_retained']:.3f} |")
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0],
                                 epilog=__doc__.split("\n", 2)[2],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--run", action="store_true", help="run the variants without finished output first")
    ap.add_argument("--force", action="store_true", help="with --run: run again even if finished")
    ap.add_argument("--variant", action="append", choices=list(VARIANTS),
                    help="only this variant (repeatable; default all three)")
    ap.add_argument("--out", default=str(ROOT / "build/face-pour"), help="output root (default build/face-pour)")
    ap.add_argument("--binary", default=str(ROOT / "build/drivers/capillary-run"))
    ap.add_argument("--sdf-binary", default=str(ROOT / "build/drivers/capillary-sdf"))
    ap.add_argument("--set", action="append", default=[], metavar="KEY.PATH=VALUE",
                    help="an extra capillary-run override for every variant (with --run)")
    ap.add_argument("--no-render", action="store_true", help="measure only")
    ap.add_argument("--images", help="folder for the stills (default: OUT), named face-pour-<variant>.png")
    ap.add_argument("--res", default="720x720", help="still size WxH (default 720x720)")
    ap.add_argument("--still-time", type=float,
                    help="render the frame at this time instead (named face-pour-<variant>-t<T>.png)")
    ap.add_argument("--time", type=float,
                    help="measure and render the frame at this time (default: the last frame "
                         "time that every measured variant has)")
    args = ap.parse_args()
    errors = (Fail,)
    try:
        load_modules()
        errors = (Fail, R.Fail)          # the measurement's own errors print alike
        out = Path(args.out).resolve()
        names = args.variant or list(VARIANTS)
        if args.run:
            for name in names:
                run_variant(name, out, Path(args.binary), args.set, args.force)
        elif args.set:
            raise Fail("--set applies to runs: add --run")
        for name in names:
            if not (out / name).is_dir():
                raise Fail(f"{out / name}: no output folder for variant {name} "
                           f"(run it: scripts/face_pour.py --run --variant {name})")
        at = args.time
        if at is None:   # the last frame time common to all: runs may have different ends
            ends = []
            for n in names:
                sc = yaml.safe_load(json.loads(need_file(out / n / "run.json", "capillary-run's run record "
                                                         "(the run has not finished?)").read_text())["scene"])
                ends.append(R.frame_time(sc, max(R.frames_of(out / n))[0]))
            at = min(ends)
        results = []
        for name in names:
            d = out / name
            r = measure(name, d, Path(args.sdf_binary), at)
            if not args.no_render:
                images = Path(args.images) if args.images else out
                images.mkdir(parents=True, exist_ok=True)
                frame, label = r["frame"], ""
                if args.still_time is not None:
                    fps, every = frame_rate(d)
                    frame = int(round(args.still_time * fps / every))
                    label = f"-t{args.still_time:g}"
                r["still"] = str(render(name, d, Path(args.sdf_binary), images / f"face-pour-{name}{label}.png",
                                        args.res, frame))
                print(f"face_pour: {name}: still {r['still']} (frame {frame})")
            results.append(r)
        if len(results) > 1:
            plot(results, out / "face-pour-retained.png")
            if args.images:
                plot(results, Path(args.images) / "face-pour-retained.png")
        (out / "summary.json").write_text(json.dumps(results, indent=1))
        print(table(results))
        for r in results:
            print(f"{r['variant']}: t = {r['time']:.3f} s, dt {r['dt_min']:.2e}..{r['dt_max']:.2e} s "
                  f"(limits {r['dt_limits']}), final particles {r['final_particles']}, "
                  f"emitted {r['emitted_particles']}, reseeding +{r['reseed_added']} (moved {r['reseed_relocated']}), "
                  f"unaccounted {r['particles_unaccounted']}, on the floor layer {r['on_floor']} particles")
        print(f"face_pour: per-frame retained.csv in each of {out}/<variant>/, summary {out / 'summary.json'}")
        return 0
    except errors as e:
        print(f"face_pour: error: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130
    except BrokenPipeError:       # e.g. piped into head
        return 1


if __name__ == "__main__":
    sys.exit(main())
