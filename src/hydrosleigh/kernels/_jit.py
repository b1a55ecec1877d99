"""One decorator for the kernels that the numba engine compiles (the pattern of poliastro's ``core/_jit.py``).

``jit(function)`` returns ``function`` unchanged and records it; :func:`compiled` returns its
``numba.njit`` version, compiled on first use (and cached on disk), or raises
:class:`~hydrosleigh.errors.OptionalDependencyError` naming the extra when numba is missing. The NumPy
engine calls the plain function, the numba engine the compiled one: one source, two engines. Importing
this module never imports numba.

A kernel may call other ``jit``-marked kernels, by the names they are imported under (not as attributes
of a module): :func:`compiled` compiles them first and lets the caller
see the compiled versions (numba cannot call a plain Python function). The cache of a compiled kernel is
keyed by a digest of its own code and of every kernel it calls, so that a change in a callee in another
file never leaves a stale compiled caller behind.

:func:`where` is the one branch primitive of the kernels: ``numpy.where`` on arrays and a plain
conditional on scalars, both in Python and under numba (where ``numpy.where`` of scalars would allocate);
:func:`every` (``numpy.all``) lets a loop stop early on arrays and on scalars alike, :func:`every_but` once
all but a few elements hold.
"""

from __future__ import annotations

import functools
import hashlib
import types

import numpy as np

__all__ = ["jit", "compiled", "every", "every_but", "numba_available", "where"]

_NJIT_OPTIONS = {"cache": True, "nogil": True, "fastmath": False, "error_model": "numpy", "inline": "always"}


def jit(function=None, **options):
    """Mark ``function`` as a kernel that the numba engine may compile (the function itself is returned)."""

    def mark(fn):
        fn.__hydrosleigh_jit__ = {**_NJIT_OPTIONS, **options}
        return fn

    return mark(function) if function is not None else mark


def where(condition, if_true, if_false):
    """``if_true`` where ``condition`` holds, else ``if_false`` (``numpy.where``; a conditional on scalars).

    On arrays, when ``condition`` is uniform and the branch it selects is already an array of the result's
    shape and type, that array itself is returned (no pass over the data): a kernel's guards (``Z == 0``,
    ``E == 0``) are usually false throughout. The kernels never write into their results' inputs, so the
    shared array is never modified."""
    if isinstance(condition, bool | np.bool_) or np.ndim(condition) == 0:
        return if_true if condition else if_false
    for branch, taken in ((if_false, _none), (if_true, _all)):
        if (isinstance(branch, np.ndarray) and branch.shape == condition.shape
                and branch.dtype == np.result_type(if_true, if_false) and taken(condition)):
            return branch
    return np.where(condition, if_true, if_false)


def every(condition) -> bool:
    """Whether ``condition`` holds everywhere (``numpy.all``; the value itself on scalars, also under numba)."""
    return bool(np.all(condition))


def every_but(condition, spare) -> bool:
    """Whether ``condition`` fails at ``spare`` elements at most (:func:`every` for ``spare = 0``); a scalar
    counts as one element."""
    if isinstance(condition, bool | np.bool_) or np.ndim(condition) == 0:
        return bool(condition) or spare >= 1
    return condition.size - np.count_nonzero(condition) <= spare


def _none(condition) -> bool:
    return not condition.any()


def _all(condition) -> bool:
    return bool(condition.all())


@functools.cache
def numba_available() -> bool:
    """True when numba can be imported (checked once; imports numba only when asked)."""
    try:
        import numba  # noqa: F401
    except ImportError:
        return False
    return True


def _callees(function) -> dict:
    """The ``jit``-marked kernels that ``function`` refers to, by their global names."""
    found = {name: function.__globals__.get(name) for name in function.__code__.co_names}
    return {name: f for name, f in found.items()
            if isinstance(f, types.FunctionType) and hasattr(f, "__hydrosleigh_jit__") and f is not function}


def _code_text(code: types.CodeType) -> str:
    """A text that identifies ``code`` (instructions, names, constants) and is the same in every process.

    Not ``marshal.dumps``: its bytes depend on the reference counts of the constants (an object referenced
    more than once is written with a back-reference flag), which numba's compilation of another kernel
    changes, so a process that compiled some kernels keyed the same code differently from one that loaded
    them from the cache, and ``warm-cache`` did not warm the next process."""
    consts = []
    for value in code.co_consts:
        if isinstance(value, types.CodeType):
            consts.append(_code_text(value))
        elif isinstance(value, frozenset):  # iteration order follows string hashing, which varies by process
            consts.append(f"frozenset({sorted(map(repr, value))})")
        else:
            consts.append(f"{type(value).__name__}:{value!r}")
    return repr((code.co_code.hex(), code.co_names, code.co_varnames, code.co_freevars, code.co_cellvars,
                 code.co_argcount, code.co_kwonlyargcount, code.co_flags, consts))


def _digest(function, seen=None) -> str:
    """A digest of the code of ``function`` and of every kernel it calls, and of the numbers it reads."""
    seen = set() if seen is None else seen
    seen.add(function)
    h = hashlib.sha1(_code_text(function.__code__).encode())
    h.update(repr(sorted(getattr(function, "__hydrosleigh_jit__", _NJIT_OPTIONS).items())).encode())
    for name in function.__code__.co_names:
        value = function.__globals__.get(name)
        if isinstance(value, int | float) and not isinstance(value, bool):
            h.update(f"{name}={value!r}".encode())
    for callee in _callees(function).values():
        if callee not in seen:
            h.update(_digest(callee, seen).encode())
    return h.hexdigest()[:12]


@functools.cache
def _register_where() -> None:
    from numba.core import types as nb_types
    from numba.extending import overload

    @overload(where)
    def _where(condition, if_true, if_false):
        if isinstance(condition, nb_types.Boolean):
            return lambda condition, if_true, if_false: if_true if condition else if_false
        return lambda condition, if_true, if_false: np.where(condition, if_true, if_false)

    @overload(every)
    def _every(condition):
        if isinstance(condition, nb_types.Boolean):
            return lambda condition: condition
        return lambda condition: condition.all()

    @overload(every_but)
    def _every_but(condition, spare):
        if isinstance(condition, nb_types.Boolean):
            return lambda condition, spare: condition or spare >= 1
        return lambda condition, spare: condition.size - np.count_nonzero(condition) <= spare


@functools.cache
def compiled(function):
    """The ``numba.njit`` compilation of a :func:`jit`-marked kernel (and of the kernels it calls)."""
    from .._optional import import_optional

    numba = import_optional("numba", extra="fast", purpose="the compiled engine (engine='numba')")
    _register_where()
    namespace = dict(function.__globals__)
    for name, callee in _callees(function).items():
        namespace[name] = compiled(callee)
    copy = types.FunctionType(function.__code__, namespace, function.__name__, function.__defaults__,
                              function.__closure__)
    copy.__module__ = function.__module__
    copy.__qualname__ = f"{function.__qualname__}_{_digest(function)}"
    options = getattr(function, "__hydrosleigh_jit__", _NJIT_OPTIONS)
    return numba.njit(**options)(copy)
