"""``hydrosleigh warm-cache``: compile the numba engine's kernels once, after installing."""

from __future__ import annotations

__all__ = ["register", "run", "warm_cache"]


def register(subparsers) -> None:
    parser = subparsers.add_parser(
        "warm-cache", help="compile the kernels of engine='numba' into numba's on-disk cache (once, after install)",
        description="Compile every kernel of the compiled engine (the [fast] extra, numba) by running each batch "
                    "path once on a few cases, so that numba's on-disk cache holds them and the first compiled call "
                    "of a later session loads them instead of compiling. Run it once after installing or "
                    "upgrading; it takes about 20 s.",
    )
    parser.set_defaults(handler=run)


def run(args) -> int:
    seconds = warm_cache()
    print(f"hydrosleigh warm-cache: the compiled kernels are in numba's cache ({seconds:.1f} s)")
    return 0


def warm_cache() -> float:
    """Compile every kernel of the numba engine (or load it from numba's on-disk cache) by running each batch
    path once on a few cases: asymptotics with and without initial data and with circulation, trajectories on
    a uniform and on a general grid, and one sleigh's trajectory on both grids. Run once after installing
    (``hydrosleigh warm-cache``) so that the first compiled call of a session loads the cache instead of
    compiling (about 20 s on a shared 2-core machine).
    Returns the seconds it took.

    Raises
    ------
    OptionalDependencyError
        Without numba (the ``[fast]`` extra).
    """
    import time

    import numpy as np

    from ..batch import asymptotics, trajectories
    from ..sleigh import PlanarInertia, PlanarSleigh
    from ..sleigh.engine import select_engine

    started = time.perf_counter()
    select_engine("numba", 0)
    inertias = np.array([[[2.0, -0.3, 0.4], [-0.3, 3.0, 0.5], [0.4, 0.5, 4.0]],
                         [[2.0, -0.3, 0.4], [-0.3, 3.0, 0.0], [0.4, 0.0, 4.0]]])
    omega0, v10 = np.array([0.3, -1.0]), np.array([-1.0, 2.0])
    asymptotics(inertias, engine="numba")
    asymptotics(inertias, omega0, v10, engine="numba")
    asymptotics(inertias, omega0, v10, engine="numba", circulation=0.1)
    trajectories(inertias, omega0, v10, np.linspace(-2.0, 2.0, 21), engine="numba")
    trajectories(inertias, omega0, v10, np.array([-3.0, -0.5, 0.0, 0.25, 4.0]), engine="numba")
    sleigh = PlanarSleigh(PlanarInertia.from_matrix(inertias[0]))  # the single case's own Python around the loop
    sleigh.trajectory(0.3, -1.0, np.linspace(-2.0, 2.0, 21), engine="numba")
    sleigh.trajectory(0.3, -1.0, np.array([-3.0, -0.5, 0.0, 0.25, 4.0]), engine="numba")
    return time.perf_counter() - started
