"""Run capillary's side of a case: build/drivers/capillary-run on cases/<name>/scene.yaml.

  status = run_capillary(case, work_root, binary, extra_sets=[], out=None)

Output goes to WORK/<case>-<variant>/capillary/, or to `out` (a clean folder either way): the solver's frames,
stats.csv and run.json, and status.json — {"status": "ok" | "unavailable" | "failed",
"reason": the solver's own error, "wall_seconds", "fps"} — which the comparison reads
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
        proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        status["wall_seconds"] = round(time.monotonic() - t0, 2)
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
