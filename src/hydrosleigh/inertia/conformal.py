"""The exterior conformal map of a planar profile, its conformal centre and its logarithmic capacity.

For a simple closed curve ``Gamma`` the Riemann mapping theorem gives one conformal map of ``|w| > 1``
onto the exterior of ``Gamma`` with ``f(inf) = inf`` and ``f'(inf) > 0``,

.. math:: z = f(w) = C\\,w + c_0 + \\frac{c_1}{w} + \\frac{c_2}{w^2} + \\cdots, \\qquad C > 0,

where ``C = cap(Gamma)`` is the logarithmic capacity and ``c_0`` the *conformal centre* (the point at which
the Kutta-Joukowski force of a circulation acts: Chaplygin; L. M. Milne-Thomson, *Theoretical
Hydrodynamics*, 5th ed., 1968, § 9.5). The equilibrium measure ``mu`` of ``Gamma`` (the harmonic measure
seen from infinity) is the image of ``d theta / 2 pi`` on ``|w| = 1``, and its logarithmic potential is
constant on ``Gamma`` (T. Ransford, *Potential Theory in the Complex Plane*, Cambridge, 1995, Thms 3.3.4,
4.4.4 and 5.2.1):

.. math::
    \\int_\\Gamma \\log|z - \\zeta|\\,\\sigma(\\zeta)\\,ds_\\zeta = \\log C \\ (z \\in \\Gamma), \\qquad
    \\int_\\Gamma \\sigma\\,ds = 1, \\qquad d\\mu = \\sigma\\,ds .

This single-layer (Symm) equation, with ``log C`` as one more unknown, is solved with Kress's Nyström
quadrature of the boundary-integral solver (R. Kress, *Linear Integral Equations*, 3rd ed., 2014,
§§ 12.3, 13.5; the numerical conformal mapping by Symm's equation: P. Henrici, *Applied and Computational
Complex Analysis*, vol. 3, Wiley, 1986, § 16.6). Then

.. math::
    c_0 = \\int_\\Gamma \\zeta\\,d\\mu, \\qquad \\theta(s) = \\theta_0 + 2\\pi\\int_0^s \\sigma\\,ds', \\qquad
    c_k = \\frac1{2\\pi}\\oint \\zeta(\\theta)\\,e^{ik\\theta}\\,d\\theta \\ (k \\ge -1,\\ c_{-1} = C),

where ``theta(s)`` is the boundary correspondence (``f(e^{i theta(s)}) = zeta(s)``: on ``Gamma`` the
Green function ``log|f^-1|`` vanishes and ``d theta = d_n g ds = 2 pi sigma ds``), and ``theta_0`` makes
``C`` real and positive. The solve runs on the curve moved to its arc-length centroid and scaled to unit
size, at doubling node counts until the coefficients change by less than ``rtol``: spectral for analytic
curves (``1e-12`` by 64 to 256 nodes), algebraic with graded nodes at corners.
"""

from __future__ import annotations

import cmath
from dataclasses import dataclass

import numpy as np

from ..errors import HydrosleighError
from ..shapes import PLANAR_SHAPES, Circle, Ellipse, PiecewiseBoundary, Polygon, SmoothBoundary
from .added.boundary_integral import BoundaryIntegralError, ConvergenceError, _count, _tolerance
from .added.boundary_integral import _prepare as prepare_curve
from .added.nystrom import Nodes, operators
from .added.polygon import PolygonOutline, polygon_outline

__all__ = ["ExteriorMap", "exterior_map", "conformal_center", "capacity", "ellipse_exterior_map"]

_TWO_PI = 2.0 * np.pi


@dataclass(frozen=True, eq=False)
class ExteriorMap:
    """``z = C w + c0 + sum_k c_k w^-k`` (``k = 1 .. terms``), mapping ``|w| > 1`` onto a profile's exterior.

    Attributes
    ----------
    C : float
        The logarithmic capacity (``> 0``).
    c0 : complex
        The conformal centre, body coordinates ``x + i y``.
    coefficients : ndarray of complex
        ``(c_1, ..., c_K)``; read-only.
    error_estimate : float
        Relative change of ``(C, c0, c_k) / C`` at the last doubling (0 for a closed form).
    nodes : int or None
        Boundary nodes of the solve (``None`` for a closed form).
    """

    C: float
    c0: complex
    coefficients: np.ndarray
    error_estimate: float = 0.0
    nodes: int | None = None

    def __post_init__(self):
        coefficients = np.array(self.coefficients, dtype=complex)
        if not (np.isfinite(self.C) and self.C > 0.0) or not cmath.isfinite(complex(self.c0)) or not np.all(
                np.isfinite(coefficients)):
            raise BoundaryIntegralError(f"exterior map coefficients must be finite with C > 0, got C={self.C}")
        coefficients.setflags(write=False)
        object.__setattr__(self, "C", float(self.C))
        object.__setattr__(self, "c0", complex(self.c0))
        object.__setattr__(self, "coefficients", coefficients)

    @property
    def center(self) -> np.ndarray:
        """The conformal centre as the array ``(x, y)``."""
        return np.array([self.c0.real, self.c0.imag])

    def __call__(self, w):
        """``f(w)`` for ``|w| >= 1`` (the truncated series; on ``|w| = 1`` it converges as the ``c_k`` decay)."""
        w = np.asarray(w, dtype=complex)
        inverse = 1.0 / w
        total = np.zeros_like(w)
        for c in self.coefficients[::-1]:  # Horner in 1/w
            total = (total + c) * inverse
        return self.C * w + self.c0 + total

    def derivative(self, w):
        """``f'(w)``."""
        w = np.asarray(w, dtype=complex)
        k = np.arange(1, self.coefficients.size + 1)
        return self.C - np.sum(k * self.coefficients * w[..., None] ** (-k - 1), axis=-1)

    def inverse(self, z, tol: float = 1e-13, max_iterations: int = 60):
        """``w = f^-1(z)`` for points ``z`` outside the profile, by Newton's method from ``(z - c0) / C``.

        Raises :class:`HydrosleighError` for a point inside the profile (``|w| < 1``) or where Newton's method
        does not converge (a point very close to a corner).
        """
        z = np.asarray(z, dtype=complex)
        w = (z - self.c0) / self.C
        w = np.where(np.abs(w) < 1.0, w / np.maximum(np.abs(w), 1e-300), w)
        for _ in range(max_iterations):
            step = (self(w) - z) / self.derivative(w)
            w = w - step
            if np.all(np.abs(step) <= tol * np.abs(w)):
                break
        else:
            raise HydrosleighError(f"z: Newton's method for the inverse map did not converge in "
                                   f"{max_iterations} steps (a point too close to a corner?)")
        if np.any(np.abs(w) < 1.0 - 1e-9):
            raise HydrosleighError("z must lie outside the profile: some points map to |w| < 1")
        return w


def ellipse_exterior_map(semi_axes, center=(0.0, 0.0), orientation: float = 0.0) -> ExteriorMap:
    """The exact map of the ellipse with semi-axes ``(a, b)``: ``C = (a + b)/2``, ``c0`` the centre,
    ``c1 = e^{2 i alpha} (a - b)/2`` and no further terms.

    With ``zeta = e^{i theta}``, ``a cos theta + i b sin theta = (a+b)/2 zeta + (a-b)/2 zeta^-1``; turning
    by ``alpha`` (``z = e^{i alpha} z'``) and renaming ``w = e^{i alpha} zeta`` keeps ``C`` real and
    multiplies ``c1`` by ``e^{2 i alpha}``. The flat plate ``b = 0`` is included (``C = a/2``).
    """
    a, b = (float(s) for s in semi_axes)
    turn = cmath.exp(2j * float(orientation))
    return ExteriorMap(0.5 * (a + b), complex(*center), np.array([turn * 0.5 * (a - b)]))


def _prepare(shape, grading: int):
    """The unit-size curve of the boundary-integral solver (its ``nodes``, ``start``, ``origin``, ``scale``)
    and this solve's default ``rtol``."""
    if isinstance(shape, Polygon):
        shape = polygon_outline(shape.vertices)
    boundary = shape.boundary() if isinstance(shape, PLANAR_SHAPES) else shape
    if not isinstance(boundary, SmoothBoundary | PiecewiseBoundary | PolygonOutline):
        names = ", ".join(s.__name__ for s in PLANAR_SHAPES)
        raise HydrosleighError(f"shape must be a planar shape of hydrosleigh.shapes ({names}) or a boundary, "
                               f"got {type(shape).__name__}")
    curve = prepare_curve(boundary, grading)
    analytic = isinstance(boundary, SmoothBoundary) and boundary.smoothness == "analytic"
    return curve, 1e-12 if analytic else (1e-6 if curve.cautious else 1e-8)


def _solve(nodes: Nodes, terms: int) -> np.ndarray:
    """``(C, c0, c1, ..., c_terms, C')`` of the unit-size curve from one discretisation (``C'`` the capacity
    from the boundary correspondence, a check on ``C`` from the Robin constant)."""
    active = nodes.active
    _, single = operators(nodes, double_layer=False)
    size = single.shape[0]
    weights = (_TWO_PI / nodes.total) * np.abs(nodes.dz[active])
    system = np.zeros((size + 1, size + 1))
    system[:size, :size] = -_TWO_PI * single  # int log|z - zeta| sigma ds
    system[:size, size] = -1.0
    system[size, :size] = weights
    right = np.zeros(size + 1)
    right[size] = 1.0
    solution = np.linalg.solve(system, right)
    density = np.zeros(nodes.total)
    density[active] = solution[:size] * np.abs(nodes.dz[active])  # sigma |z'| on the t grid
    log_capacity = solution[size]
    # theta(t) = t + int_0^t (2 pi sigma |z'| - 1): integrate the zero-mean periodic part spectrally
    rate = np.fft.rfft(_TWO_PI * density - 1.0)
    k = np.arange(rate.size)
    rate[0] = 0.0
    rate[1:] /= 1j * k[1:]
    if nodes.total % 2 == 0:
        rate[-1] = 0.0
    theta = nodes.parameter + np.fft.irfft(rate, nodes.total)
    theta -= theta[0]
    z = np.zeros(nodes.total, dtype=complex)
    z[active] = nodes.z[active]
    measure = (_TWO_PI / nodes.total) * density  # d mu at each node
    center = np.sum(z * measure)
    raw = np.array([np.sum(z * np.exp(1j * m * theta) * measure) for m in range(-1, terms + 1)])
    turn = raw[0] / abs(raw[0])  # e^{-i theta_0} C' = C > 0
    coefficients = raw * turn ** np.arange(-1, terms + 1)
    capacity = float(np.exp(log_capacity))
    return np.concatenate([[capacity, center], coefficients[2:], [coefficients[0].real]])


def exterior_map(shape, terms: int = 16, *, rtol: float | None = None, max_nodes: int = 4096,
                 grading: int = 8) -> ExteriorMap:
    """The exterior conformal map ``z = C w + c0 + sum_k c_k w^-k`` of a planar shape (module notes).

    Parameters
    ----------
    shape : planar shape of :mod:`hydrosleigh.shapes`, or a SmoothBoundary / PiecewiseBoundary
        Body coordinates. Ellipses and circles take the closed form :func:`ellipse_exterior_map`.
    terms : int
        The number ``K`` of coefficients ``c_1 .. c_K`` (0 to 256).
    rtol : float, optional
        Target relative change of ``(C, c0, c_k)`` (relative to ``C``) at a doubling of the nodes; by
        default ``1e-12`` for analytic curves, ``1e-8`` for finitely smooth ones (``Points``) and for curves
        with corners (polygons, NACA foils), which converge algebraically, and ``1e-6`` for polygons with
        near-flat vertices (second order, :mod:`.added.polygon`).
    max_nodes : int
        Stop doubling here; :class:`~hydrosleigh.inertia.added.boundary_integral.ConvergenceError` if
        ``rtol`` is not met.
    grading : int
        Kress's grading order at corners (2 to 16).

    Returns
    -------
    ExteriorMap
        ``.C`` (capacity), ``.c0`` (conformal centre), ``.coefficients``, ``__call__``, ``inverse``.
    """
    if isinstance(terms, bool) or not isinstance(terms, int | np.integer) or not 0 <= terms <= 256:
        raise HydrosleighError(f"terms must be an integer from 0 to 256, got {terms!r}")
    terms = int(terms)
    max_nodes = _count(max_nodes, "max_nodes", 32)
    rtol = None if rtol is None else _tolerance(rtol)
    if isinstance(grading, bool) or not isinstance(grading, int) or not 2 <= grading <= 16:
        raise HydrosleighError(f"grading must be an integer from 2 to 16, got {grading!r}")
    if isinstance(shape, Circle):
        shape = shape.as_ellipse()
    if isinstance(shape, Ellipse):
        exact = ellipse_exterior_map(shape.semi_axes, shape.center, shape.orientation)
        return ExteriorMap(exact.C, exact.c0, np.concatenate([exact.coefficients, np.zeros(terms)])[:terms])
    prepared, default_rtol = _prepare(shape, grading)
    rtol = default_rtol if rtol is None else rtol
    total = prepared.start
    if total > max_nodes:
        raise BoundaryIntegralError(f"max_nodes={max_nodes} is too small: the shape's corners need at least "
                                    f"{total} nodes")
    coarse, fine = _solve(prepared.nodes(total // 2), terms), _solve(prepared.nodes(total), terms)
    while (change := _change(coarse, fine)) > rtol and 2 * total <= max_nodes:
        total *= 2
        coarse, fine = fine, _solve(prepared.nodes(total), terms)
    if not change <= rtol:
        raise ConvergenceError(f"the exterior map reached max_nodes={max_nodes} with an estimated relative "
                               f"error {change:.2g} > rtol={rtol:.2g} (raise max_nodes or rtol)")
    scale = prepared.scale
    return ExteriorMap(fine[0].real * scale, prepared.origin + fine[1] * scale, fine[2:-1] * scale, change, total)


def _change(coarse: np.ndarray, fine: np.ndarray) -> float:
    """The relative change at a doubling, or the disagreement of the two capacities if that is larger (the
    Robin constant of the solve against ``|(1/2 pi) int zeta e^{-i theta} d theta|`` of the correspondence)."""
    if not np.all(np.isfinite(fine)):
        return np.inf
    change = np.max(np.abs(fine[:-1] - coarse[:-1])) / abs(fine[0])
    return float(max(change, abs(fine[-1] - fine[0]) / abs(fine[0])))


def conformal_center(shape, **options) -> np.ndarray:
    """The conformal centre ``c0`` of a planar shape, body coordinates ``(x, y)`` (see :func:`exterior_map`)."""
    return exterior_map(shape, terms=0, **options).center


def capacity(shape, **options) -> float:
    """The logarithmic capacity ``C`` of a planar shape (see :func:`exterior_map`)."""
    return exterior_map(shape, terms=0, **options).C
