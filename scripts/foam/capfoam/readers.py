"""Snapshots of either solver's output in one form, so one metric code serves both.

A Snapshot holds, at one time, in world coordinates (metres):
  points    (M,3) points on the interface: the 0.5 iso-surface of alpha.water (OpenFOAM)
            or the zero iso-surface of the `surface` level set (capillary);
  centres   (N,3) cell/voxel centres, volumes (N,), fraction (N,) of liquid in [0,1];
  pressure  (N,) or None, speed (N,) or None (|U| per cell).

OpenFOAM output is read with VTK's vtkOpenFOAMReader (python3-vtk9): cell data are
interpolated to points by the reader (boundary values on the patches), and
vtkContourFilter cuts alpha.water = 0.5.  capillary's frame.NNNN.vdb is read with
pyopenvdb: FloatGrid.convertToPolygons(isovalue=0) gives the interface; the liquid
fraction of a voxel comes from the signed distance phi (negative inside) as
    f = clamp(1/2 - phi/dx, 0, 1),
the exact volume fraction of a voxel cut by a plane parallel to a face.
"""
import dataclasses
import pathlib
import re

import numpy as np


@dataclasses.dataclass
class Snapshot:
    time: float
    points: np.ndarray
    centres: np.ndarray
    volumes: np.ndarray
    fraction: np.ndarray
    pressure: np.ndarray = None
    speed: np.ndarray = None


# --- OpenFOAM ------------------------------------------------------------------------

def openfoam_times(case_dir):
    reader = _foam_reader(case_dir)
    tv = reader.GetTimeValues()
    return [tv.GetValue(i) for i in range(tv.GetNumberOfTuples())] if tv else []


def _foam_reader(case_dir):
    import vtk
    vtk.vtkObject.GlobalWarningDisplayOff()   # e.g. "boundaryField axis not found" (a removed patch)
    case_dir = pathlib.Path(case_dir)
    # vtkOpenFOAMReader takes the case folder from a file name inside it; the file need
    # not exist (checked with VTK 9.1), so nothing is written into the case.
    reader = vtk.vtkOpenFOAMReader()
    reader.SetFileName(str(case_dir / "case.foam"))
    reader.SkipZeroTimeOff()
    reader.CreateCellToPointOn()
    reader.DecomposePolyhedraOff()
    reader.UpdateInformation()
    return reader


def read_openfoam(case_dir, times=None):
    """Snapshots of a (reconstructed) OpenFOAM case at `times` (default: every written time)."""
    import vtk
    vtk.vtkObject.GlobalWarningDisplayOff()   # e.g. "boundaryField axis not found" (a removed patch)
    from vtk.util.numpy_support import vtk_to_numpy
    reader = _foam_reader(case_dir)
    all_times = openfoam_times(case_dir)
    snaps, geometry = [], None
    for t in (all_times if times is None else times):
        reader.UpdateTimeStep(t)
        reader.Update()
        mesh = reader.GetOutput().GetBlock(0)          # internalMesh
        if geometry is None:                          # the mesh is static: once
            centres = vtk.vtkCellCenters()
            centres.SetInputData(mesh)
            centres.Update()
            sizes = vtk.vtkCellSizeFilter()
            sizes.SetInputData(mesh)
            sizes.ComputeVertexCountOff(); sizes.ComputeLengthOff(); sizes.ComputeAreaOff()
            sizes.Update()
            geometry = (vtk_to_numpy(centres.GetOutput().GetPoints().GetData()).astype(float),
                        vtk_to_numpy(sizes.GetOutput().GetCellData().GetArray("Volume")).astype(float))
        cd = mesh.GetCellData()
        alpha = vtk_to_numpy(cd.GetArray("alpha.water")).astype(float)
        contour = vtk.vtkContourFilter()
        contour.SetInputData(mesh)
        contour.SetInputArrayToProcess(0, 0, 0, vtk.vtkDataObject.FIELD_ASSOCIATION_POINTS, "alpha.water")
        contour.SetValue(0, 0.5)
        contour.Update()
        pts = contour.GetOutput().GetPoints()
        points = vtk_to_numpy(pts.GetData()).astype(float) if pts else np.zeros((0, 3))
        p = cd.GetArray("p")
        u = cd.GetArray("U")
        snaps.append(Snapshot(
            time=float(t), points=points, centres=geometry[0], volumes=geometry[1],
            fraction=np.clip(alpha, 0.0, 1.0),
            pressure=vtk_to_numpy(p).astype(float) if p else None,
            speed=np.linalg.norm(vtk_to_numpy(u), axis=1) if u else None))
    return snaps


# --- capillary (OpenVDB) -------------------------------------------------------------

FRAME_RE = re.compile(r"frame\.(\d+)\.vdb$")


def capillary_frames(out_dir):
    """[(frame number, path)] of DIR/frame.NNNN.vdb, sorted."""
    frames = []
    for p in pathlib.Path(out_dir).glob("frame.*.vdb"):
        m = FRAME_RE.search(p.name)
        if m:
            frames.append((int(m.group(1)), p))
    return sorted(frames)


def read_vdb(path, time, grid_name="surface", domain=None):
    """One Snapshot from a .vdb file's level set `grid_name` (world units, negative inside).
    domain = (lo, hi): keep only the interface and cells inside that box (capillary's
    fluid SDF continues, mirrored, a few cells beyond the domain walls)."""
    import pyopenvdb as vdb
    grid = vdb.read(str(path), grid_name)
    dx = float(grid.transform.voxelSize()[0])
    verts, tris, quads = grid.convertToPolygons(isovalue=0.0, adaptivity=0.0)
    lo, hi = grid.evalActiveVoxelBoundingBox()
    lo = np.array(lo) - 1
    hi = np.array(hi) + 1
    phi = np.empty(tuple(hi - lo + 1), dtype=np.float32)
    grid.copyToArray(phi, ijk=tuple(int(v) for v in lo))
    frac = np.clip(0.5 - phi / dx, 0.0, 1.0).ravel()
    ijk = np.stack(np.meshgrid(*[np.arange(a, b + 1) for a, b in zip(lo, hi)], indexing="ij"), -1)
    ijk = ijk.reshape(-1, 3)
    keep = frac > 0
    origin = np.array(grid.transform.indexToWorld((0, 0, 0)))
    if domain is not None:
        lo_w, hi_w = (np.asarray(v, dtype=float) for v in domain)
        cen = origin + ijk * dx
        keep &= np.all((cen > lo_w) & (cen < hi_w), axis=1)
        verts = np.asarray(verts, dtype=float).reshape(-1, 3)
        verts = verts[np.all((verts >= lo_w - 1e-9) & (verts <= hi_w + 1e-9), axis=1)]
    # world = indexToWorld(ijk) for the (axis-aligned, uniform) linear transforms capillary writes
    centres = origin + ijk[keep] * dx
    pressure = None
    try:                                           # optional: a `pressure` FloatGrid on the same
        pgrid = vdb.read(str(path), "pressure")    # index space, if the solver writes one
    except Exception:  # noqa: BLE001 — no such grid in this file
        pgrid = None
    if pgrid is not None:
        parr = np.zeros(phi.shape, dtype=np.float32)
        pgrid.copyToArray(parr, ijk=tuple(int(v) for v in lo))
        pressure = parr.ravel()[keep].astype(float)
    return Snapshot(time=float(time), points=np.asarray(verts, dtype=float), centres=centres,
                    volumes=np.full(centres.shape[0], dx ** 3), fraction=frac[keep],
                    pressure=pressure)


def run_domain(out_dir):
    """(min, max) of the domain in DIR/run.json's resolved scene, or None without one."""
    import json
    import yaml
    run = pathlib.Path(out_dir) / "run.json"
    if not run.is_file():
        return None
    scene = json.loads(run.read_text()).get("scene") or {}
    scene = yaml.safe_load(scene) if isinstance(scene, str) else scene
    d = (scene or {}).get("domain")
    return (d["min"], d["max"]) if d else None


def read_capillary(out_dir, fps):
    """Snapshots of capillary's DIR/frame.NNNN.vdb; frame N is at time N/fps. The frames
    hold no velocities, so `speed` is stats.csv's max_speed of the frame's last substep
    (one value), when DIR/stats.csv is there."""
    domain = run_domain(out_dir)           # the scene as run: crop to its domain
    snaps = [read_vdb(p, n / fps, domain=domain) for n, p in capillary_frames(out_dir)]
    stats = pathlib.Path(out_dir) / "stats.csv"
    if stats.is_file():
        import csv
        with open(stats) as f:
            rows = [(float(r["time"]), float(r["max_speed"])) for r in csv.DictReader(f)]
        for s in snaps:
            before = [v for t, v in rows if t <= s.time * (1 + 1e-9)]
            if before:
                s.speed = np.array([before[-1]])
    return snaps
