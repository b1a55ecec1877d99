"""Boundary representations consumed by the boundary-integral solver and by the lamina inertia.

A planar shape's ``boundary()`` is a :class:`SmoothBoundary` (one periodic parametrisation ``z(t)``,
``0 <= t < 2 pi``) or a :class:`PiecewiseBoundary` (smooth segments ``z(u)``, ``0 <= u <= 1``, joined at
corners), counterclockwise, points as complex numbers ``x + i y``.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ._checks import _rotation

__all__ = ["Evaluator", "SmoothBoundary", "PiecewiseBoundary"]


Evaluator = Callable[[np.ndarray], tuple[np.ndarray, np.ndarray, np.ndarray]]


@dataclass(frozen=True)
class SmoothBoundary:
    """A closed smooth curve ``z(t)``, ``0 <= t < 2 pi``, counterclockwise, in body coordinates.

    ``evaluate(t)`` returns ``(z, dz/dt, d2z/dt2)`` as complex arrays. ``smoothness`` is ``"analytic"``
    (spectral convergence) or the number of continuous derivatives (algebraic convergence).
    """

    evaluate: Evaluator
    smoothness: str | int = "analytic"


@dataclass(frozen=True)
class PiecewiseBoundary:
    """A closed curve made of smooth segments ``z_k(u)``, ``0 <= u <= 1``, joined end to start.

    Each segment evaluator returns ``(z, dz/du, d2z/du2)``; ``lengths`` are the segments' arc lengths
    (used to share the nodes). The joints are corners, or points where the curvature jumps.
    """

    segments: tuple[Evaluator, ...]
    lengths: tuple[float, ...]


def _placed(local: Evaluator, center: tuple[float, float], orientation: float) -> Evaluator:
    """An evaluator in body coordinates from one in the shape's own axes (turned by ``orientation``)."""
    turn, origin = _rotation(orientation), complex(*center)

    def evaluate(t):
        z, dz, d2z = local(np.asarray(t, dtype=np.float64))
        return origin + turn * z, turn * dz, turn * d2z

    return evaluate


def _polar(radius: Callable) -> Evaluator:
    """The curve ``r(t) e^{it}`` from ``radius(t) -> (r, r', r'')``."""

    def evaluate(t):
        r, dr, d2r = radius(t)
        e = np.exp(1j * t)
        return r * e, (dr + 1j * r) * e, (d2r - r + 2j * dr) * e

    return evaluate


def _segment(a: complex, b: complex) -> Evaluator:
    def evaluate(u):
        u = np.asarray(u, dtype=np.float64)
        return a + (b - a) * u, np.full(u.shape, b - a, dtype=complex), np.zeros(u.shape, dtype=complex)

    return evaluate



def _arc_length(segment: Evaluator) -> float:
    nodes, weights = np.polynomial.legendre.leggauss(48)
    return float(np.sum(0.5 * weights * np.abs(segment(0.5 * (nodes + 1.0))[1])))

