"""Validation of shape parameters: every error names the parameter (``exc.parameter``), so that a scenario
reader can report ``shape.<parameter>``."""

from __future__ import annotations

import math

import numpy as np

from .._validate import MAX_MAGNITUDE, TOO_LARGE
from ..errors import ShapeError


def _shape_error(parameter: str, message: str) -> ShapeError:
    error = ShapeError(f"{parameter} {message}")
    error.parameter = parameter
    return error


def _number(value, parameter: str, *, positive=False, nonnegative=False) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float | np.integer | np.floating):
        raise _shape_error(parameter, f"must be a real number, got {type(value).__name__}")
    result = float(value)
    if not math.isfinite(result):
        raise _shape_error(parameter, f"must be finite, got {result}")
    if abs(result) > MAX_MAGNITUDE:
        raise _shape_error(parameter, f"{TOO_LARGE}, got {result:g}")
    if positive and result <= 0.0:
        raise _shape_error(parameter, f"must be positive, got {result}")
    if nonnegative and result < 0.0:
        raise _shape_error(parameter, f"must be non-negative, got {result}")
    return result


def _array(value, parameter: str, shape: tuple) -> np.ndarray:
    """A finite float64 array whose shape matches ``shape`` (``None`` = any length)."""
    if isinstance(value, str | bytes):
        raise _shape_error(parameter, "must be numbers, got a string")
    try:
        array = np.array(value, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise _shape_error(parameter, "must be numbers of a regular (rectangular) layout") from exc
    if array.ndim != len(shape) or any(want is not None and got != want for got, want in zip(
            array.shape, shape, strict=True)):
        want = " x ".join("n" if n is None else str(n) for n in shape)
        raise _shape_error(parameter, f"must have shape ({want}), got {array.shape}")
    if not np.all(np.isfinite(array)):
        raise _shape_error(parameter, "must be finite")
    if np.any(np.abs(array) > MAX_MAGNITUDE):
        raise _shape_error(parameter, TOO_LARGE)
    return array


def _pair(value, parameter: str) -> tuple[float, float]:
    array = _array(value, parameter, (2,))
    return float(array[0]), float(array[1])


def _rotation(angle: float) -> complex:
    return complex(math.cos(angle), math.sin(angle))

