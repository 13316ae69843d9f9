"""The velocity profile of a channel flow from a capillary run's last frame.

  summary = poiseuille_summary(case, out_dir)

Reads the frame's `velocity` grid (output.grids: diagnostic; m/s at cell centres, each
component the mean of its two MAC faces), takes the row of cells at the height
physics "y_read" inside the run's domain (run.json), averages the component along
gravity over z, and compares it at the
cell centres strictly between the walls x0 < x < x1 with analytic.poiseuille:

  profile_error  max |v − v_exact| / v_exact,peak      (v along gravity, positive down)
  peak_speed     the measured profile's largest value
  profile        [(x, v, v_exact)] of the row
"""
import numpy as np

from . import analytic
from .readers import capillary_frames, run_domain


def read_velocity_row(path, y, domain=None):
    """(x of the cell centres, mean over z of −v_y) in the cell row containing height y;
    domain = (lo, hi): only the cells whose centres lie inside it (the band, and so the
    grid, reaches a few voxels beyond the domain's walls)."""
    import pyopenvdb as vdb
    grid = vdb.read(str(path), "velocity")
    dx = float(grid.transform.voxelSize()[0])
    lo, hi = grid.evalActiveVoxelBoundingBox()
    lo, hi = np.array(lo), np.array(hi)
    arr = np.zeros(tuple(hi - lo + 1) + (3,), dtype=np.float32)
    grid.copyToArray(arr, ijk=tuple(int(v) for v in lo))
    origin = np.array(grid.transform.indexToWorld((0, 0, 0)))
    j = int(round((y - origin[1]) / dx)) - lo[1]
    if not 0 <= j < arr.shape[1]:
        raise ValueError(f"{path}: the height {y} m is outside the velocity grid")
    x = origin[0] + (lo[0] + np.arange(arr.shape[0])) * dx
    z = origin[2] + (lo[2] + np.arange(arr.shape[2])) * dx
    keep_x = np.ones_like(x, dtype=bool)
    keep_z = np.ones_like(z, dtype=bool)
    if domain is not None:
        (x_lo, _, z_lo), (x_hi, _, z_hi) = domain
        keep_x = (x > x_lo) & (x < x_hi)
        keep_z = (z > z_lo) & (z < z_hi)
    row = -arr[:, j, :, 1][np.ix_(keep_x, keep_z)]
    return x[keep_x], row.mean(axis=1).astype(float)


def poiseuille_summary(case, out_dir):
    frames = capillary_frames(out_dir)
    if not frames:
        raise ValueError(f"{out_dir}: no frames")
    ph = case.physics
    x, v = read_velocity_row(frames[-1][1], ph["y_read"], run_domain(out_dir))
    inside = (x > ph["x0"]) & (x < ph["x1"])
    if inside.sum() < 2:
        raise ValueError(f"{out_dir}: fewer than two cell centres between the walls")
    exact = analytic.poiseuille(x[inside], ph["x0"], ph["x1"], ph["rho"], ph["g"], ph["mu"])
    peak = analytic.expected(case)["poiseuille_peak"]
    return {"profile_error": float(np.max(np.abs(v[inside] - exact)) / peak),
            "peak_speed": float(v[inside].max()),
            "profile": [[float(a), float(b), float(c)] for a, b, c in zip(x[inside], v[inside], exact)]}
