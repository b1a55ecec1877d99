"""Planar outlines with closed-form parametrisations: ellipse, circle, superellipse, Fourier curve,
polygon, and the periodic spline through a user's points."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ._checks import _array, _number, _pair, _shape_error
from ._polyline import _first_crossing, _signed_area, _simple_polyline
from .boundary import PiecewiseBoundary, SmoothBoundary, _arc_length, _placed, _polar, _segment

__all__ = ["Ellipse", "Circle", "Superellipse", "FourierCurve", "Polygon", "Points"]


@dataclass(frozen=True)
class Ellipse:
    """An ellipse with semi-axes ``(A, B)``, centre ``center`` and orientation ``orientation``.

    Parameters
    ----------
    semi_axes : (A, B)
        ``A`` lies along the direction at angle ``orientation`` from E1 (the major axis when ``A >= B``,
        the convention of docs/design.md). One of them may be 0: the flat plate of length ``2A`` (closed form
        only; the boundary-integral solver needs an interior).
    center : (2,)
        Body coordinates of the centre.
    orientation : float
        Counterclockwise angle from E1 to the ``A`` axis. A sleigh's blade angle is ``theta = -orientation``.
    """

    semi_axes: tuple
    center: tuple = (0.0, 0.0)
    orientation: float = 0.0

    def __post_init__(self):
        axes = _array(self.semi_axes, "semi_axes", (2,))
        if np.any(axes < 0.0) or np.count_nonzero(axes) < 1 or np.max(axes) <= 0.0:
            raise _shape_error("semi_axes", f"must be >= 0 with at most one zero, got {axes.tolist()}")
        object.__setattr__(self, "semi_axes", (float(axes[0]), float(axes[1])))
        object.__setattr__(self, "center", _pair(self.center, "center"))
        object.__setattr__(self, "orientation", _number(self.orientation, "orientation"))

    @property
    def is_flat(self) -> bool:
        """True for the flat plate (one semi-axis zero)."""
        return min(self.semi_axes) == 0.0

    def boundary(self) -> SmoothBoundary:
        if self.is_flat:
            raise _shape_error("semi_axes", "describe a flat plate, which has no interior for the "
                               "boundary-integral solver (use the closed form)")
        a, b = self.semi_axes

        def local(t):
            c, s = np.cos(t), np.sin(t)
            return a * c + 1j * b * s, -a * s + 1j * b * c, -(a * c + 1j * b * s)

        return SmoothBoundary(_placed(local, self.center, self.orientation))


@dataclass(frozen=True)
class Circle:
    """A circle of radius ``radius`` centred at body coordinates ``center``."""

    radius: float
    center: tuple = (0.0, 0.0)

    def __post_init__(self):
        object.__setattr__(self, "radius", _number(self.radius, "radius", positive=True))
        object.__setattr__(self, "center", _pair(self.center, "center"))

    def as_ellipse(self) -> Ellipse:
        return Ellipse((self.radius, self.radius), self.center, 0.0)

    def boundary(self) -> SmoothBoundary:
        return self.as_ellipse().boundary()


def _abs_power_derivatives(c, s, n):
    """``|cos t|^n`` and ``|sin t|^n`` with their first two derivatives (valid for ``n >= 2``)."""
    ac, as_ = np.abs(c), np.abs(s)
    pc, ps = ac ** (n - 2.0), as_ ** (n - 2.0)
    cos_n = (pc * c * c, -n * pc * c * s, -n * pc * (c * c - (n - 1.0) * s * s))
    sin_n = (ps * s * s, n * ps * s * c, n * ps * ((n - 1.0) * c * c - s * s))
    return cos_n, sin_n


@dataclass(frozen=True)
class Superellipse:
    """The Lamé curve ``|x/A|^n + |y/B|^n = 1`` in its own axes.

    .. math:: r(t) = \\left(|\\cos t / A|^n + |\\sin t / B|^n\\right)^{-1/n}, \\qquad z = r(t)\\,e^{it}

    Parameters
    ----------
    semi_axes : (A, B)
        Positive semi-axes.
    exponent : float
        ``n >= 2`` (convex, finite curvature). The curve is analytic when ``n`` is an even integer
        (spectral convergence of the solver); otherwise it has only about ``n`` continuous derivatives at
        the four axis points, and the solver treats it as four arcs with graded nodes at those points.
    center, orientation :
        As for :class:`Ellipse`.
    """

    semi_axes: tuple
    exponent: float
    center: tuple = (0.0, 0.0)
    orientation: float = 0.0

    def __post_init__(self):
        axes = _array(self.semi_axes, "semi_axes", (2,))
        if np.any(axes <= 0.0):
            raise _shape_error("semi_axes", f"must be positive, got {axes.tolist()}")
        object.__setattr__(self, "semi_axes", (float(axes[0]), float(axes[1])))
        exponent = _number(self.exponent, "exponent")
        if exponent < 2.0:
            raise _shape_error("exponent", f"must be >= 2 (below 2 the curvature is infinite at the axis "
                               f"points; use Polygon or Points), got {exponent}")
        # (max/min)^n must stay well inside float64 for r(t) and its derivatives
        if exponent * math.log10(max(axes) / min(axes)) > 250.0:
            raise _shape_error("exponent", f"too large for semi-axes {axes.tolist()}: need n log10(A/B) <= 250 "
                               f"(the curve is a rectangle to machine precision; use Polygon), got {exponent}")
        object.__setattr__(self, "exponent", exponent)
        object.__setattr__(self, "center", _pair(self.center, "center"))
        object.__setattr__(self, "orientation", _number(self.orientation, "orientation"))

    def _radius(self, t):
        size = max(self.semi_axes)  # work with semi-axes <= 1 so that a**n cannot overflow
        a, b = (axis / size for axis in self.semi_axes)
        n = self.exponent
        cos_n, sin_n = _abs_power_derivatives(np.cos(t), np.sin(t), n)
        f, df, d2f = (cos_n[k] / a**n + sin_n[k] / b**n for k in range(3))
        r = f ** (-1.0 / n)
        dr = -r / (n * f) * df
        d2r = -(1.0 / n) * (-(1.0 / n + 1.0) * f ** (-1.0 / n - 2.0) * df * df + f ** (-1.0 / n - 1.0) * d2f)
        return size * r, size * dr, size * d2r

    @property
    def is_analytic(self) -> bool:
        """True when the exponent is an even integer (the curve is analytic)."""
        return float(self.exponent).is_integer() and int(self.exponent) % 2 == 0

    def boundary(self) -> SmoothBoundary | PiecewiseBoundary:
        """Analytic (even integer exponent): one periodic curve. Otherwise four quarter arcs joined at the
        axis points, where ``|cos t|^n`` is not smooth, so that the solver grades its nodes there."""
        curve = _placed(_polar(self._radius), self.center, self.orientation)
        if self.is_analytic:
            return SmoothBoundary(curve)
        quarter = 0.5 * np.pi

        def arc(k):
            def evaluate(u):
                z, dz, d2z = curve(quarter * (k + np.asarray(u, dtype=np.float64)))
                return z, quarter * dz, quarter**2 * d2z

            return evaluate

        segments = tuple(arc(k) for k in range(4))
        return PiecewiseBoundary(segments, tuple(_arc_length(seg) for seg in segments))


@dataclass(frozen=True)
class FourierCurve:
    """A star-shaped curve with a Fourier-series radius, in its own axes.

    .. math:: r(t) = a_0 + \\sum_{k\\ge1} (a_k\\cos kt + b_k\\sin kt) > 0, \\qquad z = r(t)\\,e^{it}

    Parameters
    ----------
    cosine : sequence
        ``(a_0, a_1, ..., a_K)``.
    sine : sequence, optional
        ``(b_1, ..., b_K')``.
    center, orientation :
        As for :class:`Ellipse`.
    """

    cosine: tuple
    sine: tuple = ()
    center: tuple = (0.0, 0.0)
    orientation: float = 0.0

    def __post_init__(self):
        cosine = _array(self.cosine, "cosine", (None,))
        sine = _array(self.sine, "sine", (None,)) if len(self.sine) else np.zeros(0)
        if cosine.size == 0:
            raise _shape_error("cosine", "needs at least the mean radius a_0")
        object.__setattr__(self, "cosine", tuple(cosine.tolist()))
        object.__setattr__(self, "sine", tuple(sine.tolist()))
        object.__setattr__(self, "center", _pair(self.center, "center"))
        object.__setattr__(self, "orientation", _number(self.orientation, "orientation"))
        t = np.linspace(0.0, 2.0 * np.pi, 64 * (cosine.size + sine.size) + 256, endpoint=False)
        r = self._radius(t)[0]
        if np.min(r) <= 1e-9 * np.max(np.abs(r)):
            raise _shape_error("cosine", f"give a radius that is not positive everywhere (min r = "
                               f"{np.min(r):.3g} at t = {t[np.argmin(r)]:.3g}): the curve is not simple")

    def _radius(self, t):
        t = np.asarray(t, dtype=np.float64)
        r, dr, d2r = (np.zeros_like(t) for _ in range(3))
        for k, a in enumerate(self.cosine):
            r += a * np.cos(k * t)
            dr -= k * a * np.sin(k * t)
            d2r -= k * k * a * np.cos(k * t)
        for k, b in enumerate(self.sine, start=1):
            r += b * np.sin(k * t)
            dr += k * b * np.cos(k * t)
            d2r -= k * k * b * np.sin(k * t)
        return r, dr, d2r

    def boundary(self) -> SmoothBoundary:
        return SmoothBoundary(_placed(_polar(self._radius), self.center, self.orientation))


@dataclass(frozen=True)
class Polygon:
    """A simple polygon with the given vertices in body coordinates.

    A clockwise list is accepted and stored counterclockwise. Fewer than 3 vertices, repeated vertices
    (including the first repeated at the end: the polygon closes itself) and self-intersecting outlines
    are rejected with :class:`~hydrosleigh.errors.ShapeError`.
    """

    vertices: tuple

    def __post_init__(self):
        points = _simple_polyline(_array(self.vertices, "vertices", (None, 2)), "vertices")
        object.__setattr__(self, "vertices", tuple(map(tuple, points.tolist())))

    def boundary(self) -> PiecewiseBoundary:
        z = np.array([complex(x, y) for x, y in self.vertices])
        ends = np.roll(z, -1)
        return PiecewiseBoundary(tuple(_segment(a, b) for a, b in zip(z, ends, strict=True)),
                                 tuple(np.abs(ends - z).tolist()))


# NACA 4-digit thickness with the closed trailing edge (last coefficient -0.1036 instead of -0.1015), as a


@dataclass(frozen=True)
class Points:
    """A closed smooth curve through a user's points: the periodic cubic spline (chord-length parameter).

    The points (body coordinates, in order around the curve, the first not repeated at the end) are
    interpolated by :class:`scipy.interpolate.CubicSpline` with periodic ends, so the curve is C2 and the
    solver converges algebraically (measured about ``N^-3`` for a 40-point spline of an ellipse). For an
    outline with corners use :class:`Polygon`. Clockwise order is accepted and reversed; repeated points
    and self-intersections are rejected.
    """

    points: tuple

    def __post_init__(self):
        points = _simple_polyline(_array(self.points, "points", (None, 2)), "points", what="point")
        object.__setattr__(self, "points", tuple(map(tuple, points.tolist())))
        sample = self.boundary().evaluate(np.linspace(0.0, 2.0 * np.pi, 8 * len(points), endpoint=False))[0]
        sampled = np.column_stack([sample.real, sample.imag])
        if _first_crossing(sampled) is not None or _signed_area(sampled) <= 0.0:
            raise _shape_error("points", "give a spline that crosses itself: add points where the outline "
                               "turns sharply")

    def _spline(self):
        from scipy.interpolate import CubicSpline

        points = np.array(self.points + self.points[:1])
        chord = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(points, axis=0), axis=1))])
        return CubicSpline(2.0 * np.pi * chord / chord[-1], points, bc_type="periodic")

    def boundary(self) -> SmoothBoundary:
        spline = self._spline()
        first, second = spline.derivative(1), spline.derivative(2)

        def evaluate(t):
            t = np.mod(np.asarray(t, dtype=np.float64), 2.0 * np.pi)
            z, dz, d2z = (f(t) @ np.array([1.0, 1j]) for f in (spline, first, second))
            return z, dz, d2z

        return SmoothBoundary(evaluate, smoothness=2)

