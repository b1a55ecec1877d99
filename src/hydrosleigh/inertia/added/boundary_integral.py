"""Added inertia of a planar body by a Nyström boundary-integral method.

The fluid fills the exterior of a closed curve C with the outward (into the fluid) normal n. The
potentials of the three rigid modes about a reference point r0, in the (omega, v1, v2) order, solve the
exterior Neumann problem

.. math::
    \\Delta\\phi_k = 0 \\ \\text{outside } C, \\qquad \\partial_n\\phi_k = g_k, \\qquad
    (g_1, g_2, g_3) = \\big((x-x_0)n_2 - (y-y_0)n_1,\\; n_1,\\; n_2\\big), \\qquad \\phi_k = O(1/r),

and the added inertia is ``m_jk = -rho \\oint_C phi_j g_k ds`` (the fluid's kinetic energy: H. Lamb,
*Hydrodynamics*, 6th ed., 1932, §§ 44, 72; J. N. Newman, *Marine Hydrodynamics*, 1977, § 4.13).
Green's representation formula on C gives the direct second-kind equation (D. Colton and R. Kress,
*Integral Equation Methods in Scattering Theory*, Wiley, 1983, § 3.4)

.. math::
    \\tfrac12\\phi(x) - \\oint_C \\partial_{n_y}G(x,y)\\,\\phi(y)\\,ds_y = -\\oint_C G(x,y)\\,g(y)\\,ds_y,
    \\qquad G(x,y) = -\\tfrac1{2\\pi}\\log|x-y|,

uniquely solvable on a smooth curve (``1/2`` is not an eigenvalue of the double-layer operator).

Discretisation: :mod:`.nystrom` (Kress's quadratures, graded at corners; R. Kress, *Linear Integral
Equations*, 3rd ed., 2014, § 12.3; Kress, Numer. Math. 58 (1990) 145-161) and, for polygons,
:mod:`.polygon` (collinear vertices merged, graded at the true corners only). Each solve is done on the
curve moved to its arc-length centroid and scaled to unit size, so that the result is covariant under
scaling (``m_omega omega ~ rho L^4``, ``m_omega v ~ rho L^3``, ``m_v v ~ rho L^2``) and free of overflow
for any shape ``hydrosleigh.shapes`` accepts; the unit-size tensor is checked (finite, symmetric positive
semidefinite to the solver's accuracy, converged) before it is scaled and moved to the body origin.
A result that fails a check is never returned: :class:`BoundaryIntegralError` says what failed.
"""

from __future__ import annotations

import warnings
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ..._threads import blas_threads
from ...errors import HydrosleighError, InertiaError
from ...shapes import PiecewiseBoundary, SmoothBoundary
from ..transport import transport_planar
from .nystrom import Nodes, discretize, kress_log_weights, operators
from .polygon import PolygonOutline, discretize_polygon

__all__ = ["BoundaryIntegralError", "ConvergenceError", "BoundaryIntegralResult", "MAX_NODES",
           "boundary_integral_added_inertia", "discretize", "kress_log_weights", "solve_added_inertia"]

_TWO_PI = 2.0 * np.pi
MAX_NODES = 16384  # a dense N x N system: 2 GiB per matrix at this size
_RICHARDSON_SAFETY = 3.0
PSD_ERROR_CAP = 1e-2  # the largest error estimate that may widen the semidefiniteness check
_BYTES_PER_NODE2 = 8 * 4  # the assembly holds about four real N x N arrays


class BoundaryIntegralError(InertiaError):
    """The boundary-integral solve cannot give a trustworthy tensor (the message says why)."""


class ConvergenceError(BoundaryIntegralError):
    """The refinement did not reach ``rtol`` within ``max_nodes``."""


@dataclass(frozen=True)
class BoundaryIntegralResult:
    """The tensor about the body origin, the number of nodes used and the estimated relative error."""

    matrix: np.ndarray
    nodes: int
    error_estimate: float
    converged: bool


def solve_added_inertia(nodes: Nodes, density: float = 1.0, reference: complex = 0.0, *,
                        blas_threads_limit: int | None = None) -> np.ndarray:
    """The 3x3 added inertia about ``reference`` (body coordinates, body axes) from one discretisation.

    Solves the Nyström system for the three Neumann data at once (one LU) and evaluates

    .. math:: m_{jk} = -\\rho \\sum_i w_i\\, \\phi_j(t_i)\\, g_k(t_i), \\qquad w_i = \\frac{2\\pi}{N}|z'(t_i)|,

    symmetrised (the asymmetry is at the level of the discretisation error). The dense products and the
    LU run with ``blas_threads_limit`` BLAS threads (:func:`hydrosleigh._threads.blas_threads`; default 1).
    """
    active = nodes.active
    double_layer, single_layer = operators(nodes)
    z, dz = nodes.z[active] - reference, nodes.dz[active]
    normal = -1j * dz / np.abs(dz)
    moment = np.imag(np.conj(z) * normal)
    if nodes.cells is not None:
        _cell_means(nodes, reference, normal, moment)
    data = np.column_stack([moment, normal.real, normal.imag])
    with blas_threads(blas_threads_limit):
        potentials = np.linalg.solve(double_layer, -(single_layer @ data))
    weights = (_TWO_PI / nodes.total) * np.abs(dz)
    matrix = -density * potentials.T @ (weights[:, None] * data)
    return 0.5 * (matrix + matrix.T)


def _cell_means(nodes: Nodes, reference: complex, normal: np.ndarray, moment: np.ndarray) -> None:
    """Neumann data of the cells with pieces (a polyline's kinks): the means over the cell of the normal and
    of the rotation datum ``(y - y0) x n``, exact for straight pieces, in place of the node's values (the
    normal jumps inside such a cell; its value at the node alone is a first-order error)."""
    node, start, end, _, _ = nodes.cells
    column = np.cumsum(nodes.active) - 1
    keep = nodes.active[node]
    node, start, end = column[node[keep]], start[keep], end[keep]
    if node.size == 0:
        return
    scaled_normal = -1j * (end - start)  # unit normal times piece length
    middle = 0.5 * (start + end) - reference
    length = np.bincount(node, np.abs(end - start), normal.size)
    cells = np.unique(node)
    normal[cells] = (np.bincount(node, scaled_normal.real, normal.size)
                     + 1j * np.bincount(node, scaled_normal.imag, normal.size))[cells] / length[cells]
    moment[cells] = np.bincount(node, np.imag(np.conj(middle) * scaled_normal), normal.size)[cells] / length[cells]


@dataclass(frozen=True)
class _Curve:
    """A boundary prepared for refinement: unit-size nodes for any count, and how to judge them."""

    nodes: Callable[[int], Nodes]
    minimum: int
    start: int
    rtol: float
    origin: complex
    scale: float
    cautious: bool  # ungraded kinks: guard the estimate against two solves agreeing by accident
    flat: int  # near-flat (ungraded) vertices
    what: str


def _even_at_least(count: int) -> int:
    return count + count % 2


def _normalised(nodes: Nodes, origin: complex, scale: float) -> Nodes:
    return Nodes((nodes.z - origin) / scale, nodes.dz / scale, nodes.d2z / scale, nodes.parameter,
                 nodes.total, nodes.active)


def _centroid_and_size(z: np.ndarray, speed: np.ndarray) -> tuple[complex, float]:
    origin = complex(np.sum(z * speed) / np.sum(speed))
    return origin, float(np.max(np.abs(z - origin)))


def _prepare(boundary, grading: int) -> _Curve:
    if isinstance(boundary, PolygonOutline):
        vertices = boundary.vertices
        lengths = np.abs(boundary.edges)
        origin, scale = _centroid_and_size(0.5 * (vertices + np.roll(vertices, -1)), lengths)
        unit = boundary.scaled(origin, scale)
        minimum = boundary.minimum_nodes()
        corners = boundary.corners.size
        what = f"a polygon with {vertices.size} vertices ({corners} graded corners)"
        flat = vertices.size - corners
        return _Curve(lambda n: discretize_polygon(unit, n, grading), minimum, max(64, 2 * minimum), 1e-6,
                      origin, scale, flat > 0, flat, what)
    if isinstance(boundary, SmoothBoundary):
        rtol = 1e-12 if boundary.smoothness == "analytic" else 1e-7
        minimum, start, what = 16, 32, "a smooth curve"
    elif isinstance(boundary, PiecewiseBoundary):
        rtol, minimum = 1e-6, _even_at_least(max(16, 4 * len(boundary.segments)))
        start, what = max(64, 2 * minimum), f"a curve of {len(boundary.segments)} segments"
    else:
        raise HydrosleighError(f"boundary must be a SmoothBoundary or PiecewiseBoundary, got "
                               f"{type(boundary).__name__}")
    sample = discretize(boundary, max(256, minimum), grading)
    origin, scale = _centroid_and_size(sample.z, np.abs(sample.dz))
    return _Curve(lambda n: _normalised(discretize(boundary, n, grading), origin, scale), minimum, start, rtol,
                  origin, scale, False, 0, what)


def _count(value, name: str, lowest: int) -> int:
    if isinstance(value, bool) or not isinstance(value, int | np.integer):
        raise HydrosleighError(f"{name} must be an integer, got {type(value).__name__}")
    value = int(value)
    if value < lowest:
        raise HydrosleighError(f"{name} must be at least {lowest}, got {value}")
    if value > MAX_NODES:
        gib = _BYTES_PER_NODE2 * float(value) ** 2 / 2**30
        raise HydrosleighError(f"{name} must be at most {MAX_NODES} (the dense solve would need about "
                               f"{gib:.3g} GiB), got {value}")
    return value


def _tolerance(rtol) -> float:
    if isinstance(rtol, bool) or not isinstance(rtol, int | float | np.integer | np.floating):
        raise HydrosleighError(f"rtol must be a real number, got {type(rtol).__name__}")
    rtol = float(rtol)
    if not 0.0 < rtol < 1.0:
        raise HydrosleighError(f"rtol must be in (0, 1), got {rtol}")
    return rtol


def _relative_change(coarse: np.ndarray, fine: np.ndarray) -> float:
    return float(np.max(np.abs(fine - coarse)) / np.max(np.abs(fine)))


def _refine(curve: _Curve, nodes: int | None, rtol: float, max_nodes: int, threads):
    """Solve at doubling node counts until the estimate meets ``rtol``; the unit-size tensors and counts."""

    def solve(total):
        return solve_added_inertia(curve.nodes(total), blas_threads_limit=threads)

    if nodes is not None:
        if nodes % 2 or nodes < 2 * curve.minimum:
            raise HydrosleighError(f"nodes must be an even number >= {2 * curve.minimum} for {curve.what}, "
                                   f"got {nodes}")
        return [solve(nodes // 2), solve(nodes)], nodes
    if curve.start > max_nodes:
        raise BoundaryIntegralError(f"max_nodes={max_nodes} is too small for {curve.what}: its corners need "
                                    f"at least {curve.start} nodes (raise max_nodes up to {MAX_NODES}, or "
                                    f"give fewer sharp corners)")
    total = curve.start
    history = [solve(total // 2), solve(total)]
    while (_estimate(history, curve.cautious, _away(total, curve))[1] > rtol or (
            curve.cautious and len(history) < 3)) and (step := _next(total, max_nodes, curve.cautious)):
        total = step
        history.append(solve(total))
    return history, total


def _next(total: int, max_nodes: int, cautious: bool) -> int:
    """The next node count: double, or (graded and smooth curves only, whose estimate is the change of
    any large enough refinement: with the graded corners' order 8 or more, a factor 1.4 leaves at most
    7% of the coarser solve's error out) ``max_nodes`` itself when doubling would pass it; 0 when there is
    none."""
    if 2 * total <= max_nodes:
        return 2 * total
    last = max_nodes - max_nodes % 2
    return last if not cautious and last >= 1.4 * total else 0


def _away(total: int, curve: _Curve) -> bool:
    return total >= 4 * curve.flat or 4 * total <= curve.flat


def _estimate(history: list, cautious: bool, away: bool = False) -> tuple[np.ndarray, float]:
    """The best tensor of a refinement and its estimated relative error.

    Graded and smooth curves: the last solve, and the relative change of the last doubling (the coarser
    solve's error). Polygons with near-flat vertices (second order, :mod:`.polygon`): when the last two
    changes shrink by a factor between 2 and 8 (second order, as measured), the Richardson extrapolation
    ``R_N = (4 m_N - m_{N/2}) / 3``. Its error is estimated by the last change of ``R`` when the changes of
    ``R`` themselves shrink by at least 2.5 (about three times the error of ``R_N``, which converges at
    second order too) and the node count is ``away`` from the vertex count (at least four times more, or
    four times fewer, than the near-flat vertices), and otherwise by three times the larger of the last
    change of ``R`` and the one before (where a cell holds about one vertex, successive ``R`` can agree
    by accident: measured on regular polygons of 200 to 500 vertices at 256 nodes, the error then reaches
    three times the last change). Without second-order behaviour: the last solve and the larger of the
    last change and half the one before.
    """
    last = _relative_change(history[-2], history[-1])
    if not cautious or len(history) < 3:
        return history[-1], last
    before = _relative_change(history[-3], history[-2])
    if not (before > 0.0 and 0.125 <= last / before <= 0.5):
        return history[-1], max(last, 0.5 * before)
    tail = history[-4:]
    extrapolated = [(4.0 * fine - coarse) / 3.0 for coarse, fine in zip(tail[:-1], tail[1:], strict=True)]
    changes = [_relative_change(a, b) for a, b in zip(extrapolated[:-1], extrapolated[1:], strict=True)]
    if away and len(changes) > 1 and changes[-1] <= changes[-2] / 2.5:
        return extrapolated[-1], changes[-1]
    return extrapolated[-1], _RICHARDSON_SAFETY * max(changes)


def _checked(unit: np.ndarray, error: float, curve: _Curve) -> np.ndarray:
    """The unit-size tensor, or :class:`BoundaryIntegralError` if it is not finite and PSD to accuracy."""
    if not np.all(np.isfinite(unit)):
        raise BoundaryIntegralError(f"the boundary-integral solve of {curve.what} gave a non-finite tensor "
                                    f"(a degenerate or self-touching outline?)")
    eigenvalues = np.linalg.eigvalsh(unit)
    # the estimate widens the tolerance for a thin body's near-zero direction, but never past 10 % of the
    # largest eigenvalue: a fixed-node solve whose estimate is of order one is no licence for a negative mass
    tolerance = max(10.0 * min(error, PSD_ERROR_CAP), 1e-13) * eigenvalues[-1]
    if eigenvalues[-1] <= 0.0 or eigenvalues[0] < -tolerance:
        raise BoundaryIntegralError(f"the boundary-integral solve of {curve.what} gave a tensor that is not "
                                    f"positive semidefinite (eigenvalues {eigenvalues.tolist()}): the "
                                    f"discretisation does not resolve the outline")
    return unit


def _to_body_origin(unit: np.ndarray, curve: _Curve, density: float) -> np.ndarray:
    """Scale the unit-size tensor (``L^4, L^3, L^2``) and move it from the centroid to the origin."""
    factors = np.array([curve.scale**2, curve.scale, curve.scale])
    with np.errstate(over="ignore", under="ignore"):
        scaled = density * unit * np.outer(factors, factors)
        matrix = transport_planar(scaled, (curve.origin.real, curve.origin.imag))
    finest = np.finfo(float).tiny / np.finfo(float).eps  # entries 1e-16 of the largest stay normal
    if density > 0.0 and curve.scale**4 * np.max(np.abs(unit)) < finest:
        raise BoundaryIntegralError(f"{curve.what} of size {curve.scale:.3g} is too small: its added inertia "
                                    f"(rho L^4 for rotation) underflows float64")
    if not np.all(np.isfinite(matrix)):
        raise BoundaryIntegralError(f"{curve.what} of size {curve.scale:.3g} at "
                                    f"{abs(curve.origin):.3g} from the origin is too large: its added "
                                    f"inertia overflows float64")
    return 0.5 * (matrix + matrix.T)


def boundary_integral_added_inertia(boundary, density: float = 1.0, *, nodes: int | None = None,
                                    rtol: float | None = None, max_nodes: int = 2048, grading: int = 8,
                                    on_unconverged: str = "raise",
                                    blas_threads: int | None = None) -> BoundaryIntegralResult:
    """Added inertia of a closed curve about the body origin, in body axes, refined to ``rtol``.

    Parameters
    ----------
    boundary : SmoothBoundary, PiecewiseBoundary or PolygonOutline
        From a planar shape's ``boundary()``, or :func:`.polygon.polygon_outline` of a polygon's vertices.
    density : float
        Fluid density per unit area.
    nodes : int, optional
        Use exactly this many (even) nodes; the error estimate then compares with ``nodes // 2``.
    rtol : float, optional
        Target relative change (in the largest entry) between successive doublings of the node count:
        By default ``1e-12`` for analytic curves, ``1e-7`` for finitely smooth ones (the splines of
        ``Points``) and ``1e-6`` for piecewise curves and polygons. The estimate is the coarser solve's
        error; the returned finer solve is better (spectrally so for smooth curves; by about ``2^-8`` for
        the square, ``10^-1`` for a NACA foil at 2048 nodes). For a polygon with ungraded near-flat
        vertices (algebraic convergence) the estimate is at least half the change of the doubling before.
    max_nodes : int
        Stop doubling here (at most ``MAX_NODES``).
    grading : int
        Order ``p`` (2 to 16) of Kress's grading at corners.
    on_unconverged : {"raise", "warn"}
        What happens when ``rtol`` is not met by ``max_nodes``: :class:`ConvergenceError` (the default:
        an unconverged result is never returned silently), or, when asked for explicitly, a
        :class:`RuntimeWarning` and a result with ``converged=False`` (for convergence studies). A
        non-finite tensor or one that is not positive semidefinite to the estimated accuracy always raises
        :class:`BoundaryIntegralError`.
    blas_threads : int, optional
        BLAS threads for the dense solve (:mod:`hydrosleigh._threads`; default ``HYDROSLEIGH_BLAS_THREADS`` or 1).

    The tensor is computed for the curve moved to its arc-length centroid and scaled to unit size, then
    scaled back and moved to the origin with :func:`hydrosleigh.inertia.transport.transport_planar`.
    """
    if isinstance(grading, bool) or not isinstance(grading, int | np.integer) or not 2 <= grading <= 16:
        raise HydrosleighError(f"grading must be an integer from 2 to 16, got {grading!r}")
    curve = _prepare(boundary, int(grading))
    if on_unconverged not in ("warn", "raise"):
        raise HydrosleighError(f"on_unconverged must be 'warn' or 'raise', got {on_unconverged!r}")
    nodes = None if nodes is None else _count(nodes, "nodes", 16)
    max_nodes = _count(max_nodes, "max_nodes", 16)
    rtol = curve.rtol if rtol is None else _tolerance(rtol)
    history, total = _refine(curve, nodes, rtol, max_nodes, blas_threads)
    if nodes is None:
        best, error = _estimate(history, curve.cautious, _away(total, curve))
    else:
        best, error = history[-1], _relative_change(*history[-2:])
    unit = _checked(best, error, curve)
    converged = error <= rtol
    if nodes is None and not converged:
        message = (f"boundary-integral added inertia of {curve.what} reached max_nodes={max_nodes} with an "
                   f"estimated relative error {error:.2g} > rtol={rtol:.2g}")
        if on_unconverged == "raise":
            raise ConvergenceError(message + " (raise max_nodes or rtol)")
        warnings.warn(message, RuntimeWarning, stacklevel=2)
    density = float(density)
    return BoundaryIntegralResult(_to_body_origin(unit, curve, density), total, error, converged)
