"""BLAS threads pinned around the dense boundary-integral solve.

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

The limit is process-wide while the block runs (BLAS calls of other threads meanwhile get it too). The
default limit is 1; the environment variable ``HYDROSLEIGH_BLAS_THREADS`` changes it (a positive
integer, or ``0`` to leave the libraries alone), and the solver's ``blas_threads`` argument overrides both.
"""

from __future__ import annotations

import contextlib
import ctypes
import functools
import os

from ...errors import HydrosleighError, OptionalDependencyError

__all__ = ["blas_threads", "default_blas_threads"]

ENVIRONMENT = "HYDROSLEIGH_BLAS_THREADS"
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


@contextlib.contextmanager
def _ctypes_limits(limit: int):
    controls = _openblas_controls()
    previous = [getter() for getter, _ in controls]
    try:
        for _, setter in controls:
            setter(limit)
        yield
    finally:
        for (_, setter), count in zip(controls, previous, strict=True):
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
    from ..._optional import import_optional

    try:
        return import_optional("threadpoolctl", extra="fast", purpose="limiting BLAS threads")
    except OptionalDependencyError:
        return None
