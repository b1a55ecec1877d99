"""Overflow-free elementary functions for arguments ``|T|`` up to and beyond 1e8."""

from __future__ import annotations

import numpy as np

LOG2 = float(np.log(2.0))


def log_cosh(x):
    """``log(cosh x) = |x| + log1p(exp(-2|x|)) - log 2``, finite for every finite ``x``."""
    ax = np.abs(np.asarray(x, dtype=np.float64))
    return ax + np.log1p(np.exp(-2.0 * ax)) - LOG2


def sech(x):
    """``1 / cosh x = 2 exp(-|x|) / (1 + exp(-2|x|))``, underflowing gracefully to 0."""
    ax = np.abs(np.asarray(x, dtype=np.float64))
    e = np.exp(-ax)
    return 2.0 * e / (1.0 + e * e)


def gudermannian(x):
    """``gd(x) = 2 arctan(e^x) - pi/2 = 2 arctan(tanh(x/2))``, an odd function with limits ``+-pi/2``."""
    return 2.0 * np.arctan(np.tanh(0.5 * np.asarray(x, dtype=np.float64)))


def cosh_minus_cos_over_sinh(x, y):
    """``(cosh x - cos y) / sinh x`` without overflow or cancellation (``x != 0``).

    With ``u = exp(-|x|)``: ``sign(x) [expm1(-|x|)^2 + 4 u sin^2(y/2)] / (-expm1(-2|x|))``.
    """
    x = np.asarray(x, dtype=np.float64)
    ax = np.abs(x)
    u = np.exp(-ax)
    numerator = np.expm1(-ax) ** 2 + 4.0 * u * np.sin(0.5 * np.asarray(y, dtype=np.float64)) ** 2
    return np.sign(x) * numerator / (-np.expm1(-2.0 * ax))
