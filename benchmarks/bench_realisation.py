"""The friction realisation of the blade (issue 12): one stiff trajectory at chi = 1e2, 1e4, 1e6.

Run: ``PYTHONPATH=src python benchmarks/bench_realisation.py``. The DESIGN.md tensor, data
``(omega0, v10) = (0.3, -1.0)``, ``t`` in [0, 10] (201 samples), ``rtol = 1e-10``, ``atol = 1e-12``.
Measured: SciPy Radau and LSODA with the analytic Jacobian, and the first-order slow-manifold approximation
(DOP853 on two slow momenta); baseline: explicit DOP853 on the full system, where it still runs (its step
is bounded by stability, ``~ N_eff / chi``: at chi = 1e6 about 1e7 steps, not run; Radau is the baseline
there). Accuracy: the largest velocity error against Radau at rtol = 1e-13 (for the slow manifold: its
O(1/chi^2) model error).
"""

from __future__ import annotations

import sys

import numpy as np
from _common import ATOL, RTOL, best_time, row

import hydrosleigh as hs

INERTIA = hs.PlanarInertia(J=5.0, L1=1.5, L2=0.9, M=6.1, N=14.2, Z=4.4)
T = np.linspace(0.0, 10.0, 201)
EXPLICIT_LIMIT = 1e4  # DOP853 needs ~ chi steps per unit time: beyond this it is not run


def _error(traj, reference) -> float:
    return float(np.max(np.abs(traj.xi - reference.xi)))


def run() -> list[dict]:
    rows = []
    for chi in (1e2, 1e4, 1e6):
        sleigh = hs.FrictionSleigh(INERTIA, friction=chi)
        reference = sleigh.trajectory(0.3, -1.0, T, method="Radau", rtol=1e-13, atol=1e-15)
        if chi <= EXPLICIT_LIMIT:
            base_s, base = best_time(lambda s=sleigh: s.trajectory(0.3, -1.0, T, method="DOP853", rtol=RTOL,
                                                                   atol=ATOL), repeats=1, budget=60.0)
            baseline, note = "explicit DOP853 (no Jacobian)", f"DOP853 error {_error(base, reference):.0e}"
        timed = {}
        for method in ("Radau", "LSODA"):
            timed[method] = best_time(lambda s=sleigh, m=method: s.trajectory(0.3, -1.0, T, method=m, rtol=RTOL,
                                                                              atol=ATOL), repeats=2, budget=20.0)
        if chi > EXPLICIT_LIMIT:
            base_s, baseline = timed["Radau"][0], "Radau (explicit DOP853 not run: ~1e7 steps)"
            note = ""
        for method, (seconds, traj) in timed.items():
            rows.append(row(f"friction sleigh, chi = {chi:.0e}, t in [0, 10]", f"{method} + analytic Jacobian",
                            seconds, baseline, base_s, "runs at every chi",
                            f"|xi - ref| = {_error(traj, reference):.0e}", note))
        seconds, slow = best_time(lambda s=sleigh: s.trajectory(0.3, -1.0, T, method="slow-manifold", rtol=RTOL,
                                                                atol=ATOL), repeats=3, budget=10.0)
        rows.append(row(f"friction sleigh, chi = {chi:.0e}, t in [0, 10]", "slow-manifold approximation", seconds,
                        baseline, base_s, "error ~ 1/chi^2", f"|xi - ref| = {_error(slow, reference):.0e}",
                        "model error of the first-order slow manifold (with the initial layer)"))
    return rows


if __name__ == "__main__":
    from run_all import print_table

    print_table(run())
    sys.exit(0)
