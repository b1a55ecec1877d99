"""BLAS threads pinned around the dense boundary-integral solve and the quadrature's large products.

On the small dense systems of the planar solver (a few thousand unknowns) OpenBLAS's threads cost more
than they give, and on a shared machine they stall each other. :func:`blas_threads` limits the BLAS
libraries loaded in the process to ``limit`` threads for the duration of a ``with`` block and restores
them afterwards:

* with ``threadpoolctl`` installed (optional, not a dependency; imported through
  :func:`hydrosleigh._optional.import_optional`), its ``threadpool_limits(limit, user_api="blas")``;
* without it, the OpenBLAS builds that NumPy and SciPy ship are found among the loaded libraries
  (``/proc/self/maps``) and their ``openblas_set_num_threads`` entry points are called through ctypes;
* elsewhere nothing is changed; set ``OPENBLAS_NUM_THREADS=1`` (or ``OMP_NUM_THREADS``) before Python
  starts instead.

The limit is process-wide while the block runs (BLAS calls of other threads meanwhile get it too); blocks that
overlap share the first one's limit, and the libraries' counts are restored when the last one ends. The
default limit is 1; the environment variable ``HYDROSLEIGH_BLAS_THREADS`` changes it (a positive
integer, or ``0`` to leave the libraries alone), and the solver's ``blas_threads`` argument overrides both.

:func:`matmul` is ``numpy.matmul`` with that limit around the products OpenBLAS would split between threads
(``m n k >= OPENBLAS_SPLIT``, its threshold): the NumPy engine's quadrature of the trajectories multiplies
``(panels, 21)`` coefficients by ``(21, samples per panel)`` Legendre values, and on two shared cores the
split product stalled 20-100 times (16-32 ms instead of 0.2 ms at 1e5 samples). Only the ctypes path is
used there: threadpoolctl looks the libraries up at every call, which costs more than such a product.
"""

from __future__ import annotations

import contextlib
import functools
import os
import threading

import numpy as np

from .errors import HydrosleighError, OptionalDependencyError

__all__ = ["OPENBLAS_SPLIT", "blas_threads", "default_blas_threads", "matmul"]

ENVIRONMENT = "HYDROSLEIGH_BLAS_THREADS"
OPENBLAS_SPLIT = 65536 * 4  # m n k from which OpenBLAS's gemm uses more than one thread (GEMM_MULTITHREAD_THRESHOLD)
_ENTRY_POINTS = tuple((f"{prefix}_get_num_threads{suffix}", f"{prefix}_set_num_threads{suffix}")
                      for prefix in ("openblas", "scipy_openblas") for suffix in ("", "64_"))


def default_blas_threads() -> int:
    """The limit from ``HYDROSLEIGH_BLAS_THREADS`` (1 when unset; 0 means no limit)."""
    text = os.environ.get(ENVIRONMENT, "1").strip()
    try:
        value = int(text)
    except ValueError:
        value = -1
    if value < 0:
        raise HydrosleighError(f"{ENVIRONMENT} must be a non-negative integer, got {text!r}")
    return value


@functools.cache
def _openblas_controls() -> tuple:
    """``(get, set)`` ctypes pairs of the OpenBLAS libraries mapped into this process at the first call
    (Linux only; NumPy's, which the solver uses, is loaded with NumPy)."""
    try:
        with open("/proc/self/maps", encoding="utf-8") as maps:
            paths = {line.split()[-1] for line in maps if "openblas" in line.lower() and ".so" in line}
    except OSError:
        return ()
    return tuple(pair for path in sorted(paths) if (pair := _library_controls(path)) is not None)


@functools.cache
def _library_controls(path: str):
    import ctypes  # here, not at import: the sleigh's quadrature imports this module with the package

    try:
        library = ctypes.CDLL(path)
    except OSError:
        return None
    for get_name, set_name in _ENTRY_POINTS:
        getter = getattr(library, get_name, None)
        setter = getattr(library, set_name, None)
        if getter is not None and setter is not None:
            getter.restype = ctypes.c_int
            setter.argtypes = [ctypes.c_int]
            return getter, setter
    return None


class _Limits:
    """The blocks running under a ctypes limit (process-wide state, shared by every thread)."""

    lock = threading.Lock()
    active = 0
    previous: list = []


@contextlib.contextmanager
def _ctypes_limits(limit: int):
    """The limit for the block. Blocks that overlap (nested, or in other threads: a threaded sweep) share the
    first one's limit, and the libraries' own counts come back when the last of them ends: restoring in each
    thread would leave whichever count a thread saw last."""
    controls = _openblas_controls()
    with _Limits.lock:
        if _Limits.active == 0:
            _Limits.previous = [getter() for getter, _ in controls]
            for _, setter in controls:
                setter(limit)
        _Limits.active += 1
    try:
        yield
    finally:
        with _Limits.lock:
            _Limits.active -= 1
            if _Limits.active == 0:
                for (_, setter), count in zip(controls, _Limits.previous, strict=True):
                    setter(count)


def blas_threads(limit: int | None = None):
    """A context manager that runs its block with at most ``limit`` BLAS threads (see the module notes)."""
    limit = default_blas_threads() if limit is None else limit
    if isinstance(limit, bool) or not isinstance(limit, int) or limit < 0:
        raise HydrosleighError(f"blas_threads must be a non-negative integer, got {limit!r}")
    if limit == 0:
        return contextlib.nullcontext()
    threadpoolctl = _threadpoolctl()
    if threadpoolctl is None:
        return _ctypes_limits(limit)
    return threadpoolctl.threadpool_limits(limits=limit, user_api="blas")


@functools.cache
def _threadpoolctl():
    """The optional threadpoolctl module, or None (looked up once)."""
    from ._optional import import_optional

    try:
        return import_optional("threadpoolctl", extra="fast", purpose="limiting BLAS threads")
    except OptionalDependencyError:
        return None


def matmul(a, b, out=None):
    """``numpy.matmul(a, b, out=out)``, with at most :func:`default_blas_threads` BLAS threads when the product
    is large enough for OpenBLAS to split it (``m n k >= OPENBLAS_SPLIT``, ``m`` counting every leading
    axis of ``a``)."""
    if a.size * (b.shape[-1] if b.ndim > 1 else 1) < OPENBLAS_SPLIT:
        return np.matmul(a, b, out=out)
    limit = default_blas_threads()
    if limit == 0:
        return np.matmul(a, b, out=out)
    with _ctypes_limits(limit):
        return np.matmul(a, b, out=out)
