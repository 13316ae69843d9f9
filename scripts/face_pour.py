#!/usr/bin/python3
"""face-pour: the talk's Figure 2 — water poured over a face in three variants.

Runs (with --run) and measures cases/face-pour/scene.yaml in the three variants of the
talk's Figure 2, renders a still of each with OpenVDB's vdb_render, and prints the table
that cases/face-pour/README.md and docs/performance.md quote.

  no-extrapolation  colliders.0 replaced by the same mesh without contact_angle (Fig. 2a)
  theta45           scene.yaml as it is: contact_angle 45 (Fig. 2b)
  theta45-rough     + roughness {viscosity_multiplier: 10, band_voxels: 1} (Fig. 2c)

Retained fraction (what "still on the head" means here), per output frame at time t:

  N_head(t) = the frame's particles (read with OpenVDB's vdb_tool -vdb2points) within
              3 mm of the head's surface (phi_head <= 3 mm, trilinear on the simulation
              lattice) and at least 10 mm above the domain's floor (the floor is a closed
              wall: the water shed from the face collects there, and a puddle beside the
              neck would otherwise count as "on the head")
  N_emit(t) = the sum of stats.csv `emitted` over the substeps ending by t
  retained  = N_head(t) / N_emit(t)

Every particle carries dx^3 / particles_per_cell of liquid, so these are volume ratios
(reseeding moves the excess of cells with more than max_particles_per_cell to their
neighbours and deletes none; the table's "unaccounted" says how many went missing).  The same ratio from the
level set `surface` (liquid fraction f = clamp(1/2 - phi_water/dx, 0, 1) summed over the
voxels with 0 < phi_head <= 3 mm above the floor layer, over the sum outside the head)
is given beside it: at 1 mm voxels the averaged-spheres surface of a 2-4 mm stream holds
about twice the particles' volume, so its absolute volumes are not used.

phi_head is the head's signed distance built by capillary-sdf on the simulation's own
voxel centres (the mesh offset by the half-voxel between the two lattices, so no
interpolation between lattices), once per output folder (head-sdf.vdb there).

The still: the head's and the last frame's water level sets united into one level set
(min of the two distances on the simulation lattice, the front of the head only), with a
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
import csv
import json
import shutil
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SCENE = ROOT / "cases/face-pour/scene.yaml"
MESH_IN_SCENE = "../../build/data/meshes/head.off"    # relative to the scene file
HEAD_SCALE = 0.0138

# Each variant: the --set overrides applied to scene.yaml (the same role as a case.json
# variant's "capillary" entries in the other cases; face-pour has no OpenFOAM side, so it
# has no case.json, which scripts/foam would pick up).
VARIANTS = {
    "no-extrapolation": {
        "figure": "2a",
        "about": "no contact angle: the fluid SDF is not extrapolated into the head",
        "set": ["colliders.0={mesh: {file: %s, scale: %g}}" % (MESH_IN_SCENE, HEAD_SCALE)],
    },
    "theta45": {
        "figure": "2b",
        "about": "contact angle 45 deg (scene.yaml as it is)",
        "set": [],
    },
    "theta45-rough": {
        "figure": "2c",
        "about": "contact angle 45 deg, 10x viscosity in a one-voxel band",
        "set": ["colliders.0.mesh.roughness={viscosity_multiplier: 10, band_voxels: 1}"],
    },
}

NEAR_HEAD = 0.003      # m: "on the head" = within this distance of its surface
FLOOR_LAYER = 0.010    # m: water lower than this above the domain floor is not counted


class Fail(Exception):
    """An ordinary error: printed as one message, no traceback."""


def need_file(path, what, hint=""):
    p = Path(path)
    if not p.is_file():
        raise Fail(f"{p}: not found — expected {what}" + (f" ({hint})" if hint else ""))
    return p


def load_modules():
    global np, vdb, yaml
    try:
        import numpy as np
        import pyopenvdb as vdb
        import yaml
    except ImportError as e:
        raise Fail(f"{e}: run this script with the system /usr/bin/python3 (Debian's python3-numpy, "
                   f"python3-openvdb, python3-yaml), not a python3 earlier on PATH")


# --- running ----------------------------------------------------------------------------

def run_variant(name, out, binary, extra_sets, force):
    d = out / name
    if (d / "run.json").is_file() and not force:
        print(f"face_pour: {name}: finished output in {d} (--force to run again)")
        return
    need_file(binary, "capillary-run", "build it, or pass --binary")
    need_file(SCENE.parent / MESH_IN_SCENE, "head.off from Debian's libcgal-demo",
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


# --- reading a run ----------------------------------------------------------------------

def read_run(d):
    run = json.loads(need_file(d / "run.json", "capillary-run's run record (the run has not finished?)",
                               "scripts/face_pour.py --run").read_text())
    scene = yaml.safe_load(run["scene"])
    stats_path = need_file(d / "stats.csv", "capillary-run's per-substep statistics")
    with open(stats_path) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise Fail(f"{stats_path}: no substeps recorded")
    for key in ("time", "particles", "emitted"):
        if key not in rows[0]:
            raise Fail(f"{stats_path}: no column '{key}' (columns: {', '.join(rows[0])})")
    return run, scene, rows


def frames_of(d):
    out = []
    for p in sorted(d.glob("frame.*.vdb")):
        try:
            out.append((int(p.name.split(".")[1]), p))
        except ValueError:
            pass
    if not out:
        raise Fail(f"{d}: no frame.NNNN.vdb files")
    return out


def frame_rate(d):
    """(fps, output.every) of a finished run."""
    _, scene, _ = read_run(d)
    return float(scene["time"]["fps"]), int(scene["output"]["every"])


def lattice(scene):
    """(origin of voxel centre 0, dx, cell counts) of the simulation grid."""
    dom = scene["domain"]
    dx = float(dom["dx"])
    lo = np.array(dom["min"], float)
    n = np.round((np.array(dom["max"], float) - lo) / dx).astype(int)
    return lo + 0.5 * dx, dx, n


def head_sdf(d, scene, sdf_binary, band_voxels=5):
    """phi_head on the simulation lattice: (ConstAccessor-backed dense array, its lowest index)."""
    origin, dx, _ = lattice(scene)
    mesh = scene["colliders"][0]["mesh"]
    mesh_path = (SCENE.parent / mesh["file"]).resolve()
    need_file(mesh_path, "the head mesh", "scripts/setup.sh extracts it into build/data/meshes")
    # capillary-sdf puts voxel centres at k*dx; shifting the mesh by -s puts the simulation's
    # centres (origin + i*dx, origin = k0*dx + s) on that lattice: index i <-> k = i + k0.
    k0 = np.floor(origin / dx + 1e-6).astype(int)
    shift = origin - k0 * dx
    offset = np.array(mesh.get("offset", [0, 0, 0]), float) - shift
    path, stamp = d / "head-sdf.vdb", d / "head-sdf.args"
    args = [str(mesh_path), "--scale", repr(float(mesh.get("scale", 1))),
            "--offset", *[repr(float(v)) for v in offset], "--dx", repr(dx), "--band", str(band_voxels)]
    # Built once per output folder; again when the mesh, scale or lattice differ.
    if not path.is_file() or not stamp.is_file() or stamp.read_text() != " ".join(args):
        need_file(sdf_binary, "capillary-sdf", "build it, or pass --sdf-binary")
        cmd = [str(sdf_binary), *args, "--out", str(path), "--quiet"]
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != 0:
            raise Fail(f"capillary-sdf failed ({' '.join(cmd)}):\n{r.stderr.strip()}")
        stamp.write_text(" ".join(args))
    grid = vdb.read(str(path), "collider")
    return grid, k0


def dense(grid, lo, shape):
    """The grid's values over the index box [lo, lo + shape) as a float32 array."""
    a = np.empty(tuple(int(s) for s in shape), dtype=np.float32)
    grid.copyToArray(a, ijk=tuple(int(v) for v in lo))
    return a


# --- measuring --------------------------------------------------------------------------

def read_points(vdb_file, tmp):
    """(N, 3) float positions of the frame's `particles` point grid, through vdb_tool."""
    tool = shutil.which("vdb_tool")
    if not tool:
        raise Fail("vdb_tool not found on PATH (Debian package libopenvdb-tools): "
                   "pyopenvdb cannot read point grids")
    r = subprocess.run([tool, "-quiet", "-read", str(vdb_file), "grids=particles", "-vdb2points",
                        "-write", str(tmp)], capture_output=True, text=True)
    if r.returncode != 0 and "empty PointDataGrid" in (r.stderr + r.stdout):
        return np.zeros((0, 3))                          # e.g. frame 0 before the pour
    if r.returncode != 0 or not tmp.is_file():
        raise Fail(f"vdb_tool could not extract the points of {vdb_file}: {(r.stderr or r.stdout).strip()}")
    data = tmp.read_bytes()
    tmp.unlink()
    end = data.find(b"end_header\n")
    header = data[:end].decode("ascii", "replace").splitlines()
    n = next((int(l.split()[2]) for l in header if l.startswith("element vertex")), None)
    if n is None or "format binary_little_endian 1.0" not in header:
        raise Fail(f"{vdb_file}: unexpected PLY from vdb_tool (header: {header[:4]})")
    props = [l.split()[2] for l in header if l.startswith("property float")]
    body = np.frombuffer(data, dtype="<f4", count=n * len(props), offset=end + len("end_header\n"))
    return body.reshape(n, len(props))[:, :3].astype(float)


def trilinear(a, g):
    """a sampled at fractional indices g (N, 3), clamped to the array."""
    g = np.clip(g, 0, np.array(a.shape) - 1.000001)
    i = np.floor(g).astype(int)
    w = g - i
    out = np.zeros(len(g))
    for corner in range(8):
        o = [(corner >> k) & 1 for k in range(3)]
        wt = np.prod([w[:, k] if o[k] else 1 - w[:, k] for k in range(3)], axis=0)
        out += wt * a[i[:, 0] + o[0], i[:, 1] + o[1], i[:, 2] + o[2]]
    return out


def measure(name, d, sdf_binary, at_time=None):
    run, scene, rows = read_run(d)
    origin, dx, n = lattice(scene)
    ppc = int(scene["solver"]["particles_per_cell"])
    fps = float(scene["time"]["fps"])
    every = int(scene["output"]["every"])
    y_floor = float(scene["domain"]["min"][1]) + FLOOR_LAYER
    head, k0 = head_sdf(d, scene, sdf_binary)
    phi_h = dense(head, k0, n)                           # on the domain's cells
    centres_y = origin[1] + dx * np.arange(n[1])
    above_floor = (centres_y >= y_floor)[None, :, None]
    outside = phi_h > 0
    near = outside & (phi_h <= NEAR_HEAD) & above_floor
    t_rows = np.array([float(r["time"]) for r in rows])
    emitted_cum = np.cumsum([int(r["emitted"]) for r in rows])
    vp = dx ** 3 / ppc
    series = []
    for k, path in frames_of(d):
        t = k * every / fps
        i = np.searchsorted(t_rows, t * (1 + 1e-9), side="right")
        n_emit = int(emitted_cum[i - 1]) if i > 0 else 0
        pts = read_points(path, d / f".points.{k:04d}.ply")
        ph = trilinear(phi_h, (pts - origin) / dx) if len(pts) else np.zeros(0)
        on = (ph <= NEAR_HEAD) & (pts[:, 1] >= y_floor) if len(pts) else np.zeros(0, bool)
        floor = pts[:, 1] < y_floor if len(pts) else np.zeros(0, bool)
        water = vdb.read(str(path), "surface")
        f = np.clip(0.5 - dense(water, (0, 0, 0), n) / dx, 0.0, 1.0)
        ls_head, ls_all = float(f[near].sum()), float(f[outside].sum())
        series.append({"frame": k, "time": t, "particles": len(pts), "emitted": n_emit,
                       "on_head": int(on.sum()), "on_floor": int(floor.sum()),
                       "emitted_m3": n_emit * vp, "on_head_m3": int(on.sum()) * vp,
                       "retained": on.sum() / n_emit if n_emit else float("nan"),
                       "levelset_in_domain_m3": ls_all * dx ** 3, "levelset_on_head_m3": ls_head * dx ** 3,
                       "levelset_retained": ls_head / ls_all if ls_all > 0 else float("nan")})
    with open(d / "retained.csv", "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(series[0]))
        w.writeheader()
        w.writerows(series)
    particles = [int(r["particles"]) for r in rows]
    emitted_total = int(emitted_cum[-1])
    added = sum(int(r.get("reseed_added", 0) or 0) for r in rows)
    relocated = sum(int(r.get("reseed_relocated", 0) or 0) for r in rows)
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
        "simulated_seconds": float(t_rows[-1]), "dt_min": min(dts), "dt_max": max(dts),
        "dt_limits": limits,
        "peak_particles": max(particles), "final_particles": particles[-1],
        "emitted_particles": emitted_total, "reseed_added": added, "reseed_relocated": relocated,
        "particles_unaccounted": emitted_total + added - particles[-1],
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
    _, scene, _ = read_run(d)
    origin, dx, n = lattice(scene)
    head, k0 = head_sdf(d, scene, sdf_binary)
    # The render box: the front of the head (x below 0.02 m) and the whole domain, in
    # simulation indices.
    hlo, hhi = head.evalActiveVoxelBoundingBox()
    lo = np.minimum(np.array(hlo) - k0, 0) - 2
    hi = np.maximum(np.array(hhi) - k0, n - 1) + 2
    hi[0] = min(hi[0], int(round((0.02 - origin[0]) / dx)))
    shape = hi - lo + 1
    band = float(head.background)
    phi_h = dense(head, lo + k0, shape)
    frames = dict(frames_of(d))
    k = max(frames) if frame is None else frame
    if k not in frames:
        raise Fail(f"{d}: no frame.{k:04d}.vdb")
    last = frames[k]
    water = vdb.read(str(last), "surface")
    phi_w = dense(water, lo, shape)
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
    try:
        load_modules()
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
                ends.append(max(frames_of(out / n))[0] * int(sc["output"]["every"]) / float(sc["time"]["fps"]))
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
    except Fail as e:
        print(f"face_pour: error: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130
    except BrokenPipeError:       # e.g. piped into head
        return 1


if __name__ == "__main__":
    sys.exit(main())
