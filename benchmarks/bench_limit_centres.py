"""Asymptotic data with initial data (the limit centres) for many sleighs: issue 14's row.

Run: ``PYTHONPATH=src python benchmarks/bench_limit_centres.py``. Measured: ``batch.asymptotics`` with
``omega0, v10`` (every field and both limit centres) per engine. Peers, in the same run: a loop of
``PlanarSleigh.asymptotics(omega0, v10)`` and the Gauss quadrature of the drift of C to ``T_CUT`` that the
batch used before (``sleigh.trajectory.limit_centres``), both timed on a subset and scaled. The floor is the
closed-form limit-centre kernel alone (``kernels.limit_centres``, NumPy) on the same solutions.
"""

from __future__ import annotations

import sys

import numpy as np
from _common import best_time, random_designs, row

from hydrosleigh import PlanarInertia, PlanarSleigh, batch
from hydrosleigh.sleigh import centres, trajectory

RECORDS = 1_000_000
LOOP = 500
QUADRATURE = 20_000


def _data():
    inertias = random_designs(RECORDS, seed=3)
    rng = np.random.default_rng(2)
    return inertias, rng.uniform(-1.0, 1.0, RECORDS), rng.uniform(-2.0, 2.0, RECORDS)


def _solutions(inertias, omega0, v10):
    """The transition solutions of the records as batch.asymptotics builds them (SolutionArrays)."""
    tensors = batch.v.tensors(inertias)
    cases = batch._cases(tensors, omega0, v10, 0.0, 0.0, 0.0)
    rows = np.flatnonzero(cases.regime == batch.TRANSITION)
    return cases.record(rows)


def run() -> list[dict]:
    inertias, omega0, v10 = _data()

    def loop():
        return [PlanarSleigh(PlanarInertia.from_matrix(inertias[i])).asymptotics(omega0[i], v10[i])
                for i in range(LOOP)]

    loop_s, singles = best_time(loop, repeats=1)
    loop_s *= RECORDS / LOOP
    sol = _solutions(inertias, omega0, v10)
    part = sol.take(np.arange(QUADRATURE))
    quadrature_s, quadrature = best_time(lambda: trajectory.limit_centres(part, "numpy"), repeats=1)
    quadrature_s *= len(sol) / QUADRATURE
    floor_s, series = best_time(lambda: _floor(sol), repeats=3)
    radius = np.maximum(1.0, np.abs(sol.L1 / sol.Z))[:QUADRATURE, None]
    agreement = float(np.max(np.abs(series[:QUADRATURE] - quadrature) / radius))
    rows = []
    for engine in _engines(inertias[:10], omega0[:10], v10[:10]):
        seconds, out = best_time(lambda e=engine: batch.asymptotics(inertias, omega0, v10, engine=e), repeats=3,
                                 budget=20.0)
        worst = max(abs(out["limit_center_x"][i] - singles[i].limit_centers[1][0]) for i in range(LOOP)
                    if singles[i].limit_centers is not None)
        title = f"{RECORDS} asymptotic records with initial data (limit centres)"
        measured = f"batch.asymptotics(omega0, v10, engine={engine!r})"
        note = f"{RECORDS / seconds:.2e} records/s"
        rows.append(row(title, measured, seconds, f"loop of PlanarSleigh.asymptotics(omega0, v10) (x {RECORDS} "
                        f"from {LOOP})", loop_s, ">= 1e6 records/s (NumPy)", f"|batch - single| <= {worst:.0e}",
                        note))
        rows.append(row(title, measured, seconds, f"Gauss quadrature of the drift to T_CUT (x {len(sol)} from "
                        f"{QUADRATURE})", quadrature_s, "faster", f"|series - quadrature| <= {agreement:.0e} of "
                        "max(1, radius)", note))
    rows.append(row(f"{len(sol)} limit-centre pairs (floor)", "kernels.limit_centres, NumPy, alone", floor_s,
                    "the whole batch.asymptotics(omega0, v10), NumPy", rows[0]["seconds"], "the floor",
                    note=f"{len(sol) / floor_s:.2e} pairs/s"))
    return rows


def _floor(sol):
    """The series kernel alone (``sleigh.centres._series``, NumPy) into a ``(4, n)`` array: ``(n, 4)`` centres."""
    out = np.empty((4, len(sol)))
    centres._series(sol, "numpy", out)
    return out.T


def _engines(*args) -> list[str]:
    try:
        import numba  # noqa: F401
    except ImportError:
        return ["numpy"]
    batch.asymptotics(*args, engine="numba")  # compile (or load the cache) outside the timing
    return ["numpy", "numba"]


if __name__ == "__main__":
    from run_all import print_table

    print_table(run())
    sys.exit(0)
