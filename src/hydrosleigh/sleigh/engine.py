"""The one place where ``engine`` is resolved to a backend: ``"numpy"``, ``"numba"`` or ``"auto"``.

``engine`` only selects how the kernels of :mod:`hydrosleigh.kernels` run, never what they compute:
``"numpy"`` calls them on arrays, ``"numba"`` runs their compiled versions (the optional extra ``[fast]``;
compiled once, then cached on disk). The results agree to rounding (``tests/test_kernels_engines.py``).

The auto rule: ``"auto"`` is ``"numba"`` when the work -- trajectory samples times cases, or asymptotic
records -- is at least :data:`AUTO_NUMBA_WORK` and numba is installed, else ``"numpy"``. Below the
threshold numba is not even imported: its import and the loading of the cached kernels take about 0.5 s,
more than the NumPy engine needs for that much work. The threshold was measured on a 2-core Xeon
(``benchmarks/bench_exact.py``, ``benchmarks/bench_batch.py``).
"""

from __future__ import annotations

import numpy as np

from ..errors import HydrosleighError
from ..kernels._jit import compiled, numba_available

__all__ = ["AUTO_NUMBA_WORK", "ENGINES", "evaluate", "select_engine"]

ENGINES = ("auto", "numpy", "numba")
AUTO_NUMBA_WORK = 20_000


def select_engine(engine: str, work: int) -> str:
    """``"numpy"`` or ``"numba"`` for ``engine`` and ``work`` elements (the auto rule above).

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
        return "numba" if work >= AUTO_NUMBA_WORK and numba_available() else "numpy"
    if engine == "numba" and not numba_available():
        from .._optional import import_optional

        import_optional("numba", extra="fast", purpose="the compiled engine (engine='numba')")
    return engine


def evaluate(kernel, engine: str, *args):
    """``kernel(*args)`` on the backend ``engine`` (``"numpy"`` or ``"numba"``, already selected): NumPy
    broadcasting with the discarded branches' divisions by zero silenced, or the compiled kernel."""
    if engine == "numba":
        return compiled(kernel)(*args)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        return kernel(*args)
