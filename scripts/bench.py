#!/usr/bin/python3
"""bench.py — the benchmark set: what a substep costs on the project's fixed scenes,
and the linear solvers and the mesh SDF on their own; docs/performance.md's tables.

  scripts/bench.py                         every scene of scripts/benchmarks.json
  scripts/bench.py dam-break-2.5mm ...     these scenes (or suites: pressure, sdf, ...)
  scripts/bench.py --suites                the solver and SDF suites too (~25 min)
  scripts/bench.py --profile               perf profiles of the two slowest scenes stored
  scripts/bench.py --threads 1             one TBB thread (default: every core)
  scripts/bench.py --render [--check]      only render docs/performance.md from the JSON
  scripts/bench.py --list

Each run replaces its own entry in results/bench.json (the rest is kept) and renders
docs/performance.md. A record holds the command, commit, machine and threads; timings are
comparable within one machine and load, so compare a change against a baseline built and
run the same way, minutes apart: `--build DIR` runs another build's drivers (e.g. a
worktree of main built with scripts/setup.sh) into `--results FILE`.
"""
import argparse
import json
import os
import pathlib
import sys
import time

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent / "foam"))
from capfoam import benchmarks as B  # noqa: E402
from capfoam import performance_report as P  # noqa: E402
from capfoam.cases import ROOT  # noqa: E402

RESULTS = ROOT / "results" / "bench.json"


def load(path):
    path = pathlib.Path(path)
    if not path.is_file():
        return {"benchmarks": [], "suites": [], "profiles": []}
    doc = json.loads(path.read_text())
    for k in ("benchmarks", "suites", "profiles"):
        doc.setdefault(k, [])
    return doc


def merge(entries, new):
    by = {e["name"]: e for e in entries}
    by[new["name"]] = new
    return list(by.values())


def save(path, doc, order):
    rank = {n: i for i, n in enumerate(order)}
    for k in ("benchmarks", "suites", "profiles"):
        doc[k].sort(key=lambda e: rank.get(e["name"], len(rank)))
    doc["growth"] = B.growth(doc["benchmarks"])
    pathlib.Path(path).parent.mkdir(parents=True, exist_ok=True)
    tmp = pathlib.Path(str(path) + ".tmp")
    tmp.write_text(json.dumps(doc, indent=1, ensure_ascii=False) + "\n")
    tmp.replace(path)


def render(results, check):
    text = P.render(load(results))
    if check:
        if not P.DOC.is_file() or P.DOC.read_text() != text:
            print(f"bench: {P.DOC.relative_to(ROOT)} does not match {results}; run scripts/bench.py --render "
                  f"and commit it", file=sys.stderr)
            return 1
        return 0
    P.DOC.write_text(text)
    print(f"bench: rendered {P.DOC.relative_to(ROOT)}")
    return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("names", nargs="*", metavar="NAME", help="benchmarks or suites (default: every scene)")
    ap.add_argument("--suites", action="store_true", help="also run every solver and SDF suite")
    ap.add_argument("--profile", action="store_true", help="perf profiles of the two slowest stored scenes")
    ap.add_argument("--threads", type=int, default=os.cpu_count(), help="TBB threads (default: every core)")
    ap.add_argument("--build", default=str(ROOT / "build"), help="build folder whose drivers run")
    ap.add_argument("--results", default=str(RESULTS))
    ap.add_argument("--work", default=str(ROOT / "build" / "bench-work"))
    ap.add_argument("--render", action="store_true")
    ap.add_argument("--check", action="store_true", help="with --render: fail if the doc is stale")
    ap.add_argument("--list", action="store_true")
    args = ap.parse_args()
    scenes, suites = B.benchmark_set(), B.suite_set()
    order = [b["name"] for b in scenes] + [s["name"] for s in suites]
    if args.list:
        for b in scenes:
            print(f"{b['name']}: {b['group']}, {b['resolution']}")
        for s in suites:
            print(f"{s['name']} (suite): {s['about']}")
        return 0
    if args.render:
        return render(args.results, args.check)
    unknown = [n for n in args.names if n not in order]
    if unknown:
        ap.error(f"no benchmark or suite {', '.join(unknown)} (known: {', '.join(order)})")
    if args.threads < 1:
        ap.error("--threads must be at least 1")
    binary = pathlib.Path(args.build) / "drivers" / "capillary-run"
    if not binary.is_file():
        ap.error(f"{binary} is not built (scripts/setup.sh builds it)")
    doc = load(args.results)
    picked = args.names or ([b["name"] for b in scenes] + ([s["name"] for s in suites] if args.suites else []))
    if args.profile and not args.names:
        picked = []
    failed = []
    t0 = time.monotonic()
    for spec in scenes:
        if spec["name"] in picked:
            print(f"bench: {spec['name']} ...", end="", flush=True)
            rec = B.run_benchmark(spec, args.work, binary, args.threads)
            doc["benchmarks"] = merge(doc["benchmarks"], rec)
            save(args.results, doc, order)
            if rec["status"] == "ok":
                print(f" {rec['seconds_per_substep']:.3g} s/substep, {rec['substeps']} substeps, "
                      f"{rec['particle_substeps_per_second']:.3g} particle-substeps/s")
            else:
                print(f" FAILED: {rec.get('error')}")
                failed.append(spec["name"])
    for suite in suites:
        if suite["name"] in picked:
            print(f"bench: suite {suite['name']} ...", end="", flush=True)
            rec = B.run_suite(suite, args.build, args.work)
            doc["suites"] = merge(doc["suites"], rec)
            save(args.results, doc, order)
            print(f" {rec['status']}" + (f": {rec.get('error')}" if rec["status"] != "ok" else f", {len(rec['rows'])} rows"))
            if rec["status"] != "ok":
                failed.append(suite["name"])
    if args.profile:
        done = [b for b in doc["benchmarks"] if b.get("status") == "ok"]
        slowest = sorted(done, key=lambda b: -b["seconds_per_substep"])[:2]
        for b in slowest:
            spec = next(s for s in scenes if s["name"] == b["name"])
            print(f"bench: profiling {spec['name']} ...", end="", flush=True)
            rec = B.profile(spec, args.work, binary, args.threads)
            doc["profiles"] = merge(doc["profiles"], rec)
            save(args.results, doc, order)
            print(" done" if "functions" in rec else f" FAILED: {rec.get('error')}")
    if pathlib.Path(args.results) == RESULTS:
        render(args.results, check=False)
    print(f"bench: {len(failed)} failed in {time.monotonic() - t0:.0f} s" + (": " + ", ".join(failed) if failed else ""))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
