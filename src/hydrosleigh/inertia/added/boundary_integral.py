"""Added inertia of a planar body by a Nyström boundary-integral method.

The fluid fills the exterior of a closed curve C with the outward (into the fluid) normal n. The
potentials of the three rigid modes about a reference point r0, in the (omega, v1, v2) order, solve the
exterior Neumann problem

.. math::
    \\Delta\\phi_k = 0 \\ \\text{outside } C, \\qquad \\partial_n\\phi_k = g_k, \\qquad
    (g_1, g_2, g_3) = \\big((x-x_0)n_2 - (y-y_0)n_1,\\; n_1,\\; n_2\\big), \\qquad \\phi_k = O(1/r),

and the added inertia is ``m_jk = -rho \\oint_C phi_j g_k ds`` (the fluid's kinetic energy, Lamb §§ 44,
72; Newman, *Marine Hydrodynamics*, 1977, § 4.13). Green's representation formula on C gives the direct
second-kind equation (Colton & Kress, *Integral Equation Methods in Scattering Theory*, 1983, § 3.4)

.. math::
    \\tfrac12\\phi(x) - \\oint_C \\partial_{n_y}G(x,y)\\,\\phi(y)\\,ds_y = -\\oint_C G(x,y)\\,g(y)\\,ds_y,
    \\qquad G(x,y) = -\\tfrac1{2\\pi}\\log|x-y|,

uniquely solvable on a smooth curve (``1/2`` is not an eigenvalue of the double-layer operator).

Discretisation. On a smooth curve ``z(t)``, ``t_j = j pi/n`` (``N = 2n`` nodes): the double-layer kernel
is smooth (its diagonal is ``-kappa |z'| / 4 pi``) and takes the trapezoidal rule; the single layer is
split as ``L1(t,s) log(4 sin^2((t-s)/2)) + L2(t,s)`` and the logarithm takes Kress's weights

.. math::
    R_j(t) = -\\frac{2\\pi}{n}\\sum_{m=1}^{n-1}\\frac{\\cos m(t-t_j)}{m} - \\frac{\\pi}{n^2}\\cos n(t-t_j)

(R. Kress, *Linear Integral Equations*, 3rd ed., 2014, § 12.3; Kress, Math. Comput. Modelling 15, 1991).
Both converge exponentially for analytic curves. A curve with corners is reparametrised on each smooth
segment by Kress's sigmoidal grading ``w`` of order ``p`` (Kress, Numer. Math. 58, 1990, 145-161), which
clusters the nodes at the corners so that the integrands vanish there to order ``p``; the corner nodes
drop out and the same quadratures apply, converging algebraically at a rate measured in the tests.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from scipy.linalg import lu_factor, lu_solve

from ...errors import HydrosleighError
from ...shapes import PiecewiseBoundary, SmoothBoundary
from ..transport import transport_planar

__all__ = ["BoundaryIntegralResult", "boundary_integral_added_inertia", "discretize", "solve_added_inertia"]

_TWO_PI = 2.0 * np.pi
_CORNER_EXCLUSION = 1e-12  # nodes this close (in the segment parameter u) to a corner drop out


@dataclass(frozen=True)
class Nodes:
    """Quadrature nodes on the curve: positions, first and second derivatives in the parameter."""

    z: np.ndarray
    dz: np.ndarray
    d2z: np.ndarray
    parameter: np.ndarray  # the equispaced parameter values t_j (for the logarithmic weights)
    total: int  # N, the number of equispaced nodes before dropping corner nodes
    active: np.ndarray  # False at the corners and within 1e-12 (in u) of them: their weight is negligible


@lru_cache(maxsize=32)
def kress_log_weights(total: int) -> np.ndarray:
    """``R[k]``: weight of node ``j`` for ``int log(4 sin^2((t_i - s)/2)) f(s) ds`` when ``i - j = k``."""
    n = total // 2
    k = np.arange(total)
    m = np.arange(1, n)
    weights = -(_TWO_PI / n) * (np.cos(np.outer(k, m) * np.pi / n) @ (1.0 / m))
    weights -= (np.pi / n**2) * np.where(k % 2 == 0, 1.0, -1.0)
    weights.setflags(write=False)
    return weights


def _grading(sigma: np.ndarray, p: int):
    """Kress's grading ``w`` on ``[0, 2 pi]`` and its first two derivatives; ``w^(k) = 0`` at the ends for
    ``k < p``.

    .. math:: w(s) = 2\\pi\\frac{v(s)^p}{v(s)^p + v(2\\pi-s)^p}, \\quad
        v(s) = \\Big(\\frac1p - \\frac12\\Big)\\Big(\\frac{\\pi-s}{\\pi}\\Big)^3 + \\frac1p\\,\\frac{s-\\pi}{\\pi}
        + \\frac12
    """
    c = 1.0 / p - 0.5

    def v(s):
        x = (np.pi - s) / np.pi
        return c * x**3 - x / p + 0.5, (-3.0 * c * x**2 + 1.0 / p) / np.pi, 6.0 * c * x / np.pi**2

    v1, dv1, d2v1 = v(sigma)
    v2, dv2, d2v2 = v(_TWO_PI - sigma)
    a, da, d2a = v1**p, p * v1 ** (p - 1) * dv1, p * (p - 1) * v1 ** (p - 2) * dv1**2 + p * v1 ** (p - 1) * d2v1
    b, db, d2b = v2**p, -p * v2 ** (p - 1) * dv2, p * (p - 1) * v2 ** (p - 2) * dv2**2 + p * v2 ** (p - 1) * d2v2
    s = a + b
    num = da * b - a * db
    w = _TWO_PI * a / s
    dw = _TWO_PI * num / s**2
    d2w = _TWO_PI * ((d2a * b - a * d2b) / s**2 - 2.0 * num * (da + db) / s**3)
    return w, dw, d2w


def _segment_node_counts(lengths, total: int, minimum: int = 4) -> np.ndarray:
    """Nodes per segment, proportional to length, at least ``minimum`` each, summing to ``total``."""
    lengths = np.asarray(lengths, dtype=np.float64)
    share = lengths / lengths.sum() * (total - minimum * lengths.size)
    counts = minimum + np.floor(share).astype(int)
    leftover = total - counts.sum()
    counts[np.argsort(share - np.floor(share))[::-1][:leftover]] += 1
    return counts


def discretize(boundary, total: int, grading: int = 8) -> Nodes:
    """The ``total`` equispaced-parameter nodes on a boundary (graded on each segment of a piecewise one).

    Parameters
    ----------
    boundary : SmoothBoundary or PiecewiseBoundary
        The curve.
    total : int
        ``N``, even. A piecewise curve shares the nodes among its segments in proportion to their lengths
        (at least 4 each); on a segment of parameter width ``W`` the node ``s`` maps to
        ``u = w(2 pi s / W) / 2 pi`` with Kress's grading ``w`` of order ``grading``.
    """
    parameter = _TWO_PI * np.arange(total) / total
    if isinstance(boundary, SmoothBoundary):
        z, dz, d2z = boundary.evaluate(parameter)
        return Nodes(z, dz, d2z, parameter, total, np.ones(total, dtype=bool))
    counts = _segment_node_counts(boundary.lengths, total)
    starts = np.concatenate([[0], np.cumsum(counts)])
    z, dz, d2z = (np.zeros(total, dtype=complex) for _ in range(3))
    active = np.zeros(total, dtype=bool)
    for segment, first, last in zip(boundary.segments, starts[:-1], starts[1:], strict=True):
        width = _TWO_PI * (last - first) / total  # parameter length of the segment
        sigma = _TWO_PI * np.arange(last - first) / (last - first)
        w, dw, d2w = _grading(sigma, grading)
        u = w / _TWO_PI
        zs, dzs, d2zs = segment(u)
        active[first:last] = np.minimum(u, 1.0 - u) > _CORNER_EXCLUSION
        z[first:last] = zs
        dz[first:last] = dzs * dw / width
        d2z[first:last] = d2zs * (dw / width) ** 2 + dzs * d2w * _TWO_PI / width**2
    return Nodes(z, dz, d2z, parameter, total, active)


def _operators(nodes: Nodes, active: np.ndarray):
    """The Nyström matrices ``1/2 I - K`` and ``S`` on the active nodes."""
    z, dz, d2z = nodes.z[active], nodes.dz[active], nodes.d2z[active]
    t = nodes.parameter[active]
    h = _TWO_PI / nodes.total
    speed = np.abs(dz)
    diff = z[:, None] - z[None, :]
    distance2 = np.abs(diff) ** 2
    np.fill_diagonal(distance2, 1.0)
    normal = -1j * dz  # outward normal times speed, for a counterclockwise curve
    double = (diff.real * normal.real[None, :] + diff.imag * normal.imag[None, :]) / (_TWO_PI * distance2)
    np.fill_diagonal(double, -np.imag(np.conj(dz) * d2z) / (2.0 * _TWO_PI * speed**2))
    index = np.flatnonzero(active)
    offsets = (index[:, None] - index[None, :]) % nodes.total
    log_sine = np.log(4.0 * np.sin(0.5 * (t[:, None] - t[None, :])) ** 2 + np.eye(t.size))
    l1 = -speed[None, :] / (2.0 * _TWO_PI)
    l2 = -speed[None, :] * 0.5 * np.log(distance2) / _TWO_PI - l1 * log_sine
    np.fill_diagonal(l2, -speed * np.log(speed) / _TWO_PI)
    single = kress_log_weights(nodes.total)[offsets] * l1 + h * l2
    return 0.5 * np.eye(t.size) - h * double, single


def solve_added_inertia(nodes: Nodes, density: float = 1.0, reference: complex = 0.0) -> np.ndarray:
    """The 3x3 added inertia about ``reference`` (body coordinates, body axes) from one discretisation.

    Solves the Nyström system for the three Neumann data at once (one LU) and evaluates

    .. math:: m_{jk} = -\\rho \\sum_i w_i\\, \\phi_j(t_i)\\, g_k(t_i), \\qquad w_i = \\frac{2\\pi}{N}|z'(t_i)|,

    symmetrised (the asymmetry is at the level of the discretisation error).
    """
    active = nodes.active
    double_layer, single_layer = _operators(nodes, active)
    z, dz = nodes.z[active] - reference, nodes.dz[active]
    normal = -1j * dz / np.abs(dz)
    data = np.column_stack([z.real * normal.imag - z.imag * normal.real, normal.real, normal.imag])
    potentials = lu_solve(lu_factor(double_layer), -single_layer @ data)
    weights = (_TWO_PI / nodes.total) * np.abs(dz)
    matrix = -density * potentials.T @ (weights[:, None] * data)
    return 0.5 * (matrix + matrix.T)


@dataclass(frozen=True)
class BoundaryIntegralResult:
    """The tensor about the body origin, the number of nodes used and the estimated relative error."""

    matrix: np.ndarray
    nodes: int
    error_estimate: float
    converged: bool


def _reference_point(boundary) -> complex:
    nodes = discretize(boundary, 256)
    weights = np.abs(nodes.dz)
    return complex(np.sum(nodes.z * weights) / np.sum(weights))


def boundary_integral_added_inertia(boundary, density: float = 1.0, *, nodes: int | None = None,
                                    rtol: float | None = None, max_nodes: int = 2048,
                                    grading: int = 8) -> BoundaryIntegralResult:
    """Added inertia of a closed curve about the body origin, in body axes, refined to ``rtol``.

    Parameters
    ----------
    boundary : SmoothBoundary or PiecewiseBoundary
        From a planar shape's ``boundary()``.
    density : float
        Fluid density per unit area.
    nodes : int, optional
        Use exactly this many (even) nodes; the error estimate then compares with ``nodes // 2``.
    rtol : float, optional
        Target relative change (in the largest entry) between successive doublings of the node count:
        By default ``1e-12`` for analytic curves, ``1e-7`` for finitely smooth ones (the splines of
        ``Points``) and ``1e-6`` for piecewise curves (corners, curvature jumps). The estimate is the
        coarser solve's error; the returned finer solve is better (spectrally so for smooth curves; by
        about ``2^-8`` for the square, ``10^-1`` for a NACA foil at 2048 nodes).
    max_nodes : int
        Stop doubling here (a :class:`RuntimeWarning` says so if ``rtol`` is not met).
    grading : int
        Order ``p`` of Kress's grading at corners.

    The tensor is computed about the arc-length centroid of the curve (well conditioned) and moved to the
    origin with :func:`hydrosleigh.inertia.transport.transport_planar`.
    """
    if not isinstance(boundary, SmoothBoundary | PiecewiseBoundary):
        raise HydrosleighError(f"boundary must be a SmoothBoundary or PiecewiseBoundary, got "
                               f"{type(boundary).__name__}")
    smooth = isinstance(boundary, SmoothBoundary)
    rtol = _default_rtol(boundary) if rtol is None else rtol
    reference = _reference_point(boundary)

    def solve(total):
        return solve_added_inertia(discretize(boundary, total, grading), density, reference)

    if nodes is not None:
        if nodes < 16 or nodes % 2:
            raise HydrosleighError(f"nodes must be an even number >= 16, got {nodes}")
        coarse, fine, total = solve(nodes // 2), solve(nodes), nodes
    else:
        total = 32 if smooth else 64
        coarse, fine = solve(total // 2), solve(total)
        while _relative_change(coarse, fine) > rtol and 2 * total <= max_nodes:
            total *= 2
            coarse, fine = fine, solve(total)
    error = _relative_change(coarse, fine)
    converged = error <= rtol
    if nodes is None and not converged:
        warnings.warn(f"boundary-integral added inertia reached max_nodes={max_nodes} with an estimated "
                      f"relative error {error:.2g} > rtol={rtol:.2g}", RuntimeWarning, stacklevel=2)
    matrix = transport_planar(fine, (reference.real, reference.imag))
    return BoundaryIntegralResult(0.5 * (matrix + matrix.T), total, error, converged)


def _default_rtol(boundary) -> float:
    if isinstance(boundary, PiecewiseBoundary):
        return 1e-6
    return 1e-12 if boundary.smoothness == "analytic" else 1e-7


def _relative_change(coarse: np.ndarray, fine: np.ndarray) -> float:
    return float(np.max(np.abs(fine - coarse)) / np.max(np.abs(fine)))
