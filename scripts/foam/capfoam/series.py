"""Time series of metrics for one side of a case, its summary, and metrics.json.

  series = openfoam_series(case, WORK/<label>/openfoam)       # every written time
  series = capillary_series(case, WORK/<label>/capillary)     # every frame.NNNN.vdb
  write_metrics(case, series, path, wall_seconds=...)

The summary takes the last sample of each metric ("final"), the extrema that matter
(overshoot of a rise, largest spurious speed), the time at which a rise first comes
within 1 % of its final value, the oscillation period (metrics.period of the top
height) and the sliding speed (slope of a line fitted to the downhill centroid position
over the last half of the run); for drops also the mean over the last quarter of the run
(a drop that still rocks about its equilibrium).
"""
import json
import math

import numpy as np

from . import analytic, metrics, readers


def openfoam_series(case, foam_dir, times=None):
    snaps = readers.read_openfoam(foam_dir, times)
    return [metrics.snapshot_metrics(case.kind, s, case.geometry, "openfoam") for s in snaps]


def capillary_series(case, out_dir, fps):
    snaps = readers.read_capillary(out_dir, fps)
    return [metrics.snapshot_metrics(case.kind, s, case.geometry, "capillary") for s in snaps]


def column(series, key):
    return np.array([row.get(key, math.nan) for row in series], dtype=float)


def summarise(case, series):
    if not series:
        return {}
    t = column(series, "time")
    last = {k: v for k, v in series[-1].items() if isinstance(v, (int, float))}
    out = {"final": last, "end_time": float(t[-1]), "samples": len(series)}
    if case.kind == "rise":
        h = column(series, "mean_height")
        out["max_mean_height"] = float(np.nanmax(h))
        out["time_of_max"] = float(t[int(np.nanargmax(h))])
        final = h[-1]
        close = np.nonzero(np.abs(h - final) <= 0.01 * abs(final - h[0]) + 1e-12)[0]
        # first time after which it stays within 1 % of the total rise of the final value
        stay = [i for i in close if np.all(np.abs(h[i:] - final) <= 0.01 * abs(final - h[0]) + 1e-12)]
        out["time_within_1pct"] = float(t[stay[0]]) if stay else math.nan
    if "max_speed" in series[-1]:
        s = column(series, "max_speed")
        out["max_speed_overall"] = float(np.nanmax(s[1:])) if s.size > 1 else float(s[0])
    if case.kind == "sphere":
        if case.physics.get("epsilon"):
            T, n = metrics.period(t, column(series, "height"), skip=0.0)
            out["period"], out["period_crossings"] = T, n
        lp = column(series, "laplace_pressure")
        if np.isfinite(lp).any():
            half = t >= 0.5 * t[-1]
            out["laplace_pressure_mean_2nd_half"] = float(np.nanmean(lp[half]))
    if case.kind == "drop":              # a drop that still rocks: its mean over the last quarter
        late = t >= 0.75 * t[-1]
        out["mean_last_quarter"] = {k: float(np.nanmean(column(series, k)[late]))
                                    for k in ("theta_cap", "theta_wall", "base_cap", "base_wall",
                                              "height", "centroid_height", "theta_front", "theta_back")
                                    if k in series[-1]}
        out["mean_last_quarter"]["from_time"] = float(t[late][0])
    if "downhill_position" in series[-1]:
        x = column(series, "downhill_position")
        half = t >= 0.5 * t[-1]
        if half.sum() >= 2:
            out["sliding_speed"] = float(np.polyfit(t[half], x[half], 1)[0])
        out["slide_distance"] = float(x[-1] - x[0])
    return out


def write_metrics(case, series, path, wall_seconds=None, side="openfoam", note=None):
    doc = {"case": case.name, "variant": case.variant, "side": side,
           "wall_seconds": wall_seconds, "analytic": analytic.expected(case),
           "summary": summarise(case, series), "series": series}
    if note:
        doc["note"] = note
    path.write_text(json.dumps(doc, indent=1, default=float) + "\n")
    return path
