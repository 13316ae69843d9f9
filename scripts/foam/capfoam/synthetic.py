"""Analytic spherical caps written in both solvers' formats, for the metric tests.

A cap of contact angle theta and base radius a on the plate y = 0 is the part above the
plate of the sphere of radius R = a / sin(theta) centred at (0, hc, 0), hc = -R cos(theta).

  write_vdb_cap(path, theta, a, dx)      capillary's format: FloatGrid `surface`, the
                                         sphere's signed distance (negative inside), as
                                         the contact-angle extrapolation continues it
                                         into the solid;
  write_foam_cap(case, work, theta, a)   OpenFOAM's: a work copy of the sessile-drop wedge
                                         case (blockMesh), alpha.water = exact cell fractions
                                         of the sphere (setAlphaField, isoCutCell) and on
                                         the plate patch the exact face fractions
                                         (min(a, r1)^2 - r0^2) / (r1^2 - r0^2) of each
                                         annular face r0 <= r <= r1 — what interFoam's
                                         contact-angle condition writes there.
"""
import math
import subprocess

import numpy as np

from . import foamrun
from .cases import foam_env


def cap_sphere(theta, a):
    R = a / math.sin(math.radians(theta))
    return R, -R * math.cos(math.radians(theta))


def write_vdb_cap(path, theta, a, dx, offset=(3e-5, 0.0, -2e-5)):
    import pyopenvdb as vdb
    R, hc = cap_sphere(theta, a)
    grid = vdb.createLevelSetSphere(radius=R, center=(offset[0], hc + offset[1], offset[2]),
                                    voxelSize=dx, halfWidth=3.0)
    grid.name = "surface"
    vdb.write(str(path), grids=[grid])
    return path


def _patch_face_centres(case_dir, patch):
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
    reader = vtk.vtkOpenFOAMReader()
    reader.SetFileName(str(case_dir / "case.foam"))
    reader.UpdateInformation()
    reader.SetPatchArrayStatus("internalMesh", 0)
    reader.SetPatchArrayStatus("patch/" + patch, 1)
    reader.Update()
    it = reader.GetOutput().NewIterator()
    it.InitTraversal()
    centres = vtk.vtkCellCenters()
    centres.SetInputData(it.GetCurrentDataObject())
    centres.Update()
    return vtk_to_numpy(centres.GetOutput().GetPoints().GetData()).astype(float)


def write_foam_cap(case, work_root, theta, a):
    """-> the OpenFOAM case folder holding the cap at time 0 (case: a sessile-drop wedge Case,
    e.g. Case("sessile-drop", "theta60-wedge"): the face fractions assume annular faces)."""
    env = foam_env()
    R, hc = cap_sphere(theta, a)
    d = foamrun.prepare(case, work_root, params={"contactModel": "fixedValue", "dropRadius": R})
    foamrun.foam_dict_set(d / "system" / "setAlphaFieldDict", "origin", f"(0 {hc!r} 0)", env)
    for app in ("blockMesh", "setAlphaField"):
        subprocess.run([app], cwd=d, env=env, check=True,
                       stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)
    fc = _patch_face_centres(d, "plate")
    dx = case.geometry["openfoam"]["dx"]
    rc = np.hypot(fc[:, 0], fc[:, 2])
    r0, r1 = np.maximum(rc - dx / 2, 0.0), rc + dx / 2
    frac = np.clip((np.minimum(a, r1) ** 2 - r0 ** 2) / (r1 ** 2 - r0 ** 2), 0.0, 1.0)
    values = "nonuniform List<scalar> %d(%s)" % (frac.size, " ".join("%.8g" % f for f in frac))
    foamrun.foam_dict_set(d / "0" / "alpha.water", "boundaryField.plate.value", values, env)
    return d
