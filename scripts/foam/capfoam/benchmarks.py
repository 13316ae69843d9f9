"""The benchmark set (scripts/benchmarks.json): run a fixed scene, measure its cost.

  rec = run_benchmark(spec, work_root, binary, threads)
  growth(records)     {group: exponents of seconds per substep between its resolutions}
  profile(spec, work_root, binary, threads)   perf's flat profile of one benchmark

A benchmark is a scene (cases/<name>/scene.yaml with "set" keys) or a verification run
("verify": {case, variant, cells} in full mode), whose checks are recorded beside its
time, so a faster stage that costs accuracy shows. From the run's stats.csv and run.json
(run_stats.py), per benchmark:

  seconds_per_substep       wall seconds / substeps
  stage_seconds_per_substep each stage's seconds / substeps
  particle_substeps_per_second   Σ_t n(t) / wall seconds
  peak_rss_bytes            the run's peak resident set (wait4's rusage)
  bytes_per_particle        peak_rss_bytes / the largest particle count

Growth between two resolutions a, b of one group: the exponent k in s ∝ N^k,
k = ln(s_b / s_a) / ln(N_b / N_a), for s the seconds per substep and N the mean
particles, the mean band voxels, and their sum. k ≤ 1 is a cost linear in the work.
"""
import json
import math
import pathlib
import shutil
import subprocess

from . import run_stats
from . import verification as V
from .caprun import run_capillary, run_measured
from .cases import ROOT

SET = ROOT / "scripts" / "benchmarks.json"


def benchmark_set(path=SET):
    doc = json.loads(pathlib.Path(path).read_text())
    names = [b["name"] for b in doc["benchmarks"]]
    if len(set(names)) != len(names):
        raise ValueError(f"{path}: benchmark names repeat")
    return doc["benchmarks"]


def _command(spec, out, binary, threads, extra_sets=()):
    sets = {**spec.get("set", {}), **dict(s.split("=", 1) for s in extra_sets)}
    cmd = [str(binary), str(ROOT / spec["scene"]), "--out", str(out), "--quiet", "--threads", str(threads)]
    for k, v in sets.items():
        cmd += ["--set", f"{k}={v}"]
    return cmd


def _verify_run(spec):
    v = spec["verify"]
    runs = V.plan(v["case"], "full", cells=[v["cells"]], variants=[v["variant"]] if "variant" in v else None)
    if len(runs) != 1:
        raise ValueError(f"benchmark {spec['name']}: {v} plans {len(runs)} runs, not one")
    return runs[0]


def run_benchmark(spec, work_root, binary, threads):
    """Runs one benchmark into WORK/<name>/ and returns its record."""
    out = pathlib.Path(work_root) / spec["name"]
    rec = {"name": spec["name"], "group": spec["group"], "resolution": spec["resolution"],
           "threads": threads, "commit": V.commit(), "machine": V.machine()}
    if "verify" in spec:
        run = _verify_run(spec)
        vrec = V.execute(run, work_root, binary, extra_args=["--threads", str(threads)])
        out = pathlib.Path(work_root) / run.case.name / run.folder
        rec.update(command=vrec.get("command"), status=vrec["status"], peak_rss_bytes=vrec.get("peak_rss_bytes"),
                   checks=vrec.get("checks", []), verified=vrec.get("passed"))
        if vrec["status"] != "ok":
            return {**rec, "error": vrec.get("error")}
    else:
        if out.exists():
            shutil.rmtree(out)
        out.mkdir(parents=True)
        cmd = _command(spec, out, binary, threads)
        proc, rss = run_measured(cmd)
        rec.update(command=cmd, status="ok" if proc.returncode == 0 else "failed", peak_rss_bytes=rss)
        if proc.returncode != 0:
            return {**rec, "error": (proc.stderr or proc.stdout).strip()[-2000:]}
    s = run_stats.stats_metrics(out)
    n = s["substeps"]
    wall = s["wall_seconds"]
    rec.update(
        substeps=n, end_time=s["end_time"], wall_seconds=wall,
        particles_final=s["particles_final"], particles_mean=s["particle_substeps"] / n,
        fluid_cells_mean=s["fluid_cells_mean"], band_voxels_mean=s.get("band_voxels_mean"),
        seconds_per_substep=wall / n,
        stage_seconds_per_substep={k: v / n for k, v in (s.get("stage_seconds") or {}).items()},
        particle_substeps_per_second=s["particle_substeps"] / wall if wall else None,
        bytes_per_particle=rec["peak_rss_bytes"] / max(1, max(s["particles_final"], s["particles_initial"])))
    for frame in out.glob("frame.*.vdb"):
        frame.unlink()
    return rec


def _exponent(sa, sb, na, nb):
    if not (sa and sb and na and nb) or na == nb:
        return None
    return math.log(sb / sa) / math.log(nb / na)


def growth(records):
    """{group: {"from", "to", "particles", "band_voxels", "particles_and_band"}} for each
    group run at two resolutions (the first and last of its successful records)."""
    by = {}
    for r in records:
        if r.get("status") == "ok":
            by.setdefault(r["group"], []).append(r)
    out = {}
    for g, rs in by.items():
        if len(rs) < 2:
            continue
        a, b = rs[0], rs[-1]
        sa, sb = a["seconds_per_substep"], b["seconds_per_substep"]
        pa, pb = a["particles_mean"], b["particles_mean"]
        va, vb = a.get("band_voxels_mean") or 0, b.get("band_voxels_mean") or 0
        out[g] = {"from": a["name"], "to": b["name"],
                  "particles": _exponent(sa, sb, pa, pb),
                  "band_voxels": _exponent(sa, sb, va, vb),
                  "particles_and_band": _exponent(sa, sb, pa + va, pb + vb)}
    return out


def parse_perf_report(text, limit=15):
    """[(percent, shared object, symbol)] from `perf report --stdio --no-children
    --sort dso,symbol`, largest first."""
    rows = []
    for line in text.splitlines():
        parts = line.split()
        if len(parts) >= 4 and parts[0].endswith("%") and parts[2].startswith("["):
            try:
                pct = float(parts[0].rstrip("%"))
            except ValueError:
                continue
            while parts and parts[-1] == "-":          # the empty columns perf pads with
                parts.pop()
            rows.append((pct, parts[1], " ".join(parts[3:])))
    rows.sort(key=lambda r: -r[0])
    return rows[:limit]


def profile(spec, work_root, binary, threads, frequency=250):
    """perf's flat (self-time) profile of one benchmark up to its profile_end."""
    perf = shutil.which("perf")
    if not perf:
        return {"name": spec["name"], "error": "perf not found (Debian package linux-perf)"}
    end = spec.get("profile_end")
    out = pathlib.Path(work_root) / (spec["name"] + "-profile")
    if out.exists():
        shutil.rmtree(out)
    out.mkdir(parents=True)
    if "verify" in spec:
        run = _verify_run(spec)
        sets = {**run.sets, **({"time.end": end} if end else {})}
        cmd = [str(binary), str(run.scene), "--out", str(out), "--quiet", "--threads", str(threads)]
        for k, v in sets.items():
            cmd += ["--set", f"{k}={v}"]
    else:
        cmd = _command(spec, out, binary, threads, [f"time.end={end}"] if end else [])
    data = out / "perf.data"
    rec = subprocess.run([perf, "record", "-F", str(frequency), "-o", str(data), "--"] + cmd,
                         capture_output=True, text=True)
    if rec.returncode != 0:
        return {"name": spec["name"], "error": (rec.stderr or rec.stdout).strip()[-1000:]}
    rep = subprocess.run([perf, "report", "-i", str(data), "--stdio", "--no-children", "--sort", "dso,symbol"],
                         capture_output=True, text=True)
    rows = parse_perf_report(rep.stdout)
    data.unlink()
    return {"name": spec["name"], "command": cmd, "profile_end": end, "frequency": frequency,
            "functions": [{"percent": p, "object": o, "symbol": s} for p, o, s in rows]}


def suite_set(path=SET):
    return json.loads(pathlib.Path(path).read_text()).get("suites", [])



def _sdf_summary(log):
    """capillary-sdf's summary line: active voxels, closest-point queries, winding-number
    signs, the band's build seconds."""
    import re
    m = re.search(r"(\d+) active voxels.*?(\d+) queries.*?\((\d+) signed by the winding number.*?([0-9.]+) s\s*$",
                  log, re.M)
    if not m:
        return None
    return {"active_voxels": int(m[1]), "queries": int(m[2]), "winding_signed": int(m[3]), "build_seconds": float(m[4])}


def run_suite(suite, build_dir, work_root):
    """Runs one solver or SDF suite; {"name", "command"(s), "rows": [...]}."""
    import csv
    import time
    driver = pathlib.Path(build_dir) / "drivers" / suite["driver"]
    rec = {"name": suite["name"], "about": suite.get("about", ""), "commit": V.commit(), "machine": V.machine()}
    if not driver.is_file():
        return {**rec, "status": "unavailable", "error": f"{driver} is not built"}
    work = pathlib.Path(work_root) / suite["name"]
    work.mkdir(parents=True, exist_ok=True)
    if suite["driver"] == "capillary-sdf":
        mesh = ROOT / suite["mesh"]
        if not mesh.is_file():
            return {**rec, "status": "unavailable", "error": f"{mesh} missing: run scripts/setup.sh"}
        rows, cmds = [], []
        for dx in suite["dx"]:
            for band in ("full", "local"):
                cmd = [str(driver), str(mesh), "--scale", str(suite["scale"]), "--dx", str(dx),
                       "--band", str(suite["band"]), "--out", str(work / "sdf.vdb")]
                if band == "local":
                    cmd += ["--local-box", suite["local_box"]]
                t0 = time.monotonic()
                proc, rss = run_measured(cmd)
                wall = time.monotonic() - t0
                summary = _sdf_summary(proc.stderr + proc.stdout)
                if proc.returncode != 0 or summary is None:
                    return {**rec, "status": "failed", "command": cmd, "error": (proc.stderr or proc.stdout)[-1000:]}
                rows.append({"dx": dx, "band": band, **summary, "wall_seconds": wall, "peak_rss_bytes": rss})
                cmds.append(cmd)
        (work / "sdf.vdb").unlink(missing_ok=True)
        return {**rec, "status": "ok", "commands": cmds, "rows": rows}
    table = work / f"{suite['name']}.csv"
    cmd = [str(driver)] + suite["args"] + ["--out", str(table)]
    proc, rss = run_measured(cmd)
    if proc.returncode != 0 or not table.is_file():
        return {**rec, "status": "failed", "command": cmd, "error": (proc.stderr or proc.stdout)[-1000:]}
    with open(table) as f:
        rows = list(csv.DictReader(f))
    return {**rec, "status": "ok", "command": cmd, "rows": rows, "peak_rss_bytes": rss}
