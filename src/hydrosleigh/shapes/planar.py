"""Body shapes: planar outlines and closed surfaces, validated once at construction.

Every shape is a frozen dataclass in body coordinates (the blade frame of DESIGN.md in the plane, the body
frame in space). Its added inertia is :func:`hydrosleigh.inertia.added.added_inertia`; the uniform-lamina
inertia of a planar shape is :func:`lamina_inertia`.

Planar shapes
    :class:`Ellipse`, :class:`Circle`, :class:`Superellipse`, :class:`FourierCurve` (smooth: the
    boundary-integral solver converges spectrally, or algebraically as stated in each class), and
    :class:`Polygon`, :class:`Naca4` (corners or curvature jumps: solved on graded meshes), and
    :class:`Points` (a user's point list, taken as the closed periodic cubic spline through the points).
Spatial shapes
    :class:`Ellipsoid` (Lamb's closed form) and :class:`Mesh` (any closed triangle/quad surface, by
    Capytaine).

A planar shape exposes its boundary through ``boundary()``: either a :class:`SmoothBoundary` (one periodic
parametrisation ``z(t)``, ``0 <= t < 2 pi``) or a :class:`PiecewiseBoundary` (smooth segments
``z(u)``, ``0 <= u <= 1``, joined at corners), counterclockwise, points as complex numbers ``x + i y``.
"""

from __future__ import annotations

import math
import os
import struct
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

import numpy as np

from .._validate import MAX_MAGNITUDE, TOO_LARGE, as_sequence
from ..errors import HydrosleighError, ScenarioError, ShapeError

__all__ = [
    "Ellipse",
    "Circle",
    "Superellipse",
    "FourierCurve",
    "Polygon",
    "Naca4",
    "Points",
    "Ellipsoid",
    "Mesh",
    "SmoothBoundary",
    "PiecewiseBoundary",
    "LaminaInertia",
    "lamina_inertia",
    "shape_from_mapping",
    "PLANAR_SHAPES",
    "SPATIAL_SHAPES",
]

# ----------------------------------------------------------------------------------------------------------
# validation helpers: every error names the parameter (``exc.parameter``) so the scenario loader can report
# ``shape.<parameter>``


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


def _signed_area(points: np.ndarray) -> float:
    x, y = points[:, 0], points[:, 1]
    return 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))


def _crossings(p, r, q, s, tol: float):
    """Which segments ``q + u s`` touch ``p + t r`` (``0 <= t, u <= 1``), and which overlap collinearly.

    All arguments are (m, 2) arrays of paired segments.
    """
    cross = lambda a, b: a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]  # noqa: E731
    denom, qp = cross(r, s), q - p
    cross_qp_r = cross(qp, r)
    parallel = np.abs(denom) <= tol
    safe = np.where(parallel, 1.0, denom)
    t, u = cross(qp, s) / safe, cross_qp_r / safe
    eps = 1e-12
    touch = ~parallel & (t >= -eps) & (t <= 1.0 + eps) & (u >= -eps) & (u <= 1.0 + eps)
    rr = np.einsum("ij,ij->i", r, r)
    t0, t1 = np.einsum("ij,ij->i", qp, r) / rr, np.einsum("ij,ij->i", qp + s, r) / rr
    overlap = parallel & (np.abs(cross_qp_r) <= tol) & (np.minimum(t0, t1) < 1.0 - eps) & (
        np.maximum(t0, t1) > eps)
    return touch, overlap


def _candidate_pairs(start: np.ndarray, end: np.ndarray, scale: float) -> tuple[np.ndarray, np.ndarray]:
    """Pairs of edges whose x-ranges meet (a sweep in the order of the smallest x), each pair once."""
    xmin, xmax = np.minimum(start[:, 0], end[:, 0]), np.maximum(start[:, 0], end[:, 0])
    order = np.argsort(xmin, kind="stable")
    stops = np.searchsorted(xmin[order], xmax[order] + 1e-12 * scale, side="right")
    counts = np.maximum(stops - np.arange(len(order)) - 1, 0)
    first = np.repeat(np.arange(len(order)), counts)
    offsets = np.arange(counts.sum()) - np.repeat(np.cumsum(counts) - counts, counts)
    return order[first], order[first + 1 + offsets]


def _first_crossing(points: np.ndarray) -> tuple[int, int] | None:
    """A pair of edges of the closed polyline ``points`` that cross, touch or overlap, or ``None``.

    Non-adjacent edges may not even touch; adjacent edges may only share their common vertex.
    """
    n = len(points)
    start, end = points, np.roll(points, -1, axis=0)
    scale = float(np.max(np.abs(points))) or 1.0
    i, j = _candidate_pairs(start, end, scale)
    touch, overlap = _crossings(start[i], end[i] - start[i], start[j], end[j] - start[j], 1e-12 * scale**2)
    adjacent = (j == (i + 1) % n) | (j == (i - 1) % n)
    hits = np.flatnonzero((touch & ~adjacent) | overlap)
    if hits.size == 0:
        return None
    return tuple(sorted((int(i[hits[0]]), int(j[hits[0]]))))


def _simple_polyline(points: np.ndarray, parameter: str, *, what: str = "vertex") -> np.ndarray:
    """Validate a closed polyline: >= 3 points, no repeats, not self-intersecting; return it CCW."""
    if points.shape[0] < 3:
        plural = "vertices" if what == "vertex" else f"{what}s"
        raise _shape_error(parameter, f"needs at least 3 {plural}, got {points.shape[0]}")
    from scipy.spatial import cKDTree

    scale = float(np.max(np.abs(points))) or 1.0
    repeats = cKDTree(points).query_pairs(1e-12 * scale, output_type="ndarray")
    if len(repeats):
        first, second = sorted(int(k) for k in repeats[np.argmin(repeats.max(axis=1))])
        hint = " (do not repeat the first point at the end: the curve is closed automatically)" if (
            first == 0 and second == len(points) - 1) else ""
        raise _shape_error(parameter, f"has a repeated {what}: {second} repeats {first}{hint}")
    crossing = _first_crossing(points)
    if crossing is not None:
        raise _shape_error(parameter, f"is self-intersecting: edges {crossing[0]} and {crossing[1]} cross")
    area = _signed_area(points)
    if abs(area) <= 1e-12 * scale * scale:
        raise _shape_error(parameter, "encloses no area (all points collinear)")
    return points if area > 0.0 else points[::-1].copy()


# ----------------------------------------------------------------------------------------------------------
# boundary representations consumed by the boundary-integral solver and by lamina_inertia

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


# ----------------------------------------------------------------------------------------------------------
# planar shapes


@dataclass(frozen=True)
class Ellipse:
    """An ellipse with semi-axes ``(A, B)``, centre ``center`` and orientation ``orientation``.

    Parameters
    ----------
    semi_axes : (A, B)
        ``A`` lies along the direction at angle ``orientation`` from E1 (the major axis when ``A >= B``,
        the convention of DESIGN.md). One of them may be 0: the flat plate of length ``2A`` (closed form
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
# polynomial in s = sqrt(x/c): y_t = 5 t (0.2969 s - 0.1260 s^2 - 0.3516 s^4 + 0.2843 s^6 - 0.1036 s^8)
_NACA_THICKNESS = np.polynomial.Polynomial([0.0, 0.2969, -0.1260, 0.0, -0.3516, 0.0, 0.2843, 0.0, -0.1036])


@dataclass(frozen=True)
class Naca4:
    """A NACA 4-digit foil with a closed (sharp) trailing edge.

    Thickness (Abbott & von Doenhoff, *Theory of Wing Sections*, 1959, section 6.4, with the trailing-edge
    coefficient changed to close the edge) and camber, in chord units ``x`` in ``[0, 1]``:

    .. math::
        y_t = 5t\\,(0.2969\\sqrt x - 0.1260x - 0.3516x^2 + 0.2843x^3 - 0.1036x^4), \\qquad
        y_c = \\frac{m}{p^2}(2px - x^2)\\ (x < p), \\quad \\frac{m}{(1-p)^2}(1 - 2p + 2px - x^2)\\ (x\\ge p),

    surfaces ``x + i y_c \\pm i y_t e^{i\\theta}``, ``tan theta = y_c'``.

    Parameters
    ----------
    code : str
        Four digits ``"MPTT"``: camber ``m = M/100`` at ``p = P/10``, thickness ``t = TT/100``.
    chord : float
        Chord length.
    center : (2,)
        Body coordinates of the mid-chord point.
    orientation : float
        Angle from E1 to the chord line, pointing from the leading to the trailing edge.

    The sharp trailing edge is a corner, and the leading edge and the point of maximum camber are
    curvature jumps: the solver grades its mesh towards all of them.
    """

    code: str
    chord: float = 1.0
    center: tuple = (0.0, 0.0)
    orientation: float = 0.0

    def __post_init__(self):
        code = self.code
        if isinstance(code, int) and not isinstance(code, bool):
            code = f"{code:04d}"
        if not isinstance(code, str) or len(code) != 4 or not code.isdigit():
            raise _shape_error("code", f"must be four digits such as \"2412\", got {self.code!r}")
        m, p, t = int(code[0]) / 100.0, int(code[1]) / 10.0, int(code[2:]) / 100.0
        if t <= 0.0:
            raise _shape_error("code", f"has zero thickness ({code!r})")
        if (m > 0.0) != (p > 0.0):
            raise _shape_error("code", f"needs both a camber and its position, or neither ({code!r})")
        object.__setattr__(self, "code", code)
        object.__setattr__(self, "chord", _number(self.chord, "chord", positive=True))
        object.__setattr__(self, "center", _pair(self.center, "center"))
        object.__setattr__(self, "orientation", _number(self.orientation, "orientation"))
        outline = np.concatenate([seg(np.linspace(0.0, 1.0, 40, endpoint=False))[0]
                                  for seg in self._local_segments()])
        _simple_polyline(np.column_stack([outline.real, outline.imag]), "code", what="point")

    @property
    def camber(self) -> tuple[float, float, float]:
        """``(m, p, t)``: maximum camber, its chordwise position, thickness (chord units)."""
        return int(self.code[0]) / 100.0, int(self.code[1]) / 10.0, int(self.code[2:]) / 100.0

    def _camber_line(self, x, front: bool):
        m, p, _ = self.camber
        if m == 0.0:
            return np.zeros_like(x), np.zeros_like(x), np.zeros_like(x)
        k = m / p**2 if front else m / (1.0 - p) ** 2
        base = 0.0 if front else 1.0 - 2.0 * p
        return k * (base + 2.0 * p * x - x * x), 2.0 * k * (p - x), np.full_like(x, -2.0 * k)

    def _surface(self, s_start: float, s_stop: float, side: float, front: bool) -> Evaluator:
        """A piece of surface ``side`` (+1 upper, -1 lower) between ``s = sqrt(x)`` = start and stop."""
        thickness = 5.0 * self.camber[2] * _NACA_THICKNESS
        d_thickness, d2_thickness = thickness.deriv(1), thickness.deriv(2)
        ds = s_stop - s_start

        def evaluate(u):
            s = s_start + ds * np.asarray(u, dtype=np.float64)
            x, dx, d2x = s * s, 2.0 * s * ds, np.full_like(s, 2.0 * ds * ds)
            yc, dyc, d2yc = self._camber_line(x, front)
            theta = np.arctan(dyc)
            dtheta_dx = d2yc / (1.0 + dyc**2)
            d2theta_dx2 = -2.0 * dyc * d2yc**2 / (1.0 + dyc**2) ** 2
            th_u, th_uu = dtheta_dx * dx, d2theta_dx2 * dx * dx + dtheta_dx * d2x
            yt, yt_u, yt_uu = thickness(s), d_thickness(s) * ds, d2_thickness(s) * ds * ds
            e = side * 1j * np.exp(1j * theta)
            z = x + 1j * yc + e * yt
            dz = dx * (1.0 + 1j * dyc) + e * (yt_u + 1j * yt * th_u)
            d2z = (d2x * (1.0 + 1j * dyc) + 1j * dx * dx * d2yc
                   + e * (yt_uu + 2j * yt_u * th_u + 1j * yt * th_uu - yt * th_u**2))
            return z, dz, d2z

        return evaluate

    def _local_segments(self) -> tuple[Evaluator, ...]:
        """Counterclockwise from the trailing edge: upper surface to the leading edge, then lower."""
        _, p, _ = self.camber
        if p == 0.0:
            return self._surface(1.0, 0.0, 1.0, False), self._surface(0.0, 1.0, -1.0, False)
        sp = math.sqrt(p)
        return (self._surface(1.0, sp, 1.0, False), self._surface(sp, 0.0, 1.0, True),
                self._surface(0.0, sp, -1.0, True), self._surface(sp, 1.0, -1.0, False))

    def boundary(self) -> PiecewiseBoundary:
        scale = self.chord

        def chord_units(segment):
            def local(u):
                z, dz, d2z = segment(u)
                return scale * (z - 0.5), scale * dz, scale * d2z

            return _placed(local, self.center, self.orientation)

        segments = tuple(chord_units(seg) for seg in self._local_segments())
        return PiecewiseBoundary(segments, tuple(_arc_length(seg) for seg in segments))


def _arc_length(segment: Evaluator) -> float:
    nodes, weights = np.polynomial.legendre.leggauss(48)
    return float(np.sum(0.5 * weights * np.abs(segment(0.5 * (nodes + 1.0))[1])))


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


# ----------------------------------------------------------------------------------------------------------
# spatial shapes


def _rotation_matrix(value, parameter: str) -> np.ndarray:
    if value is None:
        return np.eye(3)
    if hasattr(value, "as_matrix"):  # scipy.spatial.transform.Rotation
        value = value.as_matrix()
    matrix = _array(value, parameter, (3, 3))
    if not np.allclose(matrix.T @ matrix, np.eye(3), atol=1e-9) or np.linalg.det(matrix) <= 0.0:
        raise _shape_error(parameter, "must be a proper rotation matrix (orthonormal, determinant +1)")
    return matrix


@dataclass(frozen=True, eq=False)
class Ellipsoid:
    """An ellipsoid with semi-axes ``(a, b, c)`` along the columns of ``rotation``, centred at ``center``.

    Parameters
    ----------
    semi_axes : (a, b, c)
        Non-negative; at most one may be 0 (the elliptic disk, closed form only).
    center : (3,)
        Body coordinates of the centre.
    rotation : (3, 3) array or scipy Rotation, optional
        Columns: the directions of the a, b, c axes in body coordinates (identity if omitted).
    """

    semi_axes: tuple
    center: tuple = (0.0, 0.0, 0.0)
    rotation: np.ndarray | None = None

    def __post_init__(self):
        axes = _array(self.semi_axes, "semi_axes", (3,))
        if np.any(axes < 0.0) or np.count_nonzero(axes) < 2:
            raise _shape_error("semi_axes", f"must be >= 0 with at most one zero, got {axes.tolist()}")
        object.__setattr__(self, "semi_axes", tuple(float(a) for a in axes))
        object.__setattr__(self, "center", tuple(_array(self.center, "center", (3,)).tolist()))
        rotation = _rotation_matrix(self.rotation, "rotation")
        rotation.setflags(write=False)
        object.__setattr__(self, "rotation", rotation)

    @property
    def volume(self) -> float:
        a, b, c = self.semi_axes
        return 4.0 / 3.0 * math.pi * a * b * c

    def to_mesh(self, resolution: tuple[int, int] = (24, 48)) -> Mesh:
        """A closed quad mesh (triangles at the poles) with ``(n_polar, n_azimuthal)`` divisions.

        Polar rings are spaced uniformly in the polar angle about the ``c`` axis.
        """
        if min(self.semi_axes) == 0.0:
            raise _shape_error("semi_axes", "describe a disk, which has no closed surface mesh")
        n_polar, n_azimuth = (int(n) for n in resolution)
        if n_polar < 2 or n_azimuth < 3:
            raise _shape_error("resolution", f"needs at least (2, 3) divisions, got {resolution}")
        polar = np.linspace(0.0, np.pi, n_polar + 1)[1:-1]
        azimuth = np.linspace(0.0, 2.0 * np.pi, n_azimuth, endpoint=False)
        p, q = np.meshgrid(polar, azimuth, indexing="ij")
        unit = np.column_stack([(np.sin(p) * np.cos(q)).ravel(), (np.sin(p) * np.sin(q)).ravel(),
                                np.cos(p).ravel()])
        unit = np.vstack([[0.0, 0.0, 1.0], unit, [0.0, 0.0, -1.0]])
        vertices = (unit * np.array(self.semi_axes)) @ self.rotation.T + np.array(self.center)
        ring = lambda i, j: 1 + i * n_azimuth + (j % n_azimuth)  # noqa: E731
        south = len(unit) - 1
        faces = [[0, ring(0, j), ring(0, j + 1)] for j in range(n_azimuth)]
        faces += [[ring(i, j), ring(i + 1, j), ring(i + 1, j + 1), ring(i, j + 1)]
                  for i in range(n_polar - 2) for j in range(n_azimuth)]
        faces += [[ring(n_polar - 2, j), south, ring(n_polar - 2, j + 1)] for j in range(n_azimuth)]
        return Mesh(vertices, faces)


def _faces_array(faces, parameter: str, n_vertices: int) -> np.ndarray:
    """Faces as an (m, 4) int array; triangles repeat their last vertex (Capytaine's convention)."""
    rows = []
    for k, face in enumerate(faces):
        try:
            face = [int(i) for i in face]
        except (TypeError, ValueError) as exc:
            raise _shape_error(parameter, f"face {k} must be a list of vertex indices") from exc
        if len(face) == 4 and face[3] == face[2]:  # a triangle in Capytaine's quad layout
            face = face[:3]
        if len(face) not in (3, 4):
            raise _shape_error(parameter, f"face {k} has {len(face)} vertices (triangles or quads only)")
        if len(set(face)) != len(face):
            raise _shape_error(parameter, f"face {k} repeats a vertex: {face}")
        if min(face) < 0 or max(face) >= n_vertices:
            raise _shape_error(parameter, f"face {k} has a vertex index outside 0..{n_vertices - 1}")
        rows.append(face + face[-1:] if len(face) == 3 else face)
    if not rows:
        raise _shape_error(parameter, "is empty")
    return np.array(rows, dtype=np.int64)


def _face_edges(faces: np.ndarray) -> np.ndarray:
    """Directed edges (start, end) of all faces, triangles contributing three."""
    nxt = np.roll(faces, -1, axis=1)
    edges = np.stack([faces, nxt], axis=-1).reshape(-1, 2)
    return edges[edges[:, 0] != edges[:, 1]]


def _signed_volume(vertices: np.ndarray, faces: np.ndarray) -> float:
    a, b, c, d = (vertices[faces[:, k]] for k in range(4))
    triangles = np.einsum("ij,ij->i", a, np.cross(b, c)) + np.einsum("ij,ij->i", a, np.cross(c, d))
    return float(np.sum(triangles)) / 6.0


def _flipped(faces: np.ndarray) -> np.ndarray:
    """Reverse every face's orientation, keeping triangles as ``[a, b, c, c]``."""
    triangle = faces[:, 2] == faces[:, 3]
    return np.where(triangle[:, None], faces[:, [0, 2, 1, 1]], faces[:, ::-1])


def _check_closed(faces: np.ndarray, parameter: str) -> None:
    edges = _face_edges(faces)
    undirected = np.sort(edges, axis=1)
    unique, counts = np.unique(undirected, axis=0, return_counts=True)
    bad = counts != 2
    if np.any(bad):
        edge = unique[np.argmax(bad)]
        raise _shape_error(parameter, f"do not form a closed surface: edge {edge.tolist()} belongs to "
                           f"{counts[np.argmax(bad)]} face(s), not 2 ({int(np.sum(bad))} such edges)")
    directed, directed_counts = np.unique(edges, axis=0, return_counts=True)
    if np.any(directed_counts != 1):
        edge = directed[np.argmax(directed_counts != 1)]
        raise _shape_error(parameter, f"are not consistently oriented: edge {edge.tolist()} is traversed "
                           "the same way by both its faces")


@dataclass(frozen=True, eq=False)
class Mesh:
    """A closed surface of triangles and quads, in body coordinates.

    Every edge must be shared by exactly two faces, traversed in opposite directions (a closed,
    consistently oriented surface). Inward-oriented meshes are flipped, so the normals point into the fluid.
    ``faces`` is stored as an (m, 4) array, triangles repeating their last vertex (and such quads are read
    back as triangles).
    """

    vertices: np.ndarray
    faces: np.ndarray = field(repr=False)

    def __post_init__(self):
        vertices = _array(self.vertices, "vertices", (None, 3))
        if vertices.shape[0] < 4:
            raise _shape_error("vertices", f"needs at least 4 vertices, got {vertices.shape[0]}")
        faces = _faces_array(self.faces, "faces", vertices.shape[0])
        _check_closed(faces, "faces")
        volume = _signed_volume(vertices, faces)
        if abs(volume) <= 1e-12 * float(np.ptp(vertices, axis=0).prod() or 1.0):
            raise _shape_error("faces", "enclose no volume")
        if volume < 0.0:
            faces = _flipped(faces)
        for array in (vertices, faces):
            array.setflags(write=False)
        object.__setattr__(self, "vertices", vertices)
        object.__setattr__(self, "faces", faces)

    @property
    def volume(self) -> float:
        return abs(_signed_volume(self.vertices, self.faces))

    @classmethod
    def from_file(cls, path) -> Mesh:
        """Read an STL (ASCII or binary) or Wavefront OBJ file; coincident STL vertices are merged."""
        path = os.fspath(path)
        suffix = os.path.splitext(path)[1].lower()
        with open(path, "rb") as handle:
            data = handle.read()
        if suffix == ".stl":
            vertices, faces = _read_stl(data, path)
        elif suffix == ".obj":
            vertices, faces = _read_obj(data, path)
        else:
            raise _shape_error("path", f"{path}: unknown mesh format {suffix!r} (use .stl or .obj)")
        return cls(vertices, faces)


def _merge_vertices(corners: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    vertices, inverse = np.unique(corners.reshape(-1, 3), axis=0, return_inverse=True)
    return vertices, inverse.reshape(-1, 3)


def _read_stl(data: bytes, path: str):
    if len(data) >= 84:
        count = struct.unpack("<I", data[80:84])[0]
        if len(data) == 84 + 50 * count:
            record = np.dtype([("normal", "<f4", 3), ("corners", "<f4", (3, 3)), ("attribute", "<u2")])
            records = np.frombuffer(data[84:], dtype=record)
            return _merge_vertices(records["corners"].astype(np.float64))
    text = data.decode("ascii", errors="replace")
    corners = [line.split()[1:4] for line in text.splitlines() if line.strip().startswith("vertex")]
    if not corners or len(corners) % 3:
        raise _shape_error("path", f"{path}: not a valid STL file (no complete facets found)")
    try:
        array = np.array(corners, dtype=np.float64).reshape(-1, 3, 3)
    except ValueError as exc:
        raise _shape_error("path", f"{path}: not a valid STL file (bad vertex line)") from exc
    return _merge_vertices(array)


def _fan(polygon: list[int]) -> list[list[int]]:
    """A triangle or quad as it is; a larger polygon as a fan of triangles."""
    if len(polygon) <= 4:
        return [polygon]
    return [[polygon[0], polygon[k], polygon[k + 1]] for k in range(1, len(polygon) - 1)]


def _read_obj(data: bytes, path: str):
    vertices, faces = [], []
    for number, line in enumerate(data.decode("utf-8", errors="replace").splitlines(), start=1):
        words = line.split()
        try:
            if words and words[0] == "v":
                vertices.append([float(w) for w in words[1:4]])
            elif words and words[0] == "f":
                index = [int(w.split("/")[0]) for w in words[1:]]
                index = [i - 1 if i > 0 else len(vertices) + i for i in index]
                faces.extend(_fan(index))
        except ValueError as exc:
            raise _shape_error("path", f"{path}:{number}: cannot read {line.strip()!r}") from exc
    if not vertices or not faces:
        raise _shape_error("path", f"{path}: no vertices or faces found")
    return vertices, faces


PLANAR_SHAPES = (Ellipse, Circle, Superellipse, FourierCurve, Polygon, Naca4, Points)
SPATIAL_SHAPES = (Ellipsoid, Mesh)

# ----------------------------------------------------------------------------------------------------------
# uniform-lamina inertia (Green's theorem on the boundary)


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


# ----------------------------------------------------------------------------------------------------------
# scenario tables

_NUMBER, _PAIR, _TRIPLE, _LIST, _MATRIX, _TEXT = "a number", "[x, y]", "[x, y, z]", "a list of numbers", \
    "a 3x3 list of lists", "a string"

_KINDS: dict[str, tuple[type, dict[str, str], tuple[str, ...]]] = {
    # kind: (class, {key: expected type}, required keys)
    "ellipse": (Ellipse, {"semi_axes": _PAIR, "center": _PAIR, "orientation": _NUMBER,
                          "blade_angle": _NUMBER}, ("semi_axes",)),
    "circle": (Circle, {"radius": _NUMBER, "center": _PAIR}, ("radius",)),
    "superellipse": (Superellipse, {"semi_axes": _PAIR, "exponent": _NUMBER, "center": _PAIR,
                                    "orientation": _NUMBER}, ("semi_axes", "exponent")),
    "fourier": (FourierCurve, {"cosine": _LIST, "sine": _LIST, "center": _PAIR, "orientation": _NUMBER},
                ("cosine",)),
    "polygon": (Polygon, {"vertices": "a list of [x, y] pairs"}, ("vertices",)),
    "naca4": (Naca4, {"code": _TEXT, "chord": _NUMBER, "center": _PAIR, "orientation": _NUMBER}, ("code",)),
    "points": (Points, {"points": "a list of [x, y] pairs"}, ("points",)),
    "ellipsoid": (Ellipsoid, {"semi_axes": _TRIPLE, "center": _TRIPLE, "rotation": _MATRIX}, ("semi_axes",)),
    "mesh": (Mesh, {"path": _TEXT, "vertices": "a list of [x, y, z] triples",
                    "faces": "a list of vertex-index lists"}, ()),
}


def _is_number(value) -> bool:
    return isinstance(value, int | float) and not isinstance(value, bool) and math.isfinite(value)


def _has_type(value, expected: str) -> bool:
    if expected == _NUMBER:
        return _is_number(value)
    if expected == _TEXT:
        return isinstance(value, str)
    if not as_sequence(value):
        return False
    if expected in (_PAIR, _TRIPLE):
        return len(value) == (2 if expected == _PAIR else 3) and all(map(_is_number, value))
    if expected == _LIST:
        return all(map(_is_number, value))
    width = {"a list of [x, y] pairs": 2, "a list of [x, y, z] triples": 3, _MATRIX: 3}.get(expected)
    if width is None:  # faces
        return all(as_sequence(row) and all(isinstance(i, int) and not isinstance(i, bool) for i in row)
                   for row in value)
    rows_ok = all(as_sequence(row) and len(row) == width and all(map(_is_number, row)) for row in value)
    return rows_ok and (expected != _MATRIX or len(value) == 3)


def _check_table(table: Mapping, kind: str) -> dict:
    cls, keys, required = _KINDS[kind]
    arguments = {}
    for key, value in table.items():
        if key == "kind":
            continue
        if key not in keys:
            raise ScenarioError(f"unknown key for kind = {kind!r} (allowed: {', '.join(keys)})",
                                field=f"shape.{key}")
        if not _has_type(value, keys[key]):
            raise ScenarioError(f"must be {keys[key]} (finite), got {value!r}", field=f"shape.{key}")
        arguments[key] = value
    for key in required:
        if key not in arguments:
            raise ScenarioError(f"missing (kind = {kind!r} needs {', '.join(required)})",
                                field=f"shape.{key}")
    return arguments


def _mesh_arguments(arguments: dict, base_dir) -> Mesh:
    if "path" in arguments:
        if "vertices" in arguments or "faces" in arguments:
            raise ScenarioError("give either path or vertices and faces, not both", field="shape.path")
        path = arguments["path"]
        if base_dir is not None and not os.path.isabs(path):
            path = os.path.join(os.fspath(base_dir), path)
        return Mesh.from_file(path)
    for key in ("vertices", "faces"):
        if key not in arguments:
            raise ScenarioError("missing (a mesh needs path, or vertices and faces)", field=f"shape.{key}")
    return Mesh(arguments["vertices"], arguments["faces"])


def shape_from_mapping(table: Mapping, *, base_dir=None):
    """Build a shape from a scenario's ``[shape]`` table.

    ``kind`` is one of ``ellipse circle superellipse fourier polygon naca4 points ellipsoid mesh`` and the
    other keys are the class's parameter names, except that an ellipse takes either ``orientation`` or the
    paper's ``blade_angle`` (``theta = -orientation``), not both; a mesh takes ``path`` (an STL or OBJ
    file, relative to ``base_dir`` if given) or ``vertices`` and ``faces``.

    Raises
    ------
    ScenarioError
        For a missing or unknown key, a value of the wrong type, NaN, or an invalid shape; ``field`` is
        ``"shape.<key>"``.
    """
    if not isinstance(table, Mapping):
        raise ScenarioError(f"must be a table, got {type(table).__name__}", field="shape")
    kind = table.get("kind")
    if kind is None:
        raise ScenarioError(f"missing (one of {', '.join(_KINDS)})", field="shape.kind")
    if not isinstance(kind, str) or kind not in _KINDS:
        raise ScenarioError(f"unknown shape kind {kind!r} (one of {', '.join(_KINDS)})", field="shape.kind")
    arguments = _check_table(table, kind)
    if kind == "ellipse" and "blade_angle" in arguments:
        if "orientation" in arguments:
            raise ScenarioError("give blade_angle or orientation, not both", field="shape.blade_angle")
        arguments["orientation"] = -float(arguments.pop("blade_angle"))
    try:
        if kind == "mesh":
            return _mesh_arguments(arguments, base_dir)
        return _KINDS[kind][0](**arguments)
    except ScenarioError:
        raise
    except HydrosleighError as exc:
        parameter = getattr(exc, "parameter", None)
        message = str(exc)
        if parameter and message.startswith(f"{parameter} "):
            message = message[len(parameter) + 1:]
        if kind == "ellipse" and parameter == "orientation" and "blade_angle" in table:
            parameter = "blade_angle"
        raise ScenarioError(message, field=f"shape.{parameter}" if parameter else "shape") from exc
