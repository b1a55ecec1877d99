"""The one place where ``engine`` is resolved to a backend: ``"numpy"``, ``"numba"`` or ``"auto"``.

``engine`` only selects how the kernels of :mod:`hydrosleigh.kernels` run, never what they compute:
``"numpy"`` calls them on arrays, ``"numba"`` runs their compiled versions (the optional extra ``[fast]``;
compiled once, then cached on disk). The results agree to rounding (``tests/test_kernels_engines.py``).

The auto rule: ``"auto"`` is ``"numba"`` when the work of the call is at least the break-even of its kind in
:data:`AUTO_NUMBA_WORK` and numba is installed; else ``"numpy"``, and numba is not even imported. The rule
depends on the work only, never on what the process did before, so that a result does not change with the
history of the process (a sweep resumed in worker processes is identical to the uninterrupted run). Once
loaded, the compiled kernels are faster than the NumPy ones at every size measured, but importing numba and
loading the cached kernels costs about a second (0.4 s of it numba's import), which only large work repays.
The thresholds are the break-evens measured in fresh processes on a shared 2-core Xeon (2026-12-15, medians
of 3; ``benchmarks/bench_startup.py`` prints the comparison at each threshold), where the first large call of
either engine also pays the page faults of its fresh output memory:

- ``"asymptotics"`` (records of ``batch.asymptotics``): 2e6 records (at 1e6 NumPy took 0.9-1.2 s and numba
  2.0-3.0 s, at 4e6 4.2 s and 2.0 s);
- ``"trajectories"`` (cases times samples of ``batch.trajectories``, the whole call, chunks included): 4e6
  samples (201-sample cases: 1.76 s NumPy, 1.72 s numba);
- ``"trajectory"`` (samples of one exact trajectory): 1e7 samples (4.1-9.8 s NumPy, 5.3-6.2 s numba);
- ``"circulation"`` (records of the circulation's asymptotic data): never, since the compiled kernels are no
  faster there per record (``benchmarks/bench_circulation.py``).

``tests/test_kernels_engines.py`` checks that small work does not import numba.
"""

from __future__ import annotations

import math

import numpy as np

from ..errors import HydrosleighError
from ..kernels._jit import compiled, numba_available

__all__ = ["AUTO_NUMBA_WORK", "ENGINES", "evaluate", "evaluate_blocks", "runs_compiled", "select_engine"]

ENGINES = ("auto", "numpy", "numba")
AUTO_NUMBA_WORK = {"asymptotics": 2_000_000, "trajectories": 4_000_000, "trajectory": 10_000_000,
                   "circulation": math.inf}


def select_engine(engine: str, work: int, kind: str = "asymptotics") -> str:
    """``"numpy"`` or ``"numba"`` for ``engine`` and ``work`` elements of the ``kind`` of
    :data:`AUTO_NUMBA_WORK` (the auto rule above).

    Raises
    ------
    HydrosleighError
        For an unknown ``engine``.
    OptionalDependencyError
        For ``engine="numba"`` without numba, naming the extra.
    """
    if engine not in ENGINES:
        raise HydrosleighError(f"engine must be 'auto', 'numpy' or 'numba', got {engine!r}")
    if engine == "auto":
        return "numba" if runs_compiled(engine, work, kind) else "numpy"
    if engine == "numba" and not numba_available():
        from .._optional import import_optional

        import_optional("numba", extra="fast", purpose="the compiled engine (engine='numba')")
    return engine


def runs_compiled(engine, work: int, kind: str = "asymptotics") -> bool:
    """Whether :func:`select_engine` gives ``"numba"`` for these arguments, without raising (``False`` where
    it would raise)."""
    if engine == "numba" or (engine == "auto" and work >= AUTO_NUMBA_WORK[kind]):
        return numba_available()
    return False


def evaluate(kernel, engine: str, *args):
    """``kernel(*args)`` on the backend ``engine`` (``"numpy"`` or ``"numba"``, already selected): NumPy
    broadcasting with the discarded branches' divisions by zero silenced, or the compiled kernel."""
    if engine == "numba":
        return compiled(kernel)(*args)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        return kernel(*args)


def evaluate_blocks(kernel, block: int, *args) -> tuple:
    """:func:`evaluate` of an elementwise ``kernel`` on NumPy, over ``(n,)`` arrays (and scalars) ``args`` in
    blocks of ``block`` rows, its temporaries in cache: the same values as on the whole arrays, without a pass
    over memory per operation (``explicit_constants`` of 1e6 cases 66 -> 55 ms)."""
    n = max(np.shape(a)[0] if np.ndim(a) else 0 for a in args)
    if n <= block:
        return evaluate(kernel, "numpy", *args)
    out = None
    for start in range(0, n, block):
        rows = slice(start, min(start + block, n))
        part = evaluate(kernel, "numpy", *(a[rows] if np.ndim(a) else a for a in args))
        if out is None:
            out = tuple(np.empty(n, dtype=np.asarray(values).dtype) for values in part)
        for column, values in zip(out, part, strict=True):
            column[rows] = values
    return out
