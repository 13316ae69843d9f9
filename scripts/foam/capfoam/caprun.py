"""Run capillary's side of a case: build/drivers/capillary-run on cases/<name>/scene.yaml.

  status = run_capillary(case, work_root, binary, extra_sets=[], out=None)

Output goes to WORK/<case>-<variant>/capillary/, or to `out` (a clean folder either way): the solver's frames,
stats.csv and run.json, and status.json — {"status": "ok" | "unavailable" | "failed",
"reason": the solver's own error, "wall_seconds", "peak_rss_bytes", "fps"} — which the comparison reads
to show this side as missing, and why, when the solver cannot run the case yet (e.g. a
scene key it does not know: surface tension and contact angles land in later issues).
"""
import json
import pathlib
import shutil
import subprocess
import time

from .cases import ROOT, check_outside_cases

DEFAULT_BINARY = ROOT / "build" / "drivers" / "capillary-run"


def scene_fps(scene_path):
    import yaml
    doc = yaml.safe_load(pathlib.Path(scene_path).read_text()) or {}
    return float((doc.get("time") or {}).get("fps", 24))


def _first_error_lines(text, n=6):
    lines = [ln for ln in text.strip().splitlines() if ln.strip()]
    errors = [ln for ln in lines if "error" in ln.lower()] or lines[-n:]
    return "\n".join(errors[:n])


def run_measured(cmd, **popen):
    """Runs cmd to the end; (CompletedProcess with its text stdout/stderr, the child's
    peak resident set size in bytes from wait4's rusage)."""
    import os
    import tempfile
    with tempfile.TemporaryFile("w+") as out, tempfile.TemporaryFile("w+") as err:
        child = subprocess.Popen(cmd, stdout=out, stderr=err, text=True, **popen)
        _, code, usage = os.wait4(child.pid, 0)
        child.returncode = os.waitstatus_to_exitcode(code)
        out.seek(0)
        err.seek(0)
        done = subprocess.CompletedProcess(cmd, child.returncode, out.read(), err.read())
    return done, int(usage.ru_maxrss) * 1024


def run_capillary(case, work_root, binary=None, extra_sets=(), quiet=False, out=None, extra_args=(), scene=None):
    binary = pathlib.Path(binary or DEFAULT_BINARY)
    out = pathlib.Path(out) if out else case.work_dir(work_root) / "capillary"
    check_outside_cases(out)
    if out.exists():
        shutil.rmtree(out)
    out.mkdir(parents=True)
    scene = pathlib.Path(scene) if scene else case.dir / "scene.yaml"
    status = {"case": case.name, "variant": case.variant, "scene": str(scene),
              "binary": str(binary), "fps": scene_fps(scene)}
    sets = [f"{k}={v}" for k, v in case.capillary_sets.items()] + list(extra_sets)
    if not binary.is_file():
        status.update(status="unavailable", reason=f"{binary} is not built")
    else:
        cmd = [str(binary), str(scene), "--out", str(out), "--quiet"]
        for s in sets:
            cmd += ["--set", s]
        cmd += list(extra_args)
        status["command"] = cmd
        t0 = time.monotonic()
        proc, rss = run_measured(cmd)
        status["wall_seconds"] = round(time.monotonic() - t0, 2)
        status["peak_rss_bytes"] = rss
        if proc.returncode == 0:
            status["status"] = "ok"
            run = out / "run.json"
            if run.is_file():
                wall = json.loads(run.read_text()).get("totals", {}).get("wall_seconds")
                if wall is not None:
                    status["wall_seconds"] = wall
        else:
            status.update(status="failed", returncode=proc.returncode,
                          reason=_first_error_lines(proc.stderr + proc.stdout))
    (out / "status.json").write_text(json.dumps(status, indent=2) + "\n")
    if not quiet:
        if status["status"] == "ok":
            print(f"run_capillary: {case.label} done in {status['wall_seconds']} s -> {out}")
        else:
            print(f"run_capillary: this solver cannot run case {case.label} yet: {status['reason']}")
    return status
