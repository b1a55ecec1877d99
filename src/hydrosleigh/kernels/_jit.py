"""One decorator for the kernels that the numba engine compiles (the pattern of poliastro's ``core/_jit.py``).

``jit(function)`` returns ``function`` unchanged and records it; :func:`compiled` returns its
``numba.njit`` version, compiled on first use (and cached on disk), or raises
:class:`~hydrosleigh.errors.OptionalDependencyError` naming the extra when numba is missing. The NumPy
engine calls the plain function, the numba engine the compiled one: one source, two engines. Importing
this module never imports numba.
"""

from __future__ import annotations

import functools

__all__ = ["jit", "compiled", "numba_available"]

_NJIT_OPTIONS = {"cache": True, "nogil": True, "fastmath": False, "error_model": "numpy"}


def jit(function=None, **options):
    """Mark ``function`` as a kernel that the numba engine may compile (the function itself is returned)."""

    def mark(fn):
        fn.__hydrosleigh_jit__ = {**_NJIT_OPTIONS, **options}
        return fn

    return mark(function) if function is not None else mark


@functools.cache
def numba_available() -> bool:
    """True when numba can be imported (checked once; imports numba only when asked)."""
    try:
        import numba  # noqa: F401
    except ImportError:
        return False
    return True


@functools.cache
def compiled(function):
    """The ``numba.njit`` compilation of a :func:`jit`-marked kernel."""
    from .._optional import import_optional

    numba = import_optional("numba", extra="fast", purpose="the compiled engine (engine='numba')")
    options = getattr(function, "__hydrosleigh_jit__", _NJIT_OPTIONS)
    return numba.njit(**options)(function)
