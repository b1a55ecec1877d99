"""Small validators shared by the public constructors (the boundary of the library)."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from .errors import HydrosleighError, InertiaError

# Inputs beyond this magnitude are refused: products of a few of them (E = J Z^2, the energy times E, ...)
# would overflow float64, and no physical sleigh needs them in any consistent units.
MAX_MAGNITUDE = 1e50
TOO_LARGE = f"must be at most {MAX_MAGNITUDE:.0e} in magnitude (larger values overflow derived quantities)"


def finite_float(value, name: str, *, positive: bool = False, nonnegative: bool = False) -> float:
    """Return ``value`` as a float, or raise naming ``name`` if it is not a finite real number."""
    if isinstance(value, bool) or not isinstance(value, int | float | np.integer | np.floating):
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
    return result


def finite_vector(value, name: str, length: int | None = None) -> np.ndarray:
    """Return ``value`` as a 1-D float64 array, or raise naming ``name``."""
    try:
        array = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise HydrosleighError(f"{name} must be a sequence of numbers") from exc
    if array.ndim != 1 or (length is not None and array.shape[0] != length):
        want = f"{length} numbers" if length is not None else "a flat sequence of numbers"
        raise HydrosleighError(f"{name} must be {want}, got shape {array.shape}")
    if not np.all(np.isfinite(array)):
        raise HydrosleighError(f"{name} must be finite, got {array.tolist()}")
    if np.any(np.abs(array) > MAX_MAGNITUDE):
        raise HydrosleighError(f"{name} {TOO_LARGE}")
    return array


def time_grid(value, name: str = "t") -> np.ndarray:
    """A strictly increasing, finite, non-empty 1-D time grid."""
    t = np.atleast_1d(np.asarray(value, dtype=np.float64))
    if t.ndim != 1 or t.size == 0:
        raise HydrosleighError(f"{name} must be a non-empty 1-D array of times")
    if not np.all(np.isfinite(t)):
        raise HydrosleighError(f"{name} must be finite")
    if t.size > 1 and np.any(np.diff(t) <= 0.0):
        raise HydrosleighError(f"{name} must be strictly increasing")
    return t


def symmetric_positive_definite(matrix, name: str, size: int, *, rtol: float = 1e-10) -> np.ndarray:
    """Validate a symmetric positive-definite ``size`` x ``size`` tensor and return it symmetrised."""
    try:
        array = np.array(matrix, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise InertiaError(f"{name} must be a {size}x{size} array of numbers") from exc
    if array.shape != (size, size):
        raise InertiaError(f"{name} must have shape ({size}, {size}), got {array.shape}")
    if not np.all(np.isfinite(array)):
        raise InertiaError(f"{name} must be finite")
    if np.any(np.abs(array) > MAX_MAGNITUDE):
        raise InertiaError(f"{name} {TOO_LARGE}")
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


def as_sequence(value) -> bool:
    return isinstance(value, Sequence | np.ndarray) and not isinstance(value, str)
