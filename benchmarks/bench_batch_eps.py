"""The generic 3D engine in batch: 100 underwater sleighs (se(3), one fin constraint) at once.

Run: ``PYTHONPATH=src python benchmarks/bench_batch_eps.py``. Baseline: a loop of
:func:`hydrosleigh.simulate.integrate` (SciPy DOP853, rtol=1e-10, atol=1e-12) over a subset, scaled to the
batch; the batch integrator uses the same method and tolerances per system.
"""

from __future__ import annotations

import sys

import numpy as np
from _common import ATOL, RTOL, best_time, row

from hydrosleigh import EPSSystem
from hydrosleigh.batch_eps import integrate_many
from hydrosleigh.simulate import integrate

SYSTEMS = 100
LOOP = 10


def _problem():
    rng = np.random.default_rng(7)
    systems, xi0 = [], []
    for _ in range(SYSTEMS):
        a = rng.normal(size=(6, 6))
        system = EPSSystem.underwater_sleigh(a @ a.T + 6.0 * np.eye(6), rng.normal(size=3))
        systems.append(system)
        xi0.append(system.velocity(system.project(system.momentum(rng.normal(size=6)))))
    return systems, np.array(xi0)


def run() -> list[dict]:
    systems, xi0 = _problem()
    t = np.linspace(0.0, 10.0, 101)
    rows = []
    for project in (True, False):
        seconds, out = best_time(lambda p=project: integrate_many(systems, xi0, t, rtol=RTOL, atol=ATOL, project=p),
                                 repeats=2, budget=30.0)
        loop_s, loop = best_time(lambda p=project: [integrate(s, x, t, rtol=RTOL, atol=ATOL, project=p)
                                                    for s, x in zip(systems[:LOOP], xi0[:LOOP], strict=True)],
                                 repeats=1)
        difference = max(float(np.max(np.abs(out.mu[i] - loop[i].mu)) / np.max(np.abs(loop[i].mu)))
                         for i in range(LOOP))
        drift = max(out.trajectory(i).energy_drift for i in range(SYSTEMS))
        residual = float(np.max(np.abs(out.constraint_residual)))
        label = "projected" if project else "unprojected"
        rows.append(row(f"{SYSTEMS} se(3) EPS systems, {label}", f"batch_eps.integrate_many(project={project})",
                        seconds, f"loop of simulate.integrate(project={project}) (x {SYSTEMS} from {LOOP})",
                        loop_s * SYSTEMS / LOOP, ">= 10x", f"|mu - loop| <= {difference:.0e} rel",
                        f"energy drift {drift:.0e}, constraint {residual:.0e}"))
    return rows


if __name__ == "__main__":
    from run_all import print_table

    print_table(run())
    sys.exit(0)
