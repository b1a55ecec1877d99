"""Uniform-lamina inertia of a planar outline (Green's theorem on the boundary)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import ShapeError
from ._checks import _number
from ._kinds import PLANAR_SHAPES
from .boundary import SmoothBoundary
from .planar import Ellipse

__all__ = ["LaminaInertia", "lamina_inertia"]



@dataclass(frozen=True)
class LaminaInertia:
    """A uniform plane lamina: area, mass, centroid and moment of inertia about the centroid."""

    area: float
    mass: float
    centroid: tuple[float, float]
    moment_of_inertia: float


def _boundary_samples(boundary) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Points, tangents and weights of a quadrature rule ``sum w f(z) z'`` over the boundary."""
    if isinstance(boundary, SmoothBoundary):
        t = np.linspace(0.0, 2.0 * np.pi, 4096, endpoint=False)
        z, dz, _ = boundary.evaluate(t)
        return z, dz, np.full(t.shape, 2.0 * np.pi / t.size)
    nodes, weights = np.polynomial.legendre.leggauss(64)
    u = 0.5 * (nodes + 1.0)
    parts = [segment(u)[:2] for segment in boundary.segments]
    return (np.concatenate([p[0] for p in parts]), np.concatenate([p[1] for p in parts]),
            np.tile(0.5 * weights, len(parts)))


def lamina_inertia(shape, density: float = 1.0) -> LaminaInertia:
    """Area, centroid and moment of inertia of a uniform lamina with the outline of a planar shape.

    By Green's theorem on the counterclockwise boundary (coordinates shifted to a nearby point ``o``),

    .. math::
        A = \\tfrac12\\oint (x\\,dy - y\\,dx), \\quad A\\bar x = \\tfrac12\\oint x^2\\,dy, \\quad
        A\\bar y = -\\tfrac12\\oint y^2\\,dx, \\quad \\iint r^2\\,dA = \\tfrac13\\oint (x^3\\,dy - y^3\\,dx),

    and ``I = density (iint r^2 dA - A |c|^2)`` about the centroid (parallel-axis theorem). The rules are
    the periodic trapezoidal rule (4096 nodes) for smooth outlines and 64-point Gauss-Legendre per segment
    otherwise (exact for polygons).
    """
    density = _number(density, "density", nonnegative=True)
    if isinstance(shape, Ellipse) and shape.is_flat:
        return LaminaInertia(0.0, 0.0, shape.center, 0.0)
    if not isinstance(shape, PLANAR_SHAPES):
        raise ShapeError(f"shape must be a planar shape ({', '.join(s.__name__ for s in PLANAR_SHAPES)}), "
                         f"got {type(shape).__name__}")
    z, dz, w = _boundary_samples(shape.boundary())
    origin = complex(np.mean(z))
    x, y = (z - origin).real, (z - origin).imag
    dx, dy = dz.real * w, dz.imag * w
    area = 0.5 * float(np.sum(x * dy - y * dx))
    cx, cy = 0.5 * float(np.sum(x * x * dy)) / area, -0.5 * float(np.sum(y * y * dx)) / area
    polar = float(np.sum(x**3 * dy - y**3 * dx)) / 3.0
    return LaminaInertia(area, density * area, (origin.real + cx, origin.imag + cy),
                         density * (polar - area * (cx * cx + cy * cy)))

