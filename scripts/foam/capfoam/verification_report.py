"""docs/validation.md, README.md's summary block and the speed/accuracy figure, rendered
from results/<case>.json (verification.py) and nothing else.

  texts = render(results_dir)            {path: text} for docs/validation.md and README.md
  figure(results_dir, png)               error against wall time, log-log

Every number in these texts comes from a JSON file; the prose comes from the cases'
"verify" blocks (claim, reference). A run's commit and machine stay in its JSON.
"""
import math
import pathlib

from .cases import ROOT, Case
from .verification import UNITS, load_results, verify_case_names

DOC = ROOT / "docs" / "validation.md"
README = ROOT / "README.md"
FIGURE = ROOT / "docs" / "figures" / "speed-accuracy.png"
BEGIN, END = "<!-- verify:summary:begin -->", "<!-- verify:summary:end -->"


def _fmt(v, unit="", digits=4):
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "—"
    scale, _ = UNITS.get(unit, (1.0, unit))
    x = v * scale
    if x == 0:
        return "0"
    return f"{x:.{digits}g}"


def _count(n):
    """An integer with thin groups of three (1 569 870), or — when there is none."""
    return "—" if n is None else f"{int(n):,}".replace(",", " ")


def _tolerance(c):
    unit = c.get("unit", "")
    sym = UNITS.get(unit, (1.0, unit))[1]
    parts = []
    if "abs_tol" in c:
        parts.append(f"±{_fmt(c['abs_tol'], unit)} {sym}".strip())
    if "rel_tol" in c:
        parts.append(f"±{100 * c['rel_tol']:g}%")
    if "min_difference" in c:
        d = c["min_difference"]
        parts.append("≥ reference" + (f" {'+' if d > 0 else '−'} {_fmt(abs(d), unit)} {sym}".rstrip() if d else ""))
    if "max" in c:
        parts.append(f"≤ {_fmt(c['max'], unit)} {sym}".strip())
    if "min" in c:
        parts.append(f"≥ {_fmt(c['min'], unit)} {sym}".strip())
    return ", ".join(parts)


def _error(c):
    if c.get("error") is None:
        return "—"
    if c.get("relative_error") is not None and "rel_tol" in c:
        return f"{100 * c['relative_error']:+.2f}%"
    unit = c.get("unit", "")
    return f"{'+' if c['error'] >= 0 else ''}{_fmt(c['error'], unit, 3)} {UNITS.get(unit, (1, unit))[1]}".strip()


def _sweep(r):
    return ", ".join(f"{k} = {v}" for k, v in sorted(r.get("sweep", {}).items())) or "—"


def _docs():
    """(name, results) per case; the prose (claim, reference) from the case's own
    case.json, the numbers from its results JSON."""
    out = []
    for n in verify_case_names():
        doc = load_results(n)
        spec = Case(n).spec["verify"]
        doc.update(claim=spec["claim"], reference=spec["reference"])
        out.append((n, doc))
    return out


def _accuracy(c):
    """A check of accuracy against a reference (an order, min_difference, is not one)."""
    return c.get("reference") is not None and "min_difference" not in c


def headline(run):
    """(relative error, wall seconds) of a run's first check of accuracy."""
    for c in run.get("checks", []):
        if _accuracy(c) and c.get("reference") and c.get("measured") is not None:
            return abs(c["measured"] - c["reference"]) / abs(c["reference"]), run.get("wall_seconds")
    return None, run.get("wall_seconds")


def validation_md(docs):
    lines = ["# Validation", "",
             "Rendered by `scripts/verify.py --render` from `results/<case>.json`; do not edit by hand.",
             "Each section is a case folder in `cases/` whose `case.json` holds the claim, the reference",
             "answer and the tolerances (its `verify` block). `scripts/verify.py --full CASE` re-runs a",
             "case and rewrites its JSON and this page; each JSON records the command, commit, machine,",
             "threads and wall time of every run. Runs are on the machine the JSON names; wall times",
             "are comparable within one JSON, not across machines.", "",
             "## Summary", "",
             "| case | claim | runs passed | wall time (s) |", "|---|---|---:|---:|"]
    for name, doc in docs:
        runs = doc.get("runs", [])
        passed = sum(1 for r in runs if r.get("passed"))
        wall = sum(r.get("wall_seconds") or 0 for r in runs)
        claim = doc.get("claim") or ""
        count = f"{passed} / {len(runs)}" if runs else f"not run (`scripts/verify.py --full {name}`)"
        lines.append(f"| [{name}](#{name}) | {claim} | {count} | {wall:.0f} |")
    lines += ["", "## Speed and accuracy", "",
              "Each run's first check with a reference (an order between variants is not one): its",
              "relative error against the run's wall time, for every case and resolution (the trade",
              "a user makes by choosing `domain.dx`).", "",
              f"![error against wall time](figures/{FIGURE.name})", "",
              "| case | variant | resolution | check | error | wall (s) | substeps | particles |",
              "|---|---|---|---|---:|---:|---:|---:|"]
    for name, doc in docs:
        if _is_map(name):
            continue
        for r in doc.get("runs", []):
            c = next((c for c in r.get("checks", []) if _accuracy(c) and c.get("reference")), None)
            lines.append(f"| {name} | {r.get('variant') or '—'} | {r['resolution']} = {r['cells']:g} | "
                         f"{c['label'] if c else '—'} | {_error(c) if c else '—'} | "
                         f"{_fmt(r.get('wall_seconds'), '', 4)} | {_count(r.get('substeps'))} | {_count(r.get('particles'))} |")
    for name, doc in docs:
        lines += ["", f"## {name}", "", doc.get("claim", ""), "", f"Reference: {doc.get('reference', '')}", "",
                  f"Case: [`cases/{name}/`](../cases/{name}/README.md). "
                  f"Re-run: `scripts/verify.py --full {name}`.", ""]
        runs = doc.get("runs", [])
        if not runs:
            lines += ["Not run yet: `results/" + name + ".json` holds no runs.", ""]
            continue
        if _is_map(name):
            lines += map_section(name, runs)
            continue
        lines += convergence_table(runs)
    return "\n".join(lines) + "\n"


def _cell(c):
    """One check of one run: the measured value, its error against the reference, a mark."""
    if c.get("measured") is None:
        return "— ✗" + (f" ({c['note']})" if c.get("note") else "")
    text = _fmt(c["measured"], c.get("unit", ""))
    if c.get("reference") is not None:
        text += f" ({_error(c)})"
    return text + (" ·" if c.get("report_only") else " ✓" if c["pass"] else " ✗")


def convergence_table(runs):
    """A row per run (variant, resolution, sweep point), a column per check: measured
    (error against the reference) and ✓/✗ against the tolerance in the header; then the
    run's cost."""
    checks = []
    for r in runs:
        for c in r.get("checks", []):
            if c["label"] not in [k["label"] for k in checks]:
                checks.append(c)
    head = ["variant", "resolution", "sweep"]
    for c in checks:
        sym = UNITS.get(c.get("unit", ""), (1, c.get("unit", "")))[1]
        head.append(f"{c['label']}{f' ({sym})' if sym else ''}, {_tolerance(c)}")
    head += ["wall (s)", "substeps", "particles", "threads"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * 3 + "---:|" * (len(checks) + 4)]
    for r in runs:
        row = [r.get("variant") or "—", f"{r['resolution']} = {r['cells']:g}", _sweep(r)]
        by = {c["label"]: c for c in r.get("checks", [])}
        if r.get("status") != "ok":
            row += ["run failed"] + [""] * (len(checks) - 1)
        else:
            row += [_cell(by[c["label"]]) if c["label"] in by else "" for c in checks]
        row += [_fmt(r.get("wall_seconds"), "", 4), _count(r.get("substeps")), _count(r.get("particles")),
                str(r.get("threads", "—"))]
        lines.append("| " + " | ".join(row) + " |")
    lines += ["", "A cell is the measured value (its error against the reference) and ✓ or ✗ against "
              "the tolerance in the column's head; · marks a number shown at a resolution coarser "
              "than the claim, not judged. A tolerance that differs for a variant or resolution is "
              "in the case's case.json.", ""]
    return lines


def _is_map(name):
    return bool(Case(name).spec["verify"].get("map"))


def map_section(name, runs):
    """A one-factor-at-a-time stability map: a row per point, what failed and what the
    scene would need (the failed checks' advice, or the solver's error)."""
    lines = [f"![stability map](figures/{name}.png)", "",
             "| factor | value | resolution | stable | failed | what the scene would need | wall (s) | substeps |",
             "|---|---|---|:-:|---|---|---:|---:|"]
    for r in runs:
        failed = [c for c in r.get("checks", []) if not c["pass"] and not c.get("report_only")]
        if r.get("status") != "ok":
            what, need = "run failed", (r.get("error") or "").splitlines()[0][:160] if r.get("error") else ""
        else:
            what = ", ".join(f"{c['label']} {_fmt(c.get('measured'), c.get('unit', ''))}"
                             f"{UNITS.get(c.get('unit', ''), (1.0, ''))[1]}" for c in failed)
            need = "; ".join(c.get("advice", "") for c in failed)
        lines.append(f"| {r.get('factor') or '—'} | {r.get('value') or _sweep(r)} | {r['resolution']} = {r['cells']:g} | "
                     f"{'✓' if r.get('passed') else '✗'} | {what or '—'} | {need or '—'} | "
                     f"{_fmt(r.get('wall_seconds'), '', 4)} | {r.get('substeps', '—')} |")
    return lines + [""]


def map_figure(name, runs, png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    factors = list(dict.fromkeys(r.get("factor") or "—" for r in runs))
    fig, ax = plt.subplots(figsize=(8, 0.5 + 0.45 * len(factors)))
    for row, f in enumerate(factors):
        pts = [r for r in runs if (r.get("factor") or "—") == f]
        for col, r in enumerate(pts):
            ok = r.get("passed")
            ax.plot(col, row, "o" if ok else "x", color="tab:green" if ok else "tab:red", ms=9, mew=2)
            ax.annotate(str(r.get("value")), (col, row), xytext=(0, 7), textcoords="offset points",
                        ha="center", fontsize=7)
    ax.set_yticks(range(len(factors)), factors)
    ax.set_xticks([])
    ax.set_ylim(-0.7, len(factors) - 0.3)
    ax.invert_yaxis()
    ax.set_title(f"{name}: stable (o) or not (x)", fontsize=9)
    fig.tight_layout()
    fig.savefig(png, dpi=110, metadata={"Software": None})
    plt.close(fig)


def readme_block(docs):
    lines = [BEGIN, "",
             "| case | claim | runs passed |", "|---|---|---:|"]
    for name, doc in docs:
        runs = doc.get("runs", [])
        lines.append(f"| [{name}](docs/validation.md#{name}) | {doc.get('claim', '')} | "
                     + (f"{sum(1 for r in runs if r.get('passed'))} / {len(runs)} |" if runs else "not run |"))
    lines += ["", END]
    return "\n".join(lines)


def render():
    """{path: text} of every rendered file."""
    docs = _docs()
    out = {DOC: validation_md(docs)}
    if README.is_file():
        text = README.read_text()
        if BEGIN in text and END in text:
            head, rest = text.split(BEGIN, 1)
            _, tail = rest.split(END, 1)
            out[README] = head + readme_block(docs) + tail
    return out


def figure(png=FIGURE):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for name, doc in _docs():
        if _is_map(name):
            if doc.get("runs"):
                map_figure(name, doc["runs"], pathlib.Path(png).parent / f"{name}.png")
            continue
        runs = doc.get("runs", [])
        for variant in dict.fromkeys(r.get("variant") for r in runs):
            pts = sorted((w, e) for e, w in (headline(r) for r in runs if r.get("variant") == variant) if e and w)
            if pts:                           # one line per case and variant, through its resolutions
                ax.loglog([p[0] for p in pts], [p[1] for p in pts], "o-",
                          label=name + (f" {variant}" if variant else ""))
    ax.set_xlabel("wall time of the run (s)")
    ax.set_ylabel("relative error of the first check")
    ax.grid(True, which="both", alpha=0.3)
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=8)
    fig.tight_layout()
    pathlib.Path(png).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(png, dpi=110, metadata={"Software": None})
    plt.close(fig)
    return png
