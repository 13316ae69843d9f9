#!/usr/bin/python3
"""Plots of the viscosity validation (docs/method-notes.md, "Viscosity").

Runs the physics tests that measure plane Poiseuille flow and the viscous drop's decay,
reads the numbers they print, and draws docs/figures/viscosity_validation.png: the
Poiseuille error against cells across the gap, and the l = 2 decay rate against mu beside
the exact normal mode (Chandrasekhar) and its small-Oh limit, Lamb's 5 mu/(rho R^2).

    /usr/bin/python3 scripts/plot_viscosity_validation.py [build/tests/physics/capillary_physics_tests]
"""
import re
import subprocess
import sys
from pathlib import Path

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

root = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(root / "scripts/foam"))
from capfoam.analytic import viscous_drop_mode  # noqa: E402
binary = Path(sys.argv[1]) if len(sys.argv) > 1 else root / "build/tests/physics/capillary_physics_tests"
if not binary.exists():
    sys.exit(f"plot_viscosity_validation: {binary} not found (build first: scripts/setup.sh)")
out = subprocess.run([str(binary), "--gtest_filter=Viscosity.PlanePoiseuilleProfile:ViscousDrop.*"],
                     capture_output=True, text=True, cwd=root).stdout
pois = [(int(n), float(e)) for n, e in
        re.findall(r"Poiseuille, (\d+) cells across: .* max error ([\d.]+)% of the peak", out)]
lamb = [(float(m), float(r)) for m, r in
        re.findall(r"mu = ([\d.]+) Pa s, R/dx = 12 .* decay rate ([\d.]+) 1/s vs exact", out)]
if len(pois) < 3 or len(lamb) < 2:
    sys.exit("plot_viscosity_validation: the tests did not print the expected lines:\n" + out)

fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
n, e = zip(*pois)
a.loglog(n, e, "o-", label="measured (slab 24 H)")
a.loglog(n, [e[0] * (n[0] / k) ** 2 for k in n], "k--", lw=0.8, label="second order")
a.axhline(2, color="r", lw=0.8, label="issue: 2% at 16")
a.set_xlabel("cells across the gap")
a.set_ylabel("max |v - v_exact| / v_max (%)")
a.set_title("Plane Poiseuille flow")
a.legend()
mu, rate = zip(*lamb)
grid = [max(mu) * 1.1 * k / 40 for k in range(1, 41)]
b.plot(mu, rate, "o", label="measured decay rate")
b.plot(grid, [viscous_drop_mode(0.002, 1000, m, 0.072)[0] for m in grid], "k-",
       label="exact normal mode (Chandrasekhar)")
b.plot([0] + grid, [5 * m / (1000 * 0.002 ** 2) for m in [0] + grid], "k:", label="Lamb 5 mu/(rho R^2)")
b.set_xlabel("mu (Pa s)")
b.set_ylabel("l = 2 decay rate (1/s)")
b.set_title("Viscous drop, R/dx = 12")
b.legend()
fig.tight_layout()
target = root / "docs/figures/viscosity_validation.png"
target.parent.mkdir(parents=True, exist_ok=True)
fig.savefig(target, dpi=110)
print(f"plot_viscosity_validation: wrote {target}")
