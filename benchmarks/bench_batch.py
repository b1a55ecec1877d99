"""Batches: 10,000 exact trajectories and 1,000,000 asymptotic records against Python loops.

Run: ``PYTHONPATH=src python benchmarks/bench_batch.py``. Baselines, measured on a subset in the same run
and scaled to the full count: a loop of ``solve_ivp(DOP853, rtol=1e-10, atol=1e-12)`` on the 5-state
planar system (trajectories); a loop of ``PlanarSleigh(...).asymptotics()`` (asymptotic data).
"""

from __future__ import annotations

import sys

import numpy as np
from _common import best_time, random_designs, row, solve_planar

from hydrosleigh import PlanarInertia, PlanarSleigh, batch

TRAJECTORIES = 10_000
RECORDS = 1_000_000
LOOP_TRAJECTORIES = 40
LOOP_RECORDS = 2_000
CHUNK = 10_000


def trajectories() -> list[dict]:
    inertias = random_designs(TRAJECTORIES, seed=1)
    rng = np.random.default_rng(2)
    omega0, v10 = rng.uniform(-1.0, 1.0, TRAJECTORIES), rng.uniform(-2.0, 2.0, TRAJECTORIES)
    t = np.linspace(-20.0, 20.0, 201)

    def loop():
        return [solve_planar(PlanarInertia.from_matrix(inertias[i]), omega0[i], v10[i], t)
                for i in range(LOOP_TRAJECTORIES)]

    loop_s, runs = best_time(loop, repeats=1)
    rows = []
    for engine in _engines():
        seconds, out = best_time(lambda e=engine: batch.trajectories(inertias, omega0, v10, t, engine=e),
                                 repeats=2, budget=20.0)
        worst = 0.0
        for i in range(LOOP_TRAJECTORIES):
            single = PlanarSleigh(PlanarInertia.from_matrix(inertias[i])).trajectory(omega0[i], v10[i], t)
            worst = max(worst, float(np.max(np.abs(out.x[i] - single.x))),
                        float(np.max(np.abs(out.y[i] - single.y))))
        deviation = max(float(np.max(np.abs(out.x[i] - runs[i][3]))) for i in range(LOOP_TRAJECTORIES))
        rows.append(row(f"{TRAJECTORIES} exact trajectories, 201 samples", f"batch.trajectories(engine={engine!r})",
                        seconds, f"loop of solve_ivp DOP853 (x {TRAJECTORIES} from {LOOP_TRAJECTORIES})",
                        loop_s * TRAJECTORIES / LOOP_TRAJECTORIES, ">= 200x",
                        f"|batch - single| <= {worst:.0e}", f"|batch - DOP853| <= {deviation:.0e}"))
    return rows


def _engines() -> list[str]:
    try:
        import numba  # noqa: F401
    except ImportError:
        return ["numpy"]
    inertia = random_designs(1)
    batch.asymptotics(inertia, engine="numba")  # compile (or load the cache) outside the timing
    batch.trajectories(inertia, [0.3], [-1.0], np.linspace(-1.0, 1.0, 11), engine="numba")
    return ["numpy", "numba"]


def asymptotics() -> list[dict]:
    inertias = random_designs(RECORDS, seed=3)

    def loop():
        return [PlanarSleigh(PlanarInertia.from_matrix(m)).asymptotics() for m in inertias[:LOOP_RECORDS]]

    loop_s, _ = best_time(loop, repeats=1)
    baseline_s = loop_s * RECORDS / LOOP_RECORDS
    rows = []
    for engine in _engines():
        seconds, _ = best_time(lambda engine=engine: batch.asymptotics(inertias, engine=engine), repeats=5)
        chunked_s, _ = best_time(lambda engine=engine: [batch.asymptotics(inertias[i:i + CHUNK], engine=engine)
                                                        for i in range(0, RECORDS, CHUNK)], repeats=3)
        rows.append(row(f"{RECORDS} asymptotic records", f"batch.asymptotics, engine={engine}", seconds,
                        f"loop of PlanarSleigh.asymptotics (x {RECORDS} from {LOOP_RECORDS})", baseline_s,
                        ">= 1e7 records/s", f"{RECORDS / seconds:.2e} records/s",
                        f"{RECORDS / chunked_s:.2e} records/s in chunks of {CHUNK}"))
    return rows


def run() -> list[dict]:
    return trajectories() + asymptotics()


if __name__ == "__main__":
    from run_all import print_table

    print_table(run())
    sys.exit(0)
