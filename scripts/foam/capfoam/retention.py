"""The poured water still on a collider: a pour's retained fraction, frame by frame.

  rows = retention_series(out_dir, near=0.003, floor_layer=0.010)      a row per frame
  s    = summary(out_dir, geometry)                                     at the last frame

For a run of capillary-run with an emitter and one mesh collider (colliders.0, e.g.
cases/face-pour's head), at the output frame k (time t = k · output.every / fps):

  N_on(t)   = the frame's particles (the `particles` point grid, read with OpenVDB's
              vdb_tool -vdb2points: pyopenvdb cannot read point grids) within `near` of
              the collider's surface (φ_c ≤ near, trilinear on the simulation lattice)
              and at least `floor_layer` above the domain's floor (a closed floor
              collects the water shed from the collider; a puddle beside it would
              otherwise count as "on" it)
  N_emit(t) = the sum of stats.csv `emitted` over the substeps ending by t
  retained  = N_on(t) / N_emit(t)

Every particle carries dx³ / particles_per_cell of liquid, so it is a volume fraction of
the poured water. Beside it, the same ratio from the level set `surface`:
levelset_retained = Σ f over the voxels with 0 < φ_c ≤ near above the floor layer, over
Σ f outside the collider, f = clamp(1/2 − φ_water/dx, 0, 1). It is a cross-check, not a
volume: a film thinner than a voxel, fattened by the averaged spheres, reads several
times the particles' volume.

φ_c is the collider's signed distance built by capillary-sdf on the simulation's own
voxel centres (the mesh offset by the half voxel between capillary-sdf's lattice, centres
at k·dx, and the domain's, centres at min + (i + 1/2)·dx), once per output folder
(collider-sdf.vdb there, rebuilt when the mesh, scale or lattice differ).

summary() also accounts for the particles: unaccounted = (Σ emitted + Σ reseed_added −
final particles) / Σ emitted (reseeding moves the excess of crowded cells to their
neighbours and deletes none, so it is 0 when no particle is lost).

Needs numpy, pyopenvdb and yaml (the system /usr/bin/python3) and vdb_tool on PATH
(Debian's libopenvdb-tools).
"""
import csv
import json
import pathlib
import shutil
import subprocess

import numpy as np

from .cases import ROOT

DEFAULT_SDF_BINARY = ROOT / "build" / "drivers" / "capillary-sdf"


class Fail(Exception):
    """A measurement that cannot be made (a missing file or tool), as one message."""


def need_file(path, what, hint=""):
    p = pathlib.Path(path)
    if not p.is_file():
        raise Fail(f"{p}: not found — expected {what}" + (f" ({hint})" if hint else ""))
    return p


def _vdb():
    try:
        import pyopenvdb
    except ImportError as e:
        raise Fail(f"{e}: run with the system /usr/bin/python3 (Debian's python3-openvdb)")
    return pyopenvdb


# --- a run ------------------------------------------------------------------------------

def read_run(d):
    """(run.json, its resolved scene, stats.csv rows) of a finished run in folder d."""
    import yaml
    d = pathlib.Path(d)
    run = json.loads(need_file(d / "run.json", "capillary-run's run record (the run has not finished?)").read_text())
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
    """[(k, path)] of the folder's frame.NNNN.vdb, in order."""
    out = []
    for p in sorted(pathlib.Path(d).glob("frame.*.vdb")):
        try:
            out.append((int(p.name.split(".")[1]), p))
        except ValueError:
            pass
    if not out:
        raise Fail(f"{d}: no frame.NNNN.vdb files")
    return out


def frame_time(scene, k):
    return k * int(scene["output"]["every"]) / float(scene["time"]["fps"])


def lattice(scene):
    """(centre of voxel 0, dx, cell counts) of the simulation grid."""
    dom = scene["domain"]
    dx = float(dom["dx"])
    lo = np.array(dom["min"], float)
    n = np.round((np.array(dom["max"], float) - lo) / dx).astype(int)
    return lo + 0.5 * dx, dx, n


def collider_sdf(d, run, scene, sdf_binary=None, band_voxels=5):
    """φ of colliders.0's mesh on the simulation lattice: (its FloatGrid, k0), voxel i of
    the domain being the grid's index i + k0."""
    d = pathlib.Path(d)
    origin, dx, _ = lattice(scene)
    mesh = scene["colliders"][0]["mesh"]
    scene_dir = pathlib.Path(run.get("scene_file") or ".").resolve().parent
    mesh_path = (scene_dir / mesh["file"]).resolve()
    need_file(mesh_path, "the collider's mesh", "scripts/setup.sh extracts the meshes into build/data/meshes")
    # capillary-sdf puts voxel centres at k*dx; shifting the mesh by -s puts the simulation's
    # centres (origin + i*dx, origin = k0*dx + s) on that lattice: index i <-> k = i + k0.
    k0 = np.floor(origin / dx + 1e-6).astype(int)
    shift = origin - k0 * dx
    offset = np.array(mesh.get("offset", [0, 0, 0]), float) - shift
    path, stamp = d / "collider-sdf.vdb", d / "collider-sdf.args"
    args = [str(mesh_path), "--scale", repr(float(mesh.get("scale", 1))),
            "--offset", *[repr(float(v)) for v in offset], "--dx", repr(dx), "--band", str(band_voxels)]
    if not path.is_file() or not stamp.is_file() or stamp.read_text() != " ".join(args):
        sdf_binary = need_file(sdf_binary or DEFAULT_SDF_BINARY, "capillary-sdf", "build it, or pass its path")
        cmd = [str(sdf_binary), *args, "--out", str(path), "--quiet"]
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != 0:
            raise Fail(f"capillary-sdf failed ({' '.join(cmd)}):\n{r.stderr.strip()}")
        stamp.write_text(" ".join(args))
    return _vdb().read(str(path), "collider"), k0


def dense(grid, lo, shape):
    """The grid's values over the index box [lo, lo + shape) as a float32 array."""
    a = np.empty(tuple(int(s) for s in shape), dtype=np.float32)
    grid.copyToArray(a, ijk=tuple(int(v) for v in lo))
    return a


# --- a frame ----------------------------------------------------------------------------

def read_points(vdb_file, tmp):
    """(N, 3) float positions of the frame's `particles` point grid, through vdb_tool
    (tmp: a scratch .ply path, removed again)."""
    tool = shutil.which("vdb_tool")
    if not tool:
        raise Fail("vdb_tool not found on PATH (Debian package libopenvdb-tools): "
                   "pyopenvdb cannot read point grids")
    tmp = pathlib.Path(tmp)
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
    n = next((int(ln.split()[2]) for ln in header if ln.startswith("element vertex")), None)
    if n is None or "format binary_little_endian 1.0" not in header:
        raise Fail(f"{vdb_file}: unexpected PLY from vdb_tool (header: {header[:4]})")
    props = [ln.split()[2] for ln in header if ln.startswith("property float")]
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


def retention_series(d, near=0.003, floor_layer=0.010, sdf_binary=None):
    """A row per output frame of the finished run in folder d: frame, time, particles,
    emitted, on_head, on_floor (particles below the floor layer), emitted_m3, on_head_m3,
    retained, levelset_in_domain_m3, levelset_on_head_m3, levelset_retained."""
    d = pathlib.Path(d)
    vdb = _vdb()
    run, scene, rows = read_run(d)
    origin, dx, n = lattice(scene)
    vp = dx ** 3 / int(scene["solver"]["particles_per_cell"])
    y_floor = float(scene["domain"]["min"][1]) + floor_layer
    head, k0 = collider_sdf(d, run, scene, sdf_binary)
    phi_h = dense(head, k0, n)                           # on the domain's cells
    above_floor = (origin[1] + dx * np.arange(n[1]) >= y_floor)[None, :, None]
    outside = phi_h > 0
    near_cells = outside & (phi_h <= near) & above_floor
    t_rows = np.array([float(r["time"]) for r in rows])
    emitted_cum = np.cumsum([int(r["emitted"]) for r in rows])
    series = []
    for k, path in frames_of(d):
        t = frame_time(scene, k)
        i = np.searchsorted(t_rows, t * (1 + 1e-9), side="right")
        n_emit = int(emitted_cum[i - 1]) if i > 0 else 0
        pts = read_points(path, d / f".points.{k:04d}.ply")
        ph = trilinear(phi_h, (pts - origin) / dx)
        on = int(np.sum((ph <= near) & (pts[:, 1] >= y_floor)))
        f = np.clip(0.5 - dense(vdb.read(str(path), "surface"), (0, 0, 0), n) / dx, 0.0, 1.0)
        ls_head, ls_all = float(f[near_cells].sum()), float(f[outside].sum())
        series.append({"frame": k, "time": t, "particles": len(pts), "emitted": n_emit,
                       "on_head": on, "on_floor": int(np.sum(pts[:, 1] < y_floor)),
                       "emitted_m3": n_emit * vp, "on_head_m3": on * vp,
                       "retained": on / n_emit if n_emit else float("nan"),
                       "levelset_in_domain_m3": ls_all * dx ** 3, "levelset_on_head_m3": ls_head * dx ** 3,
                       "levelset_retained": ls_head / ls_all if ls_all > 0 else float("nan")})
    return series


def write_csv(series, path):
    with open(path, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(series[0]))
        w.writeheader()
        w.writerows(series)


def accounting(rows):
    """(emitted, reseed_added, reseed_relocated, final particles, unaccounted) of stats.csv rows."""
    emitted = sum(int(r["emitted"]) for r in rows)
    added = sum(int(r.get("reseed_added", 0) or 0) for r in rows)
    relocated = sum(int(r.get("reseed_relocated", 0) or 0) for r in rows)
    final = int(rows[-1]["particles"])
    return emitted, added, relocated, final, emitted + added - final


def summary(d, geometry=None, sdf_binary=None):
    """The verification's numbers of a pour (verification.py, kind "pour"): at the last
    frame retained, levelset_retained, time, emitted_m3, on_head_m3; the particles'
    unaccounted fraction; and by_time, [time, retained] of every frame. geometry: the
    case's, its "near_collider" and "floor_layer" (m) the distances above."""
    g = geometry or {}
    series = retention_series(d, g.get("near_collider", 0.003), g.get("floor_layer", 0.010), sdf_binary)
    write_csv(series, pathlib.Path(d) / "retained.csv")
    last = series[-1]
    emitted, _, _, _, lost = accounting(read_run(d)[2])
    return {**{k: last[k] for k in ("time", "retained", "levelset_retained", "emitted_m3", "on_head_m3")},
            "unaccounted": lost / emitted if emitted else float("nan"),
            "by_time": [[round(s["time"], 6), s["retained"]] for s in series if s["emitted"]]}
