"""Issue 9's rows, timed in whatever source tree is on ``PYTHONPATH`` (run by ``compare_revisions.py``).

Only API that every revision since round 1 has is used; the helpers of ``_common.py`` (this tree's) import
``hydrosleigh`` from the tree under test. Prints one JSON object: seconds per row (medians),
and the solve_ivp DOP853 baseline of the exact-trajectory rows measured in the same process.
"""

from __future__ import annotations

import inspect
import json
import sys

import numpy as np
from _common import interleaved, random_designs, solve_planar

OMEGA0, V10 = 0.3, -1.0


def median_time(function, rounds: int) -> float:
    """The median of ``rounds`` calls after a warm-up (:func:`_common.interleaved` of one function)."""
    return interleaved({"row": function}, rounds=rounds)["row"]


def main(which: list[str]) -> dict:
    from hydrosleigh import PlanarSleigh, batch
    from hydrosleigh.scenario import load_scenario
    from hydrosleigh.sleigh.explicit import explicit_solution
    from hydrosleigh.sleigh.trajectory import exact_state

    inertia = load_scenario(None).inertia
    sleigh = PlanarSleigh(inertia)
    t = np.linspace(-40.0, 40.0, 1001)
    exact_state(explicit_solution(inertia, OMEGA0, V10), np.linspace(-1.0, 1.0, 11), engine="numba")
    out: dict[str, float] = {}
    if "single" in which:
        out["DOP853, 1001 samples (baseline)"] = median_time(lambda: solve_planar(inertia, OMEGA0, V10, t), 5)
        for engine in ("numpy", "numba"):
            out[f"exact_state(engine={engine!r}), 1001 samples"] = median_time(
                lambda e=engine: exact_state(explicit_solution(inertia, OMEGA0, V10), t, engine=e), 300)
        out["PlanarSleigh.trajectory (default engine), 1001 samples"] = median_time(
            lambda: sleigh.trajectory(OMEGA0, V10, t), 300)
        # like for like: round 1's trajectory took no engine and ran numba whenever it was installed
        numba = {"engine": "numba"} if "engine" in inspect.signature(sleigh.trajectory).parameters else {}
        out["PlanarSleigh.trajectory with numba (round 1: its default), 1001 samples"] = median_time(
            lambda: sleigh.trajectory(OMEGA0, V10, t, **numba), 300)
    if "batch" in which:
        n = 3000
        tensors, rng = random_designs(n, seed=1), np.random.default_rng(2)
        omega0, v10 = rng.uniform(-1.0, 1.0, n), rng.uniform(-2.0, 2.0, n)
        grid = np.linspace(-20.0, 20.0, 201)
        batch.trajectories(tensors[:10], omega0[:10], v10[:10], grid, engine="numba")
        for engine in ("numpy", "numba"):
            out[f"batch.trajectories(engine={engine!r}), per case of 201 samples"] = median_time(
                lambda e=engine: batch.trajectories(tensors, omega0, v10, grid, engine=e), 5) / n
    if "asymptotics" in which:
        n = 1_000_000
        tensors = random_designs(n, seed=3)
        batch.asymptotics(tensors[:10], engine="numba")
        for engine in ("numpy", "numba"):
            out[f"batch.asymptotics(engine={engine!r}), 1e6 records"] = median_time(
                lambda e=engine: batch.asymptotics(tensors, engine=e), 5)
    if "eps" in which:
        out.update(_eps_rows())
    if "added" in which:
        out.update(_added_rows())
    return out


def _eps_rows() -> dict:
    """``batch_eps.integrate_many`` of bench_batch_eps.py's 100 underwater sleighs, projected and not."""
    from bench_batch_eps import _problem

    from hydrosleigh.batch_eps import integrate_many

    systems, xi0 = _problem()
    t = np.linspace(0.0, 10.0, 101)
    return {f"batch_eps.integrate_many(project={p}), 100 se(3) systems": median_time(
        lambda p=p: integrate_many(systems, xi0, t, rtol=1e-10, atol=1e-12, project=p), 3) for p in (True, False)}


def _added_rows() -> dict:
    """``added_inertia`` (boundary integral, adaptive) of bench_added_inertia.py's three shapes."""
    from hydrosleigh.inertia.added import added_inertia
    from hydrosleigh.shapes import Ellipse, Naca4, Polygon

    shapes = {"ellipse": Ellipse((2.0, 1.0), (0.3, -0.5), 0.7),
              "square": Polygon([(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)]), "NACA 0012": Naca4("0012")}
    return {f"added_inertia({name}, boundary integral)": median_time(
        lambda s=shape: added_inertia(s, method="boundary-integral"), 3) for name, shape in shapes.items()}


if __name__ == "__main__":
    print(json.dumps(main(sys.argv[1:] or ["single", "batch", "asymptotics", "eps", "added"])))
