"""Metrics of one Snapshot (readers.py) and of a time series — one code for both solvers.

Frame.  A plane (point p0, unit normal n into the liquid side) is the wall, or for a
free drop its symmetry plane.  A point x has height h = (x - p0).n above it and in-plane
offset q = x - p0 - h n; r = |q - c| is its distance from the drop's axis through c (the
case's axis for an axisymmetric mesh, else the liquid centroid projected on the plane).
The interface becomes a profile r(h).

1. Spherical cap fit.  A sphere of radius R centred on the axis at height hc:
       r^2 + (h - hc)^2 = R^2   <=>   r^2 + h^2 = 2 hc h + k,   k = R^2 - hc^2,
   linear least squares in (hc, k).  Then
       cos(theta) = -hc / R,  base radius a = sqrt(R^2 - hc^2),  height H = R + hc.
2. Near-wall slope.  Interface points within `band` (geometry "near_wall_band" in metres,
   default 3 cells; 0.3 mm for 1 mm drops recovers cap angles within ~1 deg from a VOF
   field at 40 um and from a level set at 100 um) of the contact line in the (r, h) plane, in an optional azimuth sector; fit r = a0 + a1 h + a2 h^2.  On a cap r(h) = sqrt(R^2 - (h - hc)^2),
   dr/dh(0) = hc / a = -cot(theta), so
       theta_wall = atan2(1, -a1),  base radius a_wall = a0.
   (Liquid on the small-r side; theta measured through the liquid.)
   Also the mean h of the points within 1.5 cells of the axis (axis_height: a free drop's
   polar radius) and the mean r of those within 1.5 cells of the plane (plane_radius: the
   equatorial radius), and deformation = axis_height - plane_radius.  For a free drop
   the l = 2 amplitude: least squares rho = a0 + a2 P2(cos phi) over the interface in
   polar coordinates about the frame's centre (rho^2 = r^2 + h^2, cos phi = h / rho),
   p2_amplitude = a2 / a0 (= epsilon of r = R (1 + epsilon P2)).
3. Volume V = s * sum(f_i V_i) (s: 2 pi / sin(wedge angle) for a wedge, x2 per symmetry
   plane), centroid x_c = sum(f_i V_i x_i) / sum(f_i V_i) with its component normal to
   each symmetry plane ("mirror_normals") removed; height of the top H_top = max h.
   A free drop meshed whole measures from the plane through x_c ("plane_through_centroid").
4. Laplace pressure dp = <p> over cells with f > 0.999 within R_eq/2 of the centroid
   minus <p> over cells with f < 0.001 farther than 1.5 R_eq (0 when there are none: a
   free-surface solver's air is at p = 0); R_eq from V.
5. Rise in a slot: mean column height above the reservoir's level y0 (the column's base,
   OpenFOAM's inlet; for a closed reservoir the level of zero hydrostatic pressure,
   reservoir_level)
       h_mean = sum_{cells in column, y > y0} f_i V_i / A      (A the column's cross-section);
   Jurin's law predicts h_mean exactly in 2-D.  Meniscus heights are above y0 too; the
   mean_surface_height is the interface's mean height over the column (its points
   binned a cell wide in x), the same mean read from the surface, which a column whose
   width is not whole cells reads without the cut cells at the plate.
7. Meniscus in a slot without gravity: the interface points of the half slot
   0 <= x <= w/2 (x = 0 the symmetry plane) are fitted, in least squares over R with h0
   eliminated, by the arc h(x) = h0 + R - sqrt(R^2 - x^2); Young and Laplace give
   R = (w/2) / cos(theta), so the apparent angle is acos((w/2) / R).  The liquid's
   pressure at rest is p = -sigma / R: the pressure's angle is acos(-p (w/2) / sigma),
   p the mean over the cells within 0.3 w/2 of geometry's "pressure_probe" point.
8. A puddle (a 2-D ridge pressed flat by gravity, ridge.py): the top is the mean height
   of the interface points above the plate short of x_top = w/4 - dx/4 (w/2 = physics
   "half_width", the ridge's initial half-width; x = 0 its symmetry plane); the half
   cross-section is the level set's volume above the plate at the first frame over the
   slot's depth. series.py reads the angle the edge holds from the time-mean top.
6. Period of a signal s(t): the zero crossings of s - mean(s) (linear interpolation);
   period = 2 * mean spacing of consecutive crossings.  6b: the period of the best
   least-squares sinusoid (robust to noise and to an offset mean).  6c: a damped sinusoid's decay
   rate and frequency (a viscous drop's mode).
"""
import math

import numpy as np


def _unit(v):
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


def volume_and_centroid(snap, volume_scale=1.0, wall=None):
    """wall = (p0, n, dx): count only the part of each cell above the wall plane,
    clamp(1/2 + h/dx, 0, 1) (a level set continues into the solid; a mesh ends at it)."""
    w = snap.fraction * snap.volumes
    if wall is not None:
        p0, n, dx = wall
        w = w * np.clip(0.5 + ((snap.centres - p0) @ n) / dx, 0.0, 1.0)
    total = w.sum()
    centroid = (w[:, None] * snap.centres).sum(0) / total if total > 0 else np.full(3, np.nan)
    return float(total * volume_scale), centroid


def profile(points, wall_point, wall_normal, axis_foot):
    """(r, h, q) of interface points: distance from the axis, height above the plane, offset."""
    n = _unit(wall_normal)
    rel = np.asarray(points) - np.asarray(wall_point, dtype=float)
    h = rel @ n
    q = rel - h[:, None] * n - (np.asarray(axis_foot, dtype=float) - np.asarray(wall_point, dtype=float))
    q = q - (q @ n)[:, None] * n
    return np.linalg.norm(q, axis=1), h, q


def cap_fit(r, h, h_min=0.0):
    """Step 1. Returns dict(theta_cap [deg], R, hc, base_cap, height_cap) or NaNs."""
    sel = h >= h_min
    if sel.sum() < 3:
        return dict(theta_cap=math.nan, R=math.nan, hc=math.nan, base_cap=math.nan, height_cap=math.nan)
    A = np.column_stack([2 * h[sel], np.ones(sel.sum())])
    b = r[sel] ** 2 + h[sel] ** 2
    (hc, k), *_ = np.linalg.lstsq(A, b, rcond=None)
    R = math.sqrt(max(k + hc * hc, 0.0))
    theta = math.degrees(math.acos(max(-1.0, min(1.0, -hc / R)))) if R > 0 else math.nan
    return dict(theta_cap=theta, R=R, hc=float(hc), base_cap=math.sqrt(max(R * R - hc * hc, 0.0)),
                height_cap=R + hc)


def near_wall_angle(r, h, band, sector=None):
    """Step 2. sector: boolean mask of points to use (e.g. one azimuth range). -> (theta, a0).

    The points used lie within `band` of the contact line, measured in the (r, h) plane
    (so a flat, small-angle cap is not fitted over its whole height): a first pass takes
    the contact line at the median r of the points with h < band/4."""
    sel = (h >= 0) & np.isfinite(r)
    if sector is not None:
        sel &= sector
    foot = sel & (h <= 0.25 * band)
    if foot.sum() < 1:
        return math.nan, math.nan
    a_est = float(np.median(r[foot]))
    sel &= np.hypot(r - a_est, h) <= band
    if sel.sum() < 3 or np.ptp(h[sel]) < 1e-3 * band:
        return math.nan, math.nan
    deg = 2 if sel.sum() >= 6 and np.unique(np.round(h[sel] / band, 3)).size >= 4 else 1
    coeffs = np.polyfit(h[sel], r[sel], deg)          # highest power first
    a1, a0 = coeffs[-2], coeffs[-1]
    return math.degrees(math.atan2(1.0, -a1)), float(a0)


def drop_metrics(snap, geom, side):
    """Steps 1-3 (and 4 when pressure is there) for a drop on a wall or a free drop."""
    g = {**geom, **geom.get(side, {})}
    n = _unit(g["wall_normal"])
    p0 = np.asarray(g["wall_point"], dtype=float)
    dx = g["dx"]
    on_wall = not g.get("plane_through_centroid")   # a free drop meshed whole has no wall
    V, c = volume_and_centroid(snap, g.get("volume_scale", 1.0), (p0, n, dx) if on_wall else None)
    for m in g.get("mirror_normals", []):           # half/quarter meshes: the full drop's centroid
        m = _unit(m)
        c = c - ((c - p0) @ m) * m
    if g.get("plane_through_centroid"):             # a free drop: its own mid-plane
        p0 = c.copy()
    if g.get("axisymmetric"):
        foot = np.asarray(g["axis_point"], dtype=float)
    else:
        foot = c - ((c - p0) @ n) * n
    r, h, q = profile(snap.points, p0, n, foot)
    above = h >= -1e-9 * dx                          # the interface continued into a solid is not
    r, h, q = r[above], h[above], q[above]           # interface
    out = dict(time=snap.time, volume=V, centroid=[float(v) for v in c],
               centroid_height=float((c - p0) @ n),
               height=float(h.max()) if h.size else math.nan,
               max_radius=float(r.max()) if r.size else math.nan)
    out.update(cap_fit(r, h, h_min=g.get("cap_fit_min_height_cells", 0.0) * dx))
    band = g.get("near_wall_band") or 3.0 * dx
    out["theta_wall"], out["base_wall"] = near_wall_angle(r, h, band)
    if r.size:                                       # where the profile meets the axis and the plane
        on_axis, on_plane = r <= 1.5 * dx, h <= 1.5 * dx
        out["axis_height"] = float(h[on_axis].mean()) if on_axis.any() else math.nan
        out["plane_radius"] = float(r[on_plane].mean()) if on_plane.any() else math.nan
        out["deformation"] = out["axis_height"] - out["plane_radius"]
    if r.size >= 3:                                  # Legendre fit about the frame's centre
        rho = np.hypot(r, h)
        mu = h / np.maximum(rho, 1e-300)
        A = np.column_stack([np.ones_like(rho), 0.5 * (3 * mu * mu - 1)])
        (a0, a2), *_ = np.linalg.lstsq(A, rho, rcond=None)
        out["p2_amplitude"] = float(a2 / a0)
    if "downhill" in g and r.size:                   # inclined plate: front and back of the drop
        d = _unit(g["downhill"])
        cosang = (q @ d) / np.maximum(r, 1e-300)
        half = math.cos(math.radians(g.get("sector_half_degrees", 30.0)))
        out["theta_front"], out["front_wall"] = near_wall_angle(r, h, band, cosang >= half)
        out["theta_back"], out["back_wall"] = near_wall_angle(r, h, band, cosang <= -half)
        out["downhill_position"] = float((c - p0) @ d)
    if snap.speed is not None:
        out["max_speed"] = float(snap.speed.max())
    if snap.pressure is not None:
        out["laplace_pressure"] = laplace_pressure(snap, c, V)
    return out


def laplace_pressure(snap, centroid, volume):
    """Step 4."""
    R_eq = (3.0 * volume / (4.0 * math.pi)) ** (1.0 / 3.0)
    d = np.linalg.norm(snap.centres - centroid, axis=1)
    inside = (snap.fraction > 0.999) & (d < 0.5 * R_eq)
    outside = (snap.fraction < 0.001) & (d > 1.5 * R_eq)
    if not inside.any():
        return math.nan
    # a free-surface solver (capillary) has no air cells: its air is at p = 0
    p_out = snap.pressure[outside].mean() if outside.any() else 0.0
    return float(snap.pressure[inside].mean() - p_out)


def reservoir_probe_cells(snap, g):
    """The liquid cells (f > 0.999) in geometry's "reservoir_probe" box [min, max], as a
    boolean mask over snap's cells; None where the case has no probe."""
    probe = g.get("reservoir_probe")
    if probe is None:
        return None
    lo, hi = (np.asarray(v, dtype=float) for v in probe)
    return np.all((snap.centres >= lo) & (snap.centres <= hi), axis=1) & (snap.fraction > 0.999)


def reservoir_level(snap, g, physics):
    """y0 of step 5: the level at which the liquid's pressure is zero.  OpenFOAM's slot
    has it by its inlet's boundary condition (p_rgh = 0 at y = column_min's y); a closed
    reservoir (capillary's) has it where its hydrostatic pressure extrapolates to zero,
    y0 = <y + p / (rho g)> over the liquid cells (f > 0.999) in geometry's
    "reservoir_probe" box [min, max] — its far-field flat level, whatever its menisci.
    With geometry's "reservoir_surface_x" [x0, x1] instead, y0 is the mean height of the
    interface points over that x range: the reservoir's free surface where it is flat
    (far from the plates), read geometrically as the column is.
    None where there is neither."""
    if "reservoir_surface_x" in g:
        x0, x1 = g["reservoir_surface_x"]
        P = snap.points
        flat = P[(P[:, 0] >= x0) & (P[:, 0] <= x1)] if P.size else P
        return float(flat[:, 1].mean()) if flat.size else math.nan
    sel = reservoir_probe_cells(snap, g)
    if sel is None:
        return None
    if snap.pressure is None:
        raise ValueError("reservoir_probe needs the frames' pressure grid")
    if not sel.any():
        return math.nan
    rho_g = physics["rho"] * physics["g"]
    return float(np.mean(snap.centres[sel, 1] + snap.pressure[sel] / rho_g))


def rise_metrics(snap, geom, side, physics=None):
    """Step 5, plus the meniscus's centre and wall heights and the near-wall angle; the
    column's x range spans the slot between two plates, or with geometry's
    "symmetry_at_column_min_x" half of it, from the plane midway to the plate.  With
    a reservoir probe (reservoir_level) the column, from column_min's y up, is full of
    liquid below y0: h_mean = (its liquid volume) / A - (y0 - column_min's y)."""
    g = {**geom, **geom.get(side, {})}
    lo = np.asarray(g["column_min"], dtype=float)
    hi = np.asarray(g["column_max"], dtype=float)
    level = reservoir_level(snap, g, physics or {})
    y0 = lo[1] if level is None else level
    inside = np.all((snap.centres >= lo) & (snap.centres <= hi), axis=1)
    area = (hi[0] - lo[0]) * (hi[2] - lo[2])
    out = dict(time=snap.time,
               mean_height=float((snap.fraction * snap.volumes)[inside].sum() / area - (y0 - lo[1])))
    if level is not None:
        out["reservoir_level"] = level
    x0, x1 = lo[0], hi[0]
    P = snap.points
    P = P[(P[:, 0] >= x0) & (P[:, 0] <= x1) & (P[:, 1] >= lo[1])] if P.size else P
    if P.size:
        dx = g["dx"]
        if g.get("symmetry_at_column_min_x"):   # half a slot: x0 is the plane midway
            wall_dist = x1 - P[:, 0]
            centre = wall_dist >= (x1 - x0) - dx
        else:
            wall_dist = np.minimum(P[:, 0] - x0, x1 - P[:, 0])
            centre = wall_dist >= (x1 - x0) / 2 - dx
        # the meniscus's mean height over the column: the interface points binned in x
        # (a cell wide), each bin's mean height, averaged over the bins; = the mean column
        # height of Jurin's law when the column is full below its surface, and free of
        # the cells a plate face cuts (at 5 cells across a slot the half gap is 2.5 cells)
        bins = np.minimum(((P[:, 0] - x0) / dx).astype(int), max(int(math.ceil((x1 - x0) / dx)) - 1, 0))
        means = [P[bins == b, 1].mean() for b in np.unique(bins)]
        out["mean_surface_height"] = float(np.mean(means) - y0)
        out["meniscus_centre_height"] = float(P[centre, 1].mean() - y0) if centre.any() else math.nan
        at_wall = wall_dist <= 0.5 * dx
        out["contact_line_height"] = float(P[at_wall, 1].mean() - y0) if at_wall.any() else math.nan
        # the plates as walls: h = distance from the plate, r = y (liquid below)
        out["theta_wall"], _ = near_wall_angle(P[:, 1], wall_dist, g.get("near_wall_band") or 3.0 * dx)
    if snap.speed is not None:
        out["max_speed"] = float(snap.speed.max())
    return out


def period(t, s, skip=0.0):
    """Step 6 on samples after time `skip`. -> (period, number of crossings)."""
    t = np.asarray(t, dtype=float)
    s = np.asarray(s, dtype=float)
    keep = (t >= skip) & np.isfinite(s)
    t, s = t[keep], s[keep]
    if t.size < 4:
        return math.nan, 0
    s = s - s.mean()
    idx = np.nonzero(np.sign(s[:-1]) * np.sign(s[1:]) < 0)[0]
    crossings = t[idx] - s[idx] * (t[idx + 1] - t[idx]) / (s[idx + 1] - s[idx])
    if crossings.size < 3:
        return math.nan, int(crossings.size)
    return float(2.0 * np.diff(crossings).mean()), int(crossings.size)


def period_fit(t, s, skip=0.0, n_omega=4000):
    """Step 6b: the period of the sinusoid that best fits s(t) in least squares,
    s ~ m + A cos(w t) + B sin(w t), scanning w over 1.5 ... N/2 cycles of the span —
    robust where zero crossings are not (a noisy or offset signal). -> period or NaN."""
    t = np.asarray(t, dtype=float)
    s = np.asarray(s, dtype=float)
    keep = (t >= skip) & np.isfinite(s)
    t, s = t[keep], s[keep]
    if t.size < 8:
        return math.nan
    span = t[-1] - t[0]
    omegas = 2 * math.pi * np.linspace(1.5 / span, 0.5 * t.size / span, n_omega)
    best, best_res = math.nan, math.inf
    for w in omegas:
        A = np.column_stack([np.ones_like(t), np.cos(w * t), np.sin(w * t)])
        _, res, *_ = np.linalg.lstsq(A, s, rcond=None)
        r = float(res[0]) if res.size else math.inf
        if r < best_res:
            best, best_res = w, r
    return 2 * math.pi / best


def arc_radius(x, h, x_max):
    """Step 7's least-squares arc radius (a scan over R from x_max up)."""
    x, h = np.asarray(x, dtype=float), np.asarray(h, dtype=float)
    radii = x_max * 1.001 * 1.0005 ** np.arange(int(math.log(100 / 1.001) / math.log(1.0005)))
    f = radii[:, None] - np.sqrt(radii[:, None] ** 2 - x[None, :] ** 2)
    resid = h[None, :] - f
    resid -= resid.mean(axis=1, keepdims=True)
    return float(radii[np.argmin((resid ** 2).sum(axis=1))])


def slot_metrics(snap, geom, side, physics):
    """Step 7."""
    g = {**geom, **geom.get(side, {})}
    half, sigma = 0.5 * physics["gap"], physics["sigma"]
    P = snap.points
    P = P[(P[:, 0] >= 0) & (P[:, 0] <= half)] if P.size else P
    out = dict(time=snap.time)
    if P.shape[0] >= 3:
        R = arc_radius(P[:, 0], P[:, 1], half)
        out.update(arc_radius=R, apparent_angle=math.degrees(math.acos(min(1.0, half / R))))
    if snap.pressure is not None:
        probe = np.asarray(g["pressure_probe"], dtype=float)
        near = (np.linalg.norm(snap.centres - probe, axis=1) < 0.3 * half) & (snap.fraction > 0.999)
        if near.any():
            p = float(snap.pressure[near].mean())
            out.update(pressure=p, pressure_angle=math.degrees(math.acos(max(-1.0, min(1.0, -p * half / sigma)))))
    return out


def puddle_metrics(snap, geom, side, physics):
    """Step 8."""
    g = {**geom, **geom.get(side, {})}
    dx = g["dx"]
    reach = 0.5 * physics["half_width"] - 0.25 * dx
    P = snap.points
    top = P[(P[:, 0] >= 0) & (P[:, 0] < reach) & (P[:, 1] > 0)] if P.size else P
    V, _ = volume_and_centroid(snap, 1.0, (np.zeros(3), np.array([0.0, 1.0, 0.0]), dx))
    return dict(time=snap.time, top=float(top[:, 1].mean()) if top.size else math.nan,
                half_area=V / physics["depth"])


def damped_fit(t, s, omega_guess, n_omega=201, n_gamma=161):
    """Step 6c: the (decay rate, angular frequency) of the damped sinusoid
    s ~ m + e^(-gamma t) (A cos(w t) + B sin(w t)) closest to s(t) in least squares, w
    scanned over 0.8 ... 1.2 omega_guess and gamma over 0 ... 0.8 omega_guess (the rest
    linear). -> (gamma, w), NaNs when there are too few samples."""
    t = np.asarray(t, dtype=float)
    s = np.asarray(s, dtype=float)
    keep = np.isfinite(s)
    t, s = t[keep] - t[keep][0], s[keep]
    if t.size < 8 or not math.isfinite(omega_guess):
        return math.nan, math.nan
    best, best_res = (math.nan, math.nan), math.inf
    for w in omega_guess * np.linspace(0.8, 1.2, n_omega):
        for g in omega_guess * np.linspace(0.0, 0.8, n_gamma):
            e = np.exp(-g * t)
            A = np.column_stack([np.ones_like(t), e * np.cos(w * t), e * np.sin(w * t)])
            _, res, *_ = np.linalg.lstsq(A, s, rcond=None)
            r = float(res[0]) if res.size else math.inf
            if r < best_res:
                best, best_res = (float(g), float(w)), r
    return best


def snapshot_metrics(kind, snap, geom, side, physics=None):
    if kind == "puddle":
        return puddle_metrics(snap, geom, side, physics)
    if kind == "slot":
        return slot_metrics(snap, geom, side, physics)
    return rise_metrics(snap, geom, side, physics) if kind == "rise" else drop_metrics(snap, geom, side)


def shape_profile(kind, snap, geom, side, max_points=3000, physics=None):
    """The interface as 2-D points for shape plots: (r, h) of a drop (as steps 1-2 see it;
    on an inclined plate the slice through the axis along the slope, downhill positive),
    (x, y - y0) of a meniscus."""
    g = {**geom, **geom.get(side, {})}
    if kind in ("slot", "puddle"):                   # a side view of the 2-D section
        P = snap.points
        P = P[(P[:, 0] >= 0) & (P[:, 1] >= 0)]
        u, v = P[:, 0], P[:, 1]
    elif kind == "rise":
        lo = np.asarray(g["column_min"], dtype=float)
        hi = np.asarray(g["column_max"], dtype=float)
        P = snap.points
        P = P[(P[:, 0] >= lo[0]) & (P[:, 0] <= hi[0]) & (P[:, 1] >= lo[1])]
        level = reservoir_level(snap, g, physics or {})
        u, v = P[:, 0] - lo[0], P[:, 1] - (lo[1] if level is None else level)
    else:
        n = _unit(g["wall_normal"])
        p0 = np.asarray(g["wall_point"], dtype=float)
        V, c = volume_and_centroid(snap, g.get("volume_scale", 1.0))
        for m in g.get("mirror_normals", []):
            m = _unit(m)
            c = c - ((c - p0) @ m) * m
        if g.get("plane_through_centroid"):
            p0 = c.copy()
        foot = np.asarray(g["axis_point"], dtype=float) if g.get("axisymmetric") else c - ((c - p0) @ n) * n
        u, v, q = profile(snap.points, p0, n, foot)
        keep = v >= 0
        if "downhill" in g:                          # a side view: the slice through the axis
            d = _unit(g["downhill"])                 # along the slope, downhill positive
            u = q @ d
            keep &= np.abs(q @ np.cross(n, d)) <= g["dx"]
        u, v = u[keep], v[keep]
    if u.size > max_points:
        idx = np.linspace(0, u.size - 1, max_points).astype(int)
        u, v = u[idx], v[idx]
    return [float(x) for x in u], [float(x) for x in v]
