"""One exact planar trajectory (1001 samples across the transition) against SciPy's DOP853.

Run: ``PYTHONPATH=src python benchmarks/bench_exact.py``. The baseline integrates the 5-state system
(omega, v1, phi, x, y) with ``solve_ivp(method="DOP853", rtol=1e-10, atol=1e-12)``; the reference for the
error is DOP853 at ``rtol=1e-13, atol=1e-15``; errors are the largest position error over the samples,
relative to the limit radius |L1/Z| (eq. rad).
"""

from __future__ import annotations

import sys

import numpy as np
from _common import best_time, row, solve_planar

from hydrosleigh import PlanarSleigh
from hydrosleigh.scenario import load_scenario
from hydrosleigh.sleigh.explicit import explicit_solution
from hydrosleigh.sleigh.trajectory import exact_state

OMEGA0, V10 = 0.3, -1.0


def run() -> list[dict]:
    inertia = load_scenario(None).inertia  # the built-in elliptic sleigh
    sleigh = PlanarSleigh(inertia)
    t = np.linspace(-40.0, 40.0, 1001)  # T = A t + tau0 spans about -40 .. 40
    radius = abs(inertia.L1 / inertia.Z)
    reference = solve_planar(inertia, OMEGA0, V10, t, rtol=1e-13, atol=1e-15)

    def error(x, y):
        return f"{np.max(np.hypot(x - reference[3], y - reference[4])) / radius:.1e} r"

    baseline_s, scipy_run = best_time(lambda: solve_planar(inertia, OMEGA0, V10, t), repeats=5)

    baseline = "solve_ivp DOP853 (5 states)"
    target = ">= 100x, error <= 1e-10 r"
    rows = []
    for engine in _engines():
        seconds, state = best_time(lambda e=engine: exact_state(explicit_solution(inertia, OMEGA0, V10), t, engine=e),
                                   repeats=100)
        rows.append(row("exact trajectory, 1001 samples", f"exact_state(engine={engine!r}): omega, v1, phi, x, y",
                        seconds, baseline, baseline_s, target, error(state[3], state[4]),
                        f"DOP853 itself: {error(scipy_run[3], scipy_run[4])}"))
    full_s, traj = best_time(lambda: sleigh.trajectory(OMEGA0, V10, t), repeats=50)
    rows.append(row("exact trajectory, 1001 samples", "PlanarSleigh.trajectory (Trajectory: + mu, multipliers)",
                    full_s, baseline, baseline_s, target, error(traj.x, traj.y)))
    return rows


def _engines() -> list[str]:
    try:
        import numba  # noqa: F401
    except ImportError:
        return ["numpy"]
    exact_state(explicit_solution(load_scenario(None).inertia, OMEGA0, V10), np.linspace(-1.0, 1.0, 11),
                engine="numba")  # compile (or load the cache) outside the timing
    return ["numpy", "numba"]


if __name__ == "__main__":
    from run_all import print_table

    print_table(run())
    sys.exit(0)
