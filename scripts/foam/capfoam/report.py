"""The comparison report: a Markdown table per case and PNG plots.

  write_report(entries, report_dir) -> report_dir/README.md

An entry is one case+variant: {"case": Case, "openfoam": metrics doc or None,
"capillary": metrics doc or None, "capillary_status": why capillary's side is missing}.
Per entry the table has a row per metric (analytic | OpenFOAM | capillary, with each
solver's difference from the analytic answer) and a row of wall times; the plots are the
metrics against time (OpenFOAM, capillary, the analytic answer as a line) and the last
shapes overlaid (with the analytic cap / sphere / Jurin level).
"""
import math
import pathlib

import numpy as np

# (label, unit, scale, where in a metrics doc, analytic key) per kind
#   where: ("final", key) | ("late", key) = time mean over whole oscillation periods late in
#   the run (series.whole_periods) | ("summary", key)
TABLE = {
    "rise": [
        ("mean column height", "mm", 1e3, ("final", "mean_height"), "mean_height"),
        ("mean column height, late mean", "mm", 1e3, ("late", "mean_height"), "mean_height"),
        ("highest mean height (overshoot)", "mm", 1e3, ("summary", "max_mean_height"), None),
        ("time of the highest", "s", 1, ("summary", "time_of_max"), None),
        ("time to stay within 1 % of final", "s", 1, ("summary", "time_within_1pct"), None),
        ("meniscus centre height", "mm", 1e3, ("final", "meniscus_centre_height"), None),
        ("contact-line height", "mm", 1e3, ("final", "contact_line_height"), None),
        ("near-wall angle", "deg", 1, ("final", "theta_wall"), None),
        ("reservoir level (zero hydrostatic pressure), closed reservoir", "mm", 1e3, ("final", "reservoir_level"), None),
        ("largest speed, final", "m/s", 1, ("final", "max_speed"), None),
    ],
    "drop": [
        ("angle, cap fit", "deg", 1, ("final", "theta_cap"), "theta_cap"),
        ("angle, cap fit, late mean", "deg", 1, ("late", "theta_cap"), "theta_cap"),
        ("angle, near-wall slope", "deg", 1, ("final", "theta_wall"), "theta_wall"),
        ("angle, near-wall, late mean", "deg", 1, ("late", "theta_wall"), "theta_wall"),
        ("base radius, cap fit", "mm", 1e3, ("final", "base_cap"), "base_cap"),
        ("base radius, late mean", "mm", 1e3, ("late", "base_cap"), "base_cap"),
        ("height", "mm", 1e3, ("final", "height"), "height"),
        ("height, late mean", "mm", 1e3, ("late", "height"), "height"),
        ("centroid height", "mm", 1e3, ("final", "centroid_height"), "centroid_height"),
        ("volume", "mm^3", 1e9, ("final", "volume"), "volume"),
        ("front (downhill) angle", "deg", 1, ("final", "theta_front"), None),
        ("back (uphill) angle", "deg", 1, ("final", "theta_back"), None),
        ("sliding speed (last fifth of the run)", "mm/s", 1e3, ("summary", "sliding_speed"), None),
        ("sliding acceleration (2nd half)", "m/s^2", 1, ("summary", "sliding_acceleration"), None),
        ("distance slid", "mm", 1e3, ("summary", "slide_distance"), None),
    ],
    "sphere": [
        ("Laplace pressure, 2nd-half mean", "Pa", 1, ("summary", "laplace_pressure_mean_2nd_half"), "laplace_pressure"),
        ("Laplace pressure, final", "Pa", 1, ("final", "laplace_pressure"), "laplace_pressure"),
        ("radius, sphere fit", "mm", 1e3, ("final", "R"), "R"),
        ("volume", "mm^3", 1e9, ("final", "volume"), "volume"),
        ("largest speed (spurious current)", "m/s", 1, ("summary", "max_speed_overall"), None),
        ("largest l = 2 amplitude, abs(a2/a0)", "", 1, ("summary", "max_abs_p2_amplitude"), None),
        ("period of the l = 2 amplitude (sinusoid fit)", "ms", 1e3, ("summary", "period"), "period"),
        ("period of the l = 2 amplitude (zero crossings)", "ms", 1e3, ("summary", "period_zero_crossings"), "period"),
    ],
}

PLOTS = {
    "rise": [("mean_height", "mean column height [mm]", 1e3), ("contact_line_height", "contact-line height [mm]", 1e3)],
    "drop": [("theta_cap", "angle, cap fit [deg]", 1), ("theta_wall", "angle, near-wall [deg]", 1),
             ("base_cap", "base radius [mm]", 1e3), ("height", "height [mm]", 1e3),
             ("downhill_position", "centroid downhill [mm]", 1e3)],
    "sphere": [("laplace_pressure", "Laplace pressure [Pa]", 1),
               ("p2_amplitude", "l = 2 amplitude a2/a0", 1),
               ("max_speed", "largest speed [m/s]", 1)],
}


def _lookup(doc, where):
    if doc is None:
        return math.nan
    part, key = where
    summary = doc.get("summary", {})
    node = {"final": summary.get("final", {}), "late": summary.get("mean_last_quarter", {}),
            "summary": summary}[part]
    v = node.get(key, math.nan)
    return float(v) if isinstance(v, (int, float)) and v is not None else math.nan


def _fmt(v, scale):
    if v is None or not np.isfinite(v):
        return "—"
    x = v * scale
    return f"{x:.4g}"


def _diff(v, ref, unit=""):
    """The difference from the analytic answer: in degrees for angles, else in per cent."""
    if not (np.isfinite(v) and ref is not None and np.isfinite(ref)):
        return ""
    if unit == "deg":
        return f" ({v - ref:+.1f}°)"
    if ref == 0:
        return ""
    return f" ({100.0 * (v - ref) / abs(ref):+.1f} %)"


def table(entry):
    case = entry["case"]
    foam, cap = entry["openfoam"], entry["capillary"]
    ana = (foam or cap or {}).get("analytic", {})
    lines = [f"| metric | analytic | OpenFOAM interFoam | capillary |", "|---|---|---|---|"]
    for label, unit, scale, where, akey in TABLE[case.kind]:
        vf, vc = _lookup(foam, where), _lookup(cap, where)
        if not (np.isfinite(vf) or np.isfinite(vc)):
            continue
        ref = ana.get(akey) if akey else None
        lines.append(f"| {label}{f' [{unit}]' if unit else ''} | {_fmt(ref, scale) if ref is not None else ''} | "
                     f"{_fmt(vf, scale)}{_diff(vf, ref, unit)} | {_fmt(vc, scale)}{_diff(vc, ref, unit)} |")
    wf = foam.get("wall_seconds") if foam else None
    wc = cap.get("wall_seconds") if cap else None
    end_f = foam["summary"].get("end_time") if foam else None
    end_c = cap["summary"].get("end_time") if cap and cap.get("summary") else None
    cf = foam.get("cpu_seconds") if foam else None
    cc = cap.get("cpu_seconds") if cap else None
    lines.append(f"| wall time [s] (solver CPU [s]; simulated time [s]) | | "
                 f"{_fmt(wf, 1)} ({_fmt(cf, 1)}; {_fmt(end_f, 1)}) | "
                 f"{_fmt(wc, 1)} ({_fmt(cc, 1)}; {_fmt(end_c, 1)}) |")
    return "\n".join(lines)


def reference_table(entry):
    """The OpenFOAM side alone (for a case README / docs/validation.md): metric | analytic | OpenFOAM."""
    full = table(entry).splitlines()
    rows = ["| metric | analytic | OpenFOAM interFoam v1912 |", "|---|---|---|"]
    for line in full[2:]:
        cells = [c.strip() for c in line.strip("|").split("|")]
        if not cells[2].startswith("—"):
            rows.append(f"| {cells[0]} | {cells[1]} | {cells[2]} |")
    return "\n".join(rows)


def plots(entry, out_dir):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    case = entry["case"]
    label = case.label
    sides = [("OpenFOAM interFoam", entry["openfoam"], "C0"), ("capillary", entry["capillary"], "C3")]
    ana = (entry["openfoam"] or entry["capillary"] or {}).get("analytic", {})
    files = []
    for key, ylabel, scale in PLOTS[case.kind]:
        fig, ax = plt.subplots(figsize=(6, 3.6))
        drawn = False
        for name, doc, colour in sides:
            if not doc or not doc.get("series"):
                continue
            t = [r["time"] for r in doc["series"]]
            v = [r.get(key, math.nan) for r in doc["series"]]
            if np.isfinite(np.asarray(v, dtype=float)).any():
                ax.plot(t, np.asarray(v, dtype=float) * scale, color=colour, label=name)
                drawn = True
        if not drawn:
            plt.close(fig)
            continue
        if key in ana:
            ax.axhline(ana[key] * scale, color="k", ls="--", lw=1, label="analytic")
        ax.set_xlabel("time [s]")
        ax.set_ylabel(ylabel)
        ax.set_title(label)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
        fig.tight_layout()
        path = out_dir / f"{label}-{key}.png"
        fig.savefig(path, dpi=110)
        plt.close(fig)
        files.append(path)
    # shapes overlaid
    fig, ax = plt.subplots(figsize=(6, 4))
    drawn = False
    for name, doc, colour in sides:
        prof = doc.get("final_profile") if doc else None
        if prof and prof.get("u"):
            u, v = np.asarray(prof["u"]) * 1e3, np.asarray(prof["v"]) * 1e3
            if case.kind != "rise" and "downhill" not in case.geometry:   # axisymmetric: mirror
                u, v = np.concatenate([u, -u]), np.concatenate([v, v])
            ax.plot(u, v, ".", ms=1.5, color=colour, label=f"{name}, t = {prof['time']:.4g} s")
            drawn = True
    if drawn:
        _analytic_shape(ax, case, ana)
        ax.set_aspect("equal")
        ax.set_xlabel("x [mm]" if case.kind == "rise" else
                      "along the slope, downhill + [mm]" if "downhill" in case.geometry else "r [mm]")
        ax.set_ylabel("height [mm]")
        ax.set_title(f"{label}: last shapes")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, markerscale=6)
        fig.tight_layout()
        path = out_dir / f"{label}-shape.png"
        fig.savefig(path, dpi=110)
        files.append(path)
    plt.close(fig)
    return files


def _analytic_shape(ax, case, ana):
    if case.kind == "drop" and "base_cap" in ana:
        theta = math.radians(case.physics["theta"])
        R = ana["base_cap"] / math.sin(theta)
        hc = -R * math.cos(theta)
        phi = np.linspace(0, math.pi, 400)
        x, y = R * np.cos(phi), hc + R * np.sin(phi)
        keep = y >= 0
        ax.plot(x[keep] * 1e3, y[keep] * 1e3, "k--", lw=1, label="analytic cap")
    elif case.kind == "sphere":
        phi = np.linspace(0, math.pi / 2, 200)
        R = case.physics["R0"]
        phi = np.linspace(0, math.pi, 400)
        ax.plot(R * np.cos(phi) * 1e3, R * np.sin(phi) * 1e3, "k--", lw=1, label="sphere R0")
    elif case.kind == "rise" and "mean_height" in ana:
        ax.axhline(ana["mean_height"] * 1e3, color="k", ls="--", lw=1, label="Jurin's height")


def write_report(entries, report_dir, notes=()):
    report_dir = pathlib.Path(report_dir)
    report_dir.mkdir(parents=True, exist_ok=True)
    out = ["# capillary vs OpenFOAM interFoam", ""]
    out += [f"{n}" for n in notes]
    for entry in entries:
        case = entry["case"]
        out += ["", f"## {case.label}", "", case.spec.get("about", ""), ""]
        if entry["openfoam"] is None:
            out.append(f"*OpenFOAM side missing: {entry.get('openfoam_status') or 'not run'}.*")
        if entry["capillary"] is None:
            out.append(f"*capillary side missing: {entry.get('capillary_status') or 'not run'}.*")
        out += ["", table(entry), ""]
        for path in plots(entry, report_dir):
            out.append(f"![{path.stem}]({path.name})")
    path = report_dir / "README.md"
    path.write_text("\n".join(out) + "\n")
    return path
