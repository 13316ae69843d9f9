"""docs/performance.md's tables, rendered from results/bench.json (scripts/bench.py).

  text = render(doc)      docs/performance.md with every generated block replaced

The page's prose is written by hand; each table sits between
`<!-- bench:NAME:begin -->` and `<!-- bench:NAME:end -->` and is rewritten from the JSON:
scenes, stages, growth, profile (the benchmark scenes), and one block per suite
(pressure, pressure-variants, viscosity, viscosity-stiff, sdf). A block whose
measurement is missing says which command makes it.
"""
import math
import re

from .cases import ROOT

DOC = ROOT / "docs" / "performance.md"
STAGES = ["collider_update", "advect_particles", "fluid_sdf", "contact_angle", "curvature",
          "particles_to_grid", "viscosity", "pressure", "extrapolate_velocity", "grid_to_particles"]


def _g(v, digits=3):
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "—"
    if isinstance(v, int) or (isinstance(v, float) and v.is_integer() and abs(v) >= 1000):
        return f"{int(v):,}".replace(",", " ")
    if v and abs(v) < 1e-3:                 # 1.054e-04, not a run of digits like 0.0001054
        return f"{v:.{digits - 1}e}"
    return f"{v:.{digits}g}"


def _table(header, rows, align=None):
    align = align or ["---"] + ["---:"] * (len(header) - 1)
    out = ["| " + " | ".join(header) + " |", "|" + "|".join(align) + "|"]
    out += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return "\n".join(out)


def _machine(entries):
    ms = {(e.get("machine") or {}).get("cpu", "") for e in entries if e.get("machine")}
    cores = {(e.get("machine") or {}).get("cores") for e in entries if e.get("machine")}
    cpu = ", ".join(sorted(m for m in ms if m)) or "CPU not recorded"
    n = ", ".join(str(c) for c in sorted(c for c in cores if c))
    return f"{cpu}, {n} cores" if n else cpu


def _verification(b):
    checks = [c for c in b.get("checks", []) if c.get("reference") is not None and "error" in c]
    if not checks:
        return "—"
    c = checks[0]
    rel = c.get("relative_error")
    err = f"{100 * rel:+.2f}%" if rel is not None and c.get("unit") not in ("deg",) else f"{c['error']:+.3g} {c.get('unit', '')}".strip()
    return f"{c['label']} {err} ({'pass' if c['pass'] else 'FAIL'})"


def scenes_block(doc):
    bs = doc.get("benchmarks", [])
    if not bs:
        return "Not measured yet: `scripts/bench.py`."
    rows = []
    for b in bs:
        if b.get("status") != "ok":
            rows.append([b["name"], b.get("resolution", ""), "failed: " + str(b.get("error", ""))[:80]] + ["—"] * 8)
            continue
        rows.append([b["name"], b["resolution"], b["substeps"], _g(round(b["particles_mean"])),
                     _g(round(b["fluid_cells_mean"])), _g(round(b["band_voxels_mean"])) if b.get("band_voxels_mean") else "—",
                     _g(b["seconds_per_substep"]), _g(b["particle_substeps_per_second"]),
                     _g(b["peak_rss_bytes"] / 2**20 if b.get("peak_rss_bytes") else None),
                     _g(b.get("bytes_per_particle")), _verification(b)])
    threads = sorted({b.get("threads") for b in bs if b.get("threads")})
    head = ["benchmark", "resolution", "substeps", "particles (mean)", "fluid cells (mean)", "band voxels (mean)",
            "s / substep", "particle-substeps / s", "peak RSS (MiB)", "RSS / particle (B)", "verification"]
    return (f"{_machine(bs)}; {', '.join(map(str, threads))} thread(s).\n\n"
            + _table(head, rows, ["---", "---"] + ["---:"] * 9 + ["---"]))


def stages_block(doc):
    bs = [b for b in doc.get("benchmarks", []) if b.get("status") == "ok"]
    if not bs:
        return "Not measured yet: `scripts/bench.py`."
    rows = []
    for b in bs:
        st = b["stage_seconds_per_substep"]
        total = sum(st.values()) or 1
        rows.append([b["name"]] + [f"{1e3 * st.get(s, 0):.3g} ({100 * st.get(s, 0) / total:.0f}%)" for s in STAGES])
    return ("Milliseconds per substep (share of the substep) of each stage:\n\n"
            + _table(["benchmark"] + [s.replace("_", " ") for s in STAGES], rows))


def growth_block(doc):
    g = doc.get("growth", {})
    if not g:
        return "Not measured yet: `scripts/bench.py` (two resolutions of a group)."
    rows = [[k, f"{v['from']} → {v['to']}", _g(v["particles"]), _g(v["band_voxels"]), _g(v["particles_and_band"])]
            for k, v in g.items()]
    return _table(["scene", "resolutions", "k against particles", "k against band voxels",
                   "k against particles + band voxels"], rows, ["---", "---", "---:", "---:", "---:"])


def profile_block(doc):
    ps = [p for p in doc.get("profiles", []) if p.get("functions")]
    if not ps:
        return "Not measured yet: `scripts/bench.py --profile`."
    out = []
    for p in ps:
        rows = [[f"{f['percent']:.1f}%", f"`{_short(f['symbol'])}`", f["object"]] for f in p["functions"]]
        end = f", to t = {p['profile_end']:g} s" if p.get("profile_end") else ""
        out.append(f"**{p['name']}**{end} (self time, `perf record -F {p.get('frequency', '')}`):\n\n"
                   + _table(["self", "function", "object"], rows, ["---:", "---", "---"]))
    return "\n\n".join(out)


def _short(symbol, width=100):
    """A C++ symbol readable in a table: template arguments and lambda signatures folded
    to <…> and (…), OpenVDB's versioned namespace dropped."""
    s = re.sub(r"\s+", " ", symbol).replace("openvdb::v10_0::", "openvdb::")
    out, depth = [], 0
    for ch in s:
        if ch == "<":
            if depth == 0:
                out.append("<…>")
            depth += 1
        elif ch == ">" and depth:
            depth -= 1
        elif depth == 0:
            out.append(ch)
    s = re.sub(r"\(([^()]|\([^()]*\))+\)", "(…)", "".join(out))
    return s if len(s) <= width else s[: width - 1] + "…"


SUITE_COLUMNS = {
    "pressure": None, "pressure-variants": None, "viscosity": None, "viscosity-stiff": None,
    "sdf": [("dx", "dx (m)"), ("band", "band"), ("active_voxels", "active voxels"), ("queries", "closest-point queries"),
            ("winding_signed", "signed by the winding number"), ("build_seconds", "build (s)"),
            ("wall_seconds", "wall (s)"), ("peak_rss_bytes", "peak RSS (MiB)")],
}


def suite_block(doc, name):
    s = next((x for x in doc.get("suites", []) if x["name"] == name), None)
    if s is None or s.get("status") != "ok":
        why = f" ({s.get('error')})" if s and s.get("error") else ""
        return f"Not measured yet{why}: `scripts/bench.py {name}`."
    cols = SUITE_COLUMNS.get(name) or [(k, k) for k in s["rows"][0]]
    rows = []
    for r in s["rows"]:
        cells = []
        for k, _ in cols:
            v = r.get(k)
            if k == "peak_rss_bytes" and v is not None:
                v = v / 2**20
            try:
                v = float(v) if not isinstance(v, (int, float)) else v
                cells.append(_g(v, 4))
            except (TypeError, ValueError):
                cells.append(str(v) if v not in (None, "") else "—")
        rows.append(cells)
    return f"{_machine([s])}.\n\n" + _table([h for _, h in cols], rows)


def render(doc):
    text = DOC.read_text()
    blocks = {"scenes": scenes_block, "stages": stages_block, "growth": growth_block, "profile": profile_block}
    for name in re.findall(r"<!-- bench:([a-z-]+):begin -->", text):
        body = blocks[name](doc) if name in blocks else suite_block(doc, name)
        text = re.sub(rf"(<!-- bench:{name}:begin -->).*?(<!-- bench:{name}:end -->)",
                      lambda m: m[1] + "\n" + body + "\n" + m[2], text, flags=re.S)
    return text
