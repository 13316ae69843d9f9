"""Time series of metrics for one side of a case, its summary, and metrics.json.

  series = openfoam_series(case, WORK/<label>/openfoam)       # every written time
  series = capillary_series(case, WORK/<label>/capillary)     # every frame.NNNN.vdb
  write_metrics(case, series, path, wall_seconds=...)

The summary takes the last sample of each metric ("final"), the extrema that matter
(overshoot of a rise, largest spurious speed), the time at which a rise first comes
within 1 % of its final value, the oscillation period (metrics.period of the
l = 2 amplitude p2_amplitude) and the sliding speed (slope of a line fitted to the downhill centroid position
over the last fifth of the run) and acceleration (a parabola over the second half); for drops also the time mean over whole periods of the
height's oscillation in the second half, for a rise of the mean column height's (a drop or column that still rocks about its equilibrium:
"mean_last_quarter" names it for the table; from_time/to_time say which span).
"""
import json
import math

import numpy as np

from . import analytic, metrics, readers


class Series(list):
    """Rows of metrics (one per time) plus `profile`, the interface of the last time as
    2-D points (metrics.shape_profile), for shape plots."""
    profile = None


def _series(case, snaps, side):
    rows = Series(metrics.snapshot_metrics(case.kind, s, case.geometry, side, case.physics) for s in snaps)
    if snaps:
        u, v = metrics.shape_profile(case.kind, snaps[-1], case.geometry, side, physics=case.physics)
        rows.profile = {"time": snaps[-1].time, "u": u, "v": v}
    return rows


def openfoam_series(case, foam_dir, times=None):
    return _series(case, readers.read_openfoam(foam_dir, times), "openfoam")


def capillary_series(case, out_dir, fps):
    return _series(case, readers.read_capillary(out_dir, fps), "capillary")


def column(series, key):
    return np.array([row.get(key, math.nan) for row in series], dtype=float)


def whole_periods(t, s):
    """(t0, t1) spanning whole oscillation periods of s in the second half of the run
    (between zero crossings of s - mean an even number of half-periods apart), or the
    last quarter when s does not oscillate there."""
    half = (t >= 0.5 * t[-1]) & np.isfinite(s)
    if half.sum() < 4:
        return float(0.75 * t[-1]), float(t[-1])
    th, sh = t[half], s[half] - s[half].mean()
    idx = np.nonzero(np.sign(sh[:-1]) * np.sign(sh[1:]) < 0)[0]
    if idx.size >= 3:
        k = idx.size - 1 if (idx.size - 1) % 2 == 0 else idx.size - 2
        return float(th[idx[-1 - k]]), float(th[idx[-1]])
    return float(0.75 * t[-1]), float(t[-1])


def _time_mean(t, v):
    ok = np.isfinite(v)
    if ok.sum() < 2:
        return float(v[ok][0]) if ok.any() else math.nan
    return float(np.trapz(v[ok], t[ok]) / (t[ok][-1] - t[ok][0]))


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
        # a column that still rocks about its height: the time mean over whole periods of
        # its oscillation in the second half, as a drop's
        keys = [k for k in ("mean_height", "mean_surface_height", "meniscus_centre_height", "contact_line_height", "theta_wall",
                            "reservoir_level") if k in series[-1]]
        t0, t1 = whole_periods(t, h)
        late = (t >= t0) & (t <= t1)
        out["mean_last_quarter"] = {k: _time_mean(t[late], column(series, k)[late]) for k in keys}
        out["mean_last_quarter"].update(from_time=float(t0), to_time=float(t1))
    if case.kind == "puddle":              # the time mean of the last 40%; the angle it implies
        from . import ridge
        ph, dx = case.physics, case.geometry["capillary"]["dx"]
        lc = math.sqrt(ph["sigma"] / (ph["rho"] * ph["g"]))
        late = t >= 0.6 * t[-1]
        top = float(np.nanmean(column(series, "top")[late]))
        area = series[0]["half_area"]
        reach = 0.5 * ph["half_width"] - 0.25 * dx
        cols = (np.arange(int(reach / dx) + 1) + 0.5) * dx
        cols = cols[cols <= reach]
        x, y, _ = ridge.ridge_of_area(ph["theta"], area, lc)
        out["puddle"] = {"top": top, "ridge_top": ridge.mean_height_over(x, y, cols), "half_area": area,
                         "flat_top": ridge.flat_top_height(ph["theta"], lc),
                         "angle_under_load": ridge.angle_under_load(ph["theta"], area, cols, top, lc)}
    if case.kind == "slot":                # the time mean over the second half
        half = t >= 0.5 * t[-1]
        out["mean_second_half"] = {k: float(np.nanmean(column(series, k)[half]))
                                   for k in ("apparent_angle", "arc_radius", "pressure", "pressure_angle")
                                   if k in series[-1]}
    if "max_speed" in series[-1]:
        s = column(series, "max_speed")
        out["max_speed_overall"] = float(np.nanmax(s[1:])) if s.size > 1 else float(s[0])
    if case.kind == "sphere":
        a2 = column(series, "p2_amplitude")
        if np.isfinite(a2).any():
            out["max_abs_p2_amplitude"] = float(np.nanmax(np.abs(a2)))
        if case.physics.get("epsilon"):
            a2 = column(series, "p2_amplitude")
            T, n = metrics.period(t, a2, skip=0.0)
            out["period_zero_crossings"], out["period_crossings"] = T, n
            out["period"] = metrics.period_fit(t, a2)
            if case.physics.get("mu"):                  # a viscous drop: its decay rate too
                out["decay_rate"], out["damped_omega"] = metrics.damped_fit(t, a2, 2 * math.pi / out["period"])
        lp = column(series, "laplace_pressure")
        if np.isfinite(lp).any():
            half = t >= 0.5 * t[-1]
            out["laplace_pressure_mean_2nd_half"] = float(np.nanmean(lp[half]))
    if case.kind == "drop":              # a drop that still rocks about its equilibrium
        keys = [k for k in ("theta_cap", "theta_wall", "base_cap", "base_wall", "height",
                            "centroid_height", "theta_front", "theta_back") if k in series[-1]]
        t0, t1 = whole_periods(t, column(series, "height"))
        late = (t >= t0) & (t <= t1)
        out["mean_last_quarter"] = {k: _time_mean(t[late], column(series, k)[late]) for k in keys}
        out["mean_last_quarter"].update(from_time=float(t0), to_time=float(t1))
    if "downhill_position" in series[-1]:
        x = column(series, "downhill_position")
        ok = np.isfinite(x)
        last = ok & (t >= 0.8 * t[-1])
        if last.sum() >= 2:                          # speed at the end: line over the last fifth
            out["sliding_speed"] = float(np.polyfit(t[last], x[last], 1)[0])
        late = ok & (t >= 0.5 * t[-1])
        if late.sum() >= 3:                          # x = x0 + v t + a t^2 / 2 over the second half
            out["sliding_acceleration"] = float(2.0 * np.polyfit(t[late], x[late], 2)[0])
        if ok.any():
            out["slide_distance"] = float(x[ok][-1] - x[ok][0])
    return out


def write_metrics(case, series, path, wall_seconds=None, side="openfoam", note=None, cpu_seconds=None):
    doc = {"case": case.name, "variant": case.variant, "side": side,
           "wall_seconds": wall_seconds, "cpu_seconds": cpu_seconds, "analytic": analytic.expected(case),
           "summary": summarise(case, series), "series": list(series),
           "final_profile": getattr(series, "profile", None)}
    if note:
        doc["note"] = note
    path.write_text(json.dumps(doc, indent=1, default=float) + "\n")
    return path
