"""Run a case's OpenFOAM side in a work folder, never in cases/.

  work = run_openfoam(Case("sessile-drop", "theta30"), work_root, np=1, steps=None)

1. copy cases/<name>/openfoam/ to WORK/<case>-<variant>/openfoam/ (a clean copy: an old
   copy is removed first);
2. replace the files the variant names (e.g. system/blockMeshDict by
   system/blockMeshDict.wedge) and write its parameters into the copy's
   system/caseParameters with foamDictionary (every other dictionary #includes it);
3. smoke mode (steps = N): stop after N time steps (writeControl timeStep, writeInterval
   N, stopAt nextWrite) — the same solver set-up as the full run, just shorter;
4. run the copy's Allrun [NP] (blockMesh, checkMesh, initial field, interFoam, with
   decomposePar/mpiexec/reconstructPar when NP > 1) and time it;
5. write openfoam/run.json: case, variant, parameters, np, steps, wall_seconds (all of
   Allrun), interFoam's own CPU and clock seconds, status.
"""
import json
import pathlib
import re
import shutil
import subprocess
import time

from .cases import check_outside_cases, foam_env


def foam_dict_set(path, entry, value, env):
    subprocess.run(["foamDictionary", "-entry", entry, "-set", str(value), str(path)],
                   check=True, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)


def interfoam_times(dest):
    """interFoam's own last 'ExecutionTime = CPU s  ClockTime = wall s' line of log.interFoam
    (the CPU time tells the solver's cost apart from a busy machine's)."""
    log = pathlib.Path(dest) / "log.interFoam"
    found = re.findall(r"^ExecutionTime = ([0-9.eE+-]+) s\s+ClockTime = ([0-9.eE+-]+) s",
                       log.read_text() if log.is_file() else "", flags=re.M)
    if not found:
        return {}
    cpu, clock = found[-1]
    return {"interfoam_cpu_seconds": float(cpu), "interfoam_clock_seconds": float(clock)}


def prepare(case, work_root, steps=None, params=None):
    """Steps 1-3; returns the work copy's openfoam/ folder."""
    env = foam_env()
    dest = case.work_dir(work_root) / "openfoam"
    check_outside_cases(dest)
    if dest.exists():
        shutil.rmtree(dest)
    dest.parent.mkdir(parents=True, exist_ok=True)
    shutil.copytree(case.dir / "openfoam", dest)
    for target, source in case.openfoam_files.items():
        shutil.copyfile(dest / source, dest / target)
    for key, value in {**case.openfoam_params, **(params or {})}.items():
        foam_dict_set(dest / "system" / "caseParameters", key, value, env)
    if steps:
        control = dest / "system" / "controlDict"
        foam_dict_set(control, "writeControl", "timeStep", env)
        foam_dict_set(control, "writeInterval", int(steps), env)
        foam_dict_set(control, "stopAt", "nextWrite", env)
    return dest


def run_openfoam(case, work_root, np=1, steps=None, params=None, quiet=False):
    """Steps 1-5; returns (openfoam folder, run record). Raises SystemExit on failure."""
    dest = prepare(case, work_root, steps, params)
    record = {"case": case.name, "variant": case.variant,
              "parameters": {**case.openfoam_params, **(params or {})},
              "np": np, "steps": steps, "started": time.strftime("%Y-%m-%dT%H:%M:%S")}
    if not quiet:
        what = f"{steps} time steps" if steps else "full run"
        print(f"run_openfoam: {case.label} ({what}, np={np}) in {dest}", flush=True)
    t0 = time.monotonic()
    proc = subprocess.run(["./Allrun", str(np)], cwd=dest, env=foam_env(),
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    record["wall_seconds"] = round(time.monotonic() - t0, 2)
    record.update(interfoam_times(dest))
    record["status"] = "ok" if proc.returncode == 0 else "failed"
    record["output"] = proc.stdout[-4000:]
    (dest / "run.json").write_text(json.dumps(record, indent=2) + "\n")
    if proc.returncode != 0:
        raise SystemExit(f"run_openfoam: {case.label} failed after {record['wall_seconds']} s:\n"
                         f"{proc.stdout.strip()}")
    if not quiet:
        print(f"run_openfoam: {case.label} done in {record['wall_seconds']} s", flush=True)
    return dest, record
