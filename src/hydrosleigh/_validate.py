"""Validators shared by the public constructors and functions (the boundary of the library).

Each raises a :class:`~hydrosleigh.errors.HydrosleighError` (or a subclass) whose message names the
argument and says what is wrong. Arrays must hold real numbers: complex values (whose imaginary part a
cast would drop), strings (which NumPy would parse), booleans and other objects are refused, not cast.
"""

from __future__ import annotations

import difflib
import functools
import inspect
import math
import numbers
from collections.abc import Sequence

import numpy as np

from .errors import HydrosleighError, InertiaError

__all__ = ["MAX_MAGNITUDE", "TOO_LARGE", "ROTATION_TOLERANCE", "finite_float", "real_array", "finite_array",
           "finite_vector", "time_grid", "symmetric_positive_definite", "rotation_matrix", "check_options",
           "checked_options", "as_sequence", "SUBNORMAL", "SMALLEST_NORMAL", "subnormal", "plain_initial_data",
           "ordinary_grid"]

# Inputs beyond this magnitude are refused: products of a few of them (E = J Z^2, the energy times E, ...)
# would overflow float64, and no physical sleigh needs them in any consistent units.
MAX_MAGNITUDE = 1e50
TOO_LARGE = f"must be at most {MAX_MAGNITUDE:.0e} in magnitude (larger values overflow derived quantities)"
# How far from orthogonal (max |R^T R - 1|) a given rotation matrix may be (entries written to about six
# digits pass); the integrators then replace it by the nearest rotation.
ROTATION_TOLERANCE = 1e-6
_TINY = np.finfo(np.float64).tiny
#: the smallest normal float64 as a Python float (compared with floats: no NumPy scalar in the way)
SMALLEST_NORMAL = float(_TINY)
#: the message for a subnormal initial velocity: the explicit solution divides by an amplitude of its size
SUBNORMAL = f"must be 0 or at least {_TINY:.3g} in magnitude (a subnormal number has lost its digits)"


_PLAIN = (float, int, np.float64)


def plain_initial_data(omega0, v10, phi0, x0, y0) -> tuple | None:
    """The five initial values as floats when each is a ``float``, ``int`` or ``numpy.float64`` of at most
    ``MAX_MAGNITUDE`` in magnitude (NaN and infinities fail) and ``omega0, v10`` are 0 or normal; else ``None``:
    the common case of what :func:`finite_float` accepts (``normal=True`` for the velocities), in a few
    comparisons, for the one-call trajectory paths. ``None`` sends the values through :func:`finite_float`,
    which names what is wrong, if anything is."""
    values = (omega0, v10, phi0, x0, y0)
    for value in values:
        if type(value) not in _PLAIN or not abs(value) <= MAX_MAGNITUDE:
            return None
    omega0, v10, phi0, x0, y0 = (float(value) for value in values)
    if 0.0 < abs(omega0) < SMALLEST_NORMAL or 0.0 < abs(v10) < SMALLEST_NORMAL:
        return None
    return omega0, v10, phi0, x0, y0


def finite_float(value, name: str, *, positive: bool = False, nonnegative: bool = False,
                 normal: bool = False) -> float:
    """Return ``value`` as a float, or raise naming ``name`` if it is not a finite real number (and, with
    ``normal``, if it is a nonzero subnormal number: :data:`SUBNORMAL`)."""
    if type(value) is not float and (isinstance(value, bool)
                                     or not isinstance(value, int | float | np.integer | np.floating)):
        raise HydrosleighError(f"{name} must be a real number, got {type(value).__name__}")
    result = float(value)
    if not math.isfinite(result):
        raise HydrosleighError(f"{name} must be finite, got {result}")
    if abs(result) > MAX_MAGNITUDE:
        raise HydrosleighError(f"{name} {TOO_LARGE}, got {result:g}")
    if positive and result <= 0.0:
        raise HydrosleighError(f"{name} must be positive, got {result}")
    if nonnegative and result < 0.0:
        raise HydrosleighError(f"{name} must be non-negative, got {result}")
    if normal and result != 0.0 and abs(result) < SMALLEST_NORMAL:
        raise HydrosleighError(f"{name} {SUBNORMAL}, got {result:g}")
    return result


def subnormal(values):
    """Where ``values`` (a scalar or an array) are nonzero subnormal numbers: they have lost digits."""
    return (values != 0.0) & (np.abs(values) < _TINY)


def _is_real_number(x) -> bool:
    return isinstance(x, numbers.Real) and not isinstance(x, bool | np.bool_)


def real_array(value, name: str, error: type[HydrosleighError] = HydrosleighError) -> np.ndarray:
    """``value`` as a float64 array (a copy), refusing anything that is not an array of real numbers."""
    try:
        array = np.asarray(value)
    except (TypeError, ValueError) as exc:
        raise error(f"{name} must be an array of real numbers ({exc})") from None
    kind = array.dtype.kind
    if kind == "O" and all(_is_real_number(x) for x in array.ravel()):
        kind = "f"
    if kind not in "iuf":
        what = {"c": "complex numbers", "U": "strings", "S": "bytes", "b": "booleans"}.get(kind, "non-numbers")
        raise error(f"{name} must hold real numbers, got {what} (dtype {array.dtype})")
    return np.array(array, dtype=np.float64)


def _finite(array: np.ndarray, name: str, error: type[HydrosleighError], shown: bool = False) -> np.ndarray:
    if not np.all(np.isfinite(array)):
        raise error(f"{name} must be finite" + (f", got {array.tolist()}" if shown else ""))
    if np.any(np.abs(array) > MAX_MAGNITUDE):
        raise error(f"{name} {TOO_LARGE}")
    return array


def finite_array(value, name: str, shape: tuple | None = None,
                 error: type[HydrosleighError] = HydrosleighError) -> np.ndarray:
    """A finite float64 array of real numbers, of ``shape`` when given (``-1`` matches any length)."""
    array = real_array(value, name, error)
    if shape is not None and (array.ndim != len(shape)
                              or any(want not in (-1, got) for want, got in zip(shape, array.shape, strict=True))):
        want = "x".join("n" if n == -1 else str(n) for n in shape) if shape else "a scalar"
        raise error(f"{name} must have shape {want}, got {array.shape}")
    return _finite(array, name, error)


def finite_vector(value, name: str, length: int | None = None) -> np.ndarray:
    """Return ``value`` as a 1-D float64 array, or raise naming ``name``."""
    array = real_array(value, name)
    if array.ndim != 1 or (length is not None and array.shape[0] != length):
        want = f"{length} numbers" if length is not None else "a flat sequence of numbers"
        raise HydrosleighError(f"{name} must be {want}, got shape {array.shape}")
    return _finite(array, name, HydrosleighError, shown=True)


def time_grid(value, name: str = "t") -> np.ndarray:
    """A strictly increasing, finite, non-empty 1-D time grid of at most ``MAX_MAGNITUDE`` in magnitude,
    whose nonzero times and steps are normal floats (a subnormal step has no usable relative precision)."""
    if type(value) is np.ndarray and value.dtype == np.float64 and value.ndim == 1 and value.size:
        t = value.copy()  # the common case without real_array's conversions (the same copy)
        if ordinary_grid(t):
            return t
    t = real_array(value, name)
    if t.ndim == 0:
        t = t.reshape(1)
    if t.ndim != 1 or t.size == 0:
        raise HydrosleighError(f"{name} must be a non-empty 1-D array of times")
    if ordinary_grid(t):
        return t
    magnitude = np.abs(t)
    largest = float(magnitude.max())  # NaN if any is NaN: one pass for finiteness and size
    if not largest <= MAX_MAGNITUDE:
        if not np.all(np.isfinite(t)):
            raise HydrosleighError(f"{name} must be finite")
        raise HydrosleighError(f"{name} {TOO_LARGE}, got {largest:g}")
    smallest_step = float(np.subtract(t[1:], t[:-1]).min()) if t.size > 1 else np.inf
    if smallest_step <= 0.0:
        raise HydrosleighError(f"{name} must be strictly increasing")
    if smallest_step < _TINY or (float(magnitude.min()) < _TINY and np.any((t != 0.0) & (magnitude < _TINY))):
        raise HydrosleighError(f"{name}: times and time steps must be 0 or at least {_TINY:.3g} in magnitude "
                               "(subnormal numbers)")
    return t


_STEP_BLOCK = 8192  # steps per block of ordinary_grid (64 kB: below malloc's mmap threshold)


def ordinary_grid(t: np.ndarray) -> bool:
    """Whether the non-empty 1-D ``t`` passes every check of :func:`time_grid`, from one pass over its steps
    (``False`` sends it through the checks that name what is wrong).

    Steps of at least ``_TINY`` (a NaN step fails the comparison) make ``t`` strictly increasing, so its
    largest magnitude is at an end (finite ends bound it), and at most two of its times, the first two above
    ``-_TINY``, lie in ``(-_TINY, _TINY)``."""
    first, last = float(t[0]), float(t[-1])
    if not (abs(first) <= MAX_MAGNITUDE and abs(last) <= MAX_MAGNITUDE):
        return False
    with np.errstate(invalid="ignore"):  # inf - inf inside: NaN, which fails the comparison
        # the steps in blocks: a temporary of the grid's size is fresh memory (page faults) at every call
        for start in range(0, t.size - 1, _STEP_BLOCK):
            stop = min(start + _STEP_BLOCK, t.size - 1)
            if not float(np.subtract(t[start + 1:stop + 1], t[start:stop]).min()) >= _TINY:
                return False
    if first >= _TINY or last <= -_TINY:
        return True
    k = int(t.searchsorted(-_TINY, "right"))
    for time in t[k:k + 2].tolist():
        if time != 0.0 and time < _TINY:
            return False
    return True


def symmetric_positive_definite(matrix, name: str, size: int, *, rtol: float = 1e-10) -> np.ndarray:
    """Validate a symmetric positive-definite ``size`` x ``size`` tensor and return it symmetrised."""
    array = real_array(matrix, name, InertiaError)
    if array.shape != (size, size):
        raise InertiaError(f"{name} must have shape ({size}, {size}), got {array.shape}")
    _finite(array, name, InertiaError)
    scale = float(np.max(np.abs(array)))
    asymmetry = float(np.max(np.abs(array - array.T)))
    if asymmetry > rtol * max(scale, np.finfo(float).tiny):
        raise InertiaError(f"{name} is not symmetric (largest |I - I^T| = {asymmetry:.3g})")
    array = 0.5 * (array + array.T)
    eigenvalues = np.linalg.eigvalsh(array)
    if eigenvalues[0] <= rtol * max(eigenvalues[-1], 0.0) or eigenvalues[0] <= 0.0:
        raise InertiaError(
            f"{name} is not positive definite (smallest eigenvalue {eigenvalues[0]:.6g})"
        )
    return array


def rotation_matrix(value, name: str, *, leading: tuple = ()) -> np.ndarray:
    """Rotation matrices ``leading + (3, 3)``: finite, orthogonal to ``ROTATION_TOLERANCE``
    (``max |R^T R - 1|``) with determinant +1 (make them exact with
    :func:`hydrosleigh.lie.se3.nearest_rotation`)."""
    array = finite_array(value, name, leading + (3, 3))
    defect = np.abs(np.einsum("...ki,...kj->...ij", array, array) - np.eye(3)).max(axis=(-2, -1))
    if np.any(defect > ROTATION_TOLERANCE):
        raise HydrosleighError(f"{name} is not a rotation matrix (max |R^T R - 1| = {float(np.max(defect)):.3g}, "
                               f"more than {ROTATION_TOLERANCE:g})")
    if np.any(np.linalg.det(array) <= 0.0):
        raise HydrosleighError(f"{name} is not a rotation matrix (determinant -1: a reflection)")
    return array


def check_options(options, allowed, where: str) -> None:
    """Refuse keyword options not in ``allowed``, naming them (and the nearest known one)."""
    unknown = sorted(set(options) - set(allowed))
    if unknown:
        hints = [difflib.get_close_matches(u, list(allowed), n=1) for u in unknown]
        named = ", ".join(f"{u!r}" + (f" (did you mean {h[0]!r}?)" if h else "") for u, h in zip(unknown, hints,
                                                                                              strict=True))
        raise HydrosleighError(f"{where}: unknown option{'s' if len(unknown) > 1 else ''} {named}; "
                               f"known options: {', '.join(sorted(allowed))}")


def checked_options(function):
    """Decorate a function whose keyword-only parameters are its options: an unknown keyword is a
    :class:`HydrosleighError` naming it instead of Python's TypeError. The signature is unchanged."""
    parameters = inspect.signature(function).parameters
    allowed = [n for n, p in parameters.items() if p.kind in (p.KEYWORD_ONLY, p.POSITIONAL_OR_KEYWORD)]
    options = [n for n, p in parameters.items() if p.kind is p.KEYWORD_ONLY] or [n for n in allowed if n != "self"]

    @functools.wraps(function)
    def wrapper(*args, **kwargs):
        if not set(kwargs) <= set(allowed):
            check_options(kwargs, options, function.__qualname__.replace(".__init__", ""))
        return function(*args, **kwargs)

    return wrapper


def as_sequence(value) -> bool:
    return isinstance(value, Sequence | np.ndarray) and not isinstance(value, str)
