"""Case descriptions (cases/<name>/case.json), variants and work folders.

A case.json says what the tooling needs to know about a case beyond its input files:

  {"name": "sessile-drop",
   "kind": "drop" | "rise" | "sphere" | "slot" | "puddle"   the frame metrics (metrics.py,
           | "pour" (retention.py) | "channel" (channel.py) | "flow" | "impact" (stats only)
   "physics": {...},                        sigma, rho, theta, R0, ... (SI, degrees)
   "geometry": {"wall_point": [..], "wall_normal": [..], "axis_point": [..],
                "openfoam_axisymmetric": true, "wedge_degrees": 5, ...},
   "default_variant": "theta60",
   "variants": {"theta30": {"physics": {...}, "geometry": {...},
                            "openfoam": {caseParameters key: value},
                            "openfoam_files": {"system/blockMeshDict": "system/blockMeshDict.wedge"},
                            "capillary": {scene key.path: value}}, ...},
   "openfoam": {"full_run": "what the full run is"}}

A variant's "physics" and "geometry" override the case's (merged key by key), its
"openfoam" entries are written into the work copy's system/caseParameters, its
"openfoam_files" replace files of the copy (destination: source, both in openfoam/), its
"capillary" entries become --set overrides.
"""
import json
import os
import pathlib

ROOT = pathlib.Path(__file__).resolve().parents[3]
CASES = ROOT / "cases"


def foam_env():
    """Environment for Debian's OpenFOAM v1912 (its etc/bashrc is broken; binaries are on PATH)."""
    env = dict(os.environ)
    env.setdefault("WM_PROJECT_DIR", "/usr/share/openfoam")
    env.setdefault("FOAM_ETC", env["WM_PROJECT_DIR"] + "/etc")
    env.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
    env.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
    return env


def case_names():
    """Every case with a case.json."""
    return sorted(p.parent.name for p in CASES.glob("*/case.json"))


def foam_case_names():
    """The cases that carry an interFoam setup (cases/<name>/openfoam/)."""
    return [n for n in case_names() if (CASES / n / "openfoam").is_dir()]


class Case:
    """One case with one variant applied."""

    def __init__(self, name, variant=None):
        self.name = name
        self.dir = CASES / name
        path = self.dir / "case.json"
        if not path.is_file():
            raise SystemExit(f"no such case '{name}' (known: {', '.join(case_names())})")
        self.spec = json.loads(path.read_text())
        variants = self.spec.get("variants", {})
        self.variant = variant or self.spec.get("default_variant")
        if self.variant is not None and self.variant not in variants:
            raise SystemExit(f"case {name}: no variant '{self.variant}' "
                             f"(known: {', '.join(variants) or 'none'})")
        v = variants.get(self.variant, {}) if self.variant else {}
        self.kind = self.spec["kind"]
        self.physics = {**self.spec.get("physics", {}), **v.get("physics", {})}
        self.geometry = _merge(self.spec.get("geometry", {}), v.get("geometry", {}))
        self.openfoam_params = dict(v.get("openfoam", {}))
        self.openfoam_files = dict(v.get("openfoam_files", {}))
        self.capillary_sets = dict(v.get("capillary", {}))

    @property
    def label(self):
        return self.name + (f"-{self.variant}" if self.variant else "")

    def variants(self):
        return list(self.spec.get("variants", {}))

    def work_dir(self, work_root):
        """Work folder of this case+variant: WORK/<case>[-<variant>]/ (openfoam/ and capillary/ inside)."""
        return pathlib.Path(work_root).resolve() / self.label


def _merge(base, over):
    """base with over's entries, sub-dictionaries merged key by key."""
    out = dict(base)
    for k, v in over.items():
        out[k] = _merge(out[k], v) if isinstance(v, dict) and isinstance(out.get(k), dict) else v
    return out


def default_work_root():
    return pathlib.Path(os.environ.get("CAPILLARY_FOAM_WORK", ROOT / "build" / "foam-work"))


def check_outside_cases(path):
    """Refuse to write into cases/ (runs always go to a copy)."""
    p = pathlib.Path(path).resolve()
    if p == CASES or CASES in p.parents:
        raise SystemExit(f"refusing to write into {p}: work folders must be outside cases/")
