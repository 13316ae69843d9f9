"""capfoam — OpenFOAM interFoam cross-check tooling for capillary.

Modules, one idea each:
  cases     case.json descriptions, variants, work folders, the OpenFOAM environment
  foamrun   copy a case to a work folder, apply parameters, run its Allrun
  readers   snapshots from OpenFOAM output (vtkOpenFOAMReader) and from capillary's
            frame.NNNN.vdb (pyopenvdb): interface points + cell fractions
  metrics   the metrics of one snapshot and of a time series (same code for both solvers)
  analytic  the analytic answers (Jurin, spherical cap, Laplace, Rayleigh)
  report    Markdown table + PNG plots of a comparison
Run the commands next to this package (run_openfoam.py, run_capillary.py, metrics.py,
compare.py) with the system /usr/bin/python3.
"""
