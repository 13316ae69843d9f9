"""Metrics of a capillary run's stats.csv (a row per substep) and run.json.

  m = stats_metrics(out_dir)

Every quantity is taken from what the solver wrote; nothing is re-derived from frames.
With n(t) the particle count, V_l(t) the liquid's volume (the particles' region,
`liquid_volume`), V(t) the level set's (`volume`), E(t) the kinetic energy:

  particles_lost       1 − min_t n(t) / n(0)         (particles carry equal mass: the mass lost)
  liquid_volume_drift  max_t |V_l(t) − V_l(0)| / V_l(0)
  level_set_volume_drift  max_t |V(t) − V(0)| / V(0)
  final_liquid_volume_change  V_l(end) / V_l(0) − 1;  final_level_set_volume_change alike
                       (the drifts and changes are NaN for a run that starts empty, a pour)
  kinetic_energy_max, kinetic_energy_final, kinetic_energy_late_over_early
                       the last: the peak of E over the last third of the substeps over
                       its peak over the first two thirds (a relaxing or static drop's
                       energy decays: below 1)
  max_speed_final      |u|max of the last substep;  max_speed_max over the run
  finite               every number in the file is finite (no NaN or Inf)
  fluid_cells_max, band_voxels_mean, band_voxels_max, particle_substeps (Σ_t n(t))
and from run.json: substeps, wall_seconds, threads, the stage seconds.
"""
import csv
import json
import math
import pathlib

import numpy as np


def read_stats(out_dir):
    """stats.csv as {column: numpy array}; dt_limit names the limit that set dt (text)."""
    path = pathlib.Path(out_dir) / "stats.csv"
    with open(path) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise ValueError(f"{path}: no substeps")
    return {k: np.array([float(r[k]) for r in rows]) if k != "dt_limit" else np.array([r[k] for r in rows])
            for k in rows[0]}


def _drift(v):
    return float(np.max(np.abs(v - v[0])) / v[0]) if v[0] else math.nan


def _change(v):
    return float(v[-1] / v[0] - 1) if v[0] else math.nan


def stats_metrics(out_dir):
    s = read_stats(out_dir)
    n, t, E = s["particles"], s["time"], s["kinetic_energy"]
    third = max(1, len(t) // 3)
    early, late = float(E[:-third].max()) if len(t) > third else math.nan, float(E[-third:].max())
    out = {
        "substeps": int(len(t)),
        "end_time": float(t[-1]),
        "particles_initial": int(n[0]),
        "particles_final": int(n[-1]),
        "particles_lost": float(1 - n.min() / n[0]) if n[0] else math.nan,
        "liquid_volume_drift": _drift(s["liquid_volume"]),
        "level_set_volume_drift": _drift(s["volume"]),
        "final_liquid_volume_change": _change(s["liquid_volume"]),
        "final_level_set_volume_change": _change(s["volume"]),
        "kinetic_energy_max": float(E.max()),
        "kinetic_energy_final": float(E[-1]),
        "kinetic_energy_late_over_early": late / early if early > 0 else math.nan,
        "max_speed_final": float(s["max_speed"][-1]),
        "max_speed_max": float(s["max_speed"].max()),
        "finite": bool(all(np.all(np.isfinite(v)) for k, v in s.items() if k != "dt_limit")),
        "fluid_cells_max": int(s["fluid_cells"].max()),
        "fluid_cells_mean": float(s["fluid_cells"].mean()),
        "particle_substeps": int(n.sum()),
    }
    if "band_voxels" in s:
        out["band_voxels_mean"] = float(s["band_voxels"].mean())
        out["band_voxels_max"] = int(s["band_voxels"].max())
    run = pathlib.Path(out_dir) / "run.json"
    if run.is_file():
        doc = json.loads(run.read_text())
        totals = doc.get("totals", {})
        out["wall_seconds"] = totals.get("wall_seconds")
        out["threads"] = doc.get("threads")
        out["stage_seconds"] = totals.get("stage_seconds")
        out["capillary_version"] = doc.get("capillary")
    return out
