"""The Nyström quadratures of the planar boundary-integral solver: nodes, weights and the two operators.

On a smooth curve ``z(t)``, ``t_j = j pi/n`` (``N = 2n`` nodes), the double-layer kernel is smooth (its
diagonal is ``-kappa |z'| / 4 pi``) and takes the trapezoidal rule; the single layer is split as
``L1(t,s) log(4 sin^2((t-s)/2)) + L2(t,s)`` and the logarithm takes Kress's weights

.. math::
    R_j(t) = -\\frac{2\\pi}{n}\\sum_{m=1}^{n-1}\\frac{\\cos m(t-t_j)}{m} - \\frac{\\pi}{n^2}\\cos n(t-t_j)

(R. Kress, *Linear Integral Equations*, 3rd ed., Springer, 2014, § 12.3). A curve with corners is
reparametrised on each smooth segment by Kress's sigmoidal grading of order ``p`` (R. Kress, "A Nyström
method for boundary integral equations in domains with corners", Numer. Math. 58 (1990) 145-161).

The assembly works on real coordinates in row blocks, so that no complex ``N x N`` temporary and at most a
few ``block x N`` real ones exist at any time; the logarithmic weights and ``log 4 sin^2`` depend on the
index difference only and are gathered from one length-``N`` table.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

__all__ = ["Nodes", "kress_log_weights", "grading_function", "segment_node_counts", "discretize",
           "operators", "CORNER_EXCLUSION"]

_TWO_PI = 2.0 * np.pi
CORNER_EXCLUSION = 1e-12  # nodes this close (in the segment parameter u) to a corner drop out
_BLOCK = 256  # rows assembled at a time


@dataclass(frozen=True)
class Nodes:
    """Quadrature nodes on the curve: positions, first and second derivatives in the parameter.

    ``d2z`` enters only through the curvature ``Im(conj(z') z'') / |z'|^3`` on the diagonal of the double
    layer; ``active`` is False at the corners and within ``CORNER_EXCLUSION`` (in ``u``) of them, where the
    graded weight is negligible. ``cells``, for a polyline with vertices inside the nodes' cells, lists the
    straight pieces of those cells, ``(node, start, end, own)``: their double-layer entries are the exact
    integrals of the kernel over the pieces (see :func:`operators`).
    """

    z: np.ndarray
    dz: np.ndarray
    d2z: np.ndarray
    parameter: np.ndarray
    total: int
    active: np.ndarray
    cells: tuple | None = None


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


@lru_cache(maxsize=32)
def _circulant_table(total: int) -> np.ndarray:
    """``-R[k] + h log(4 sin^2(k h / 2))`` for ``k = i - j != 0`` and ``-R[0]`` at ``k = 0``."""
    h = _TWO_PI / total
    k = np.arange(1, total)
    table = -kress_log_weights(total).copy()
    table[1:] += h * np.log(4.0 * np.sin(0.5 * h * k) ** 2)
    table.setflags(write=False)
    return table


def grading_function(sigma: np.ndarray, p: int):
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


def segment_node_counts(lengths, total: int, minimum: int = 4) -> np.ndarray:
    """Nodes per segment, proportional to length, at least ``minimum`` each, summing to ``total``.

    The caller guarantees ``total >= minimum * len(lengths)``.
    """
    lengths = np.asarray(lengths, dtype=np.float64)
    share = lengths / lengths.sum() * (total - minimum * lengths.size)
    counts = minimum + np.floor(share).astype(int)
    leftover = total - counts.sum()
    counts[np.argsort(share - np.floor(share))[::-1][:leftover]] += 1
    return counts


def graded_parameters(counts: np.ndarray, total: int, grading: int):
    """For each node: its segment, its graded segment parameter ``u`` and ``du/dt``, ``d2u/dt2``."""
    starts = np.concatenate([[0], np.cumsum(counts)])
    segment = np.repeat(np.arange(counts.size), counts)
    local = np.arange(total) - starts[segment]
    sigma = _TWO_PI * local / counts[segment]
    w, dw, d2w = grading_function(sigma, grading)
    width = _TWO_PI * counts[segment] / total
    return segment, w / _TWO_PI, dw / width, d2w * _TWO_PI / width**2


def discretize(boundary, total: int, grading: int = 8) -> Nodes:
    """The ``total`` equispaced-parameter nodes on a boundary (graded on each segment of a piecewise one).

    Parameters
    ----------
    boundary : SmoothBoundary or PiecewiseBoundary
        The curve (``hydrosleigh.shapes``).
    total : int
        ``N``, even. A piecewise curve shares the nodes among its segments in proportion to their lengths
        (at least 4 each); on a segment of parameter width ``W`` the node ``s`` maps to
        ``u = w(2 pi s / W) / 2 pi`` with Kress's grading ``w`` of order ``grading``.
    """
    parameter = _TWO_PI * np.arange(total) / total
    if not hasattr(boundary, "segments"):
        z, dz, d2z = boundary.evaluate(parameter)
        return Nodes(z, dz, d2z, parameter, total, np.ones(total, dtype=bool))
    counts = segment_node_counts(boundary.lengths, total)
    segment, u, du, d2u = graded_parameters(counts, total, grading)
    z, dz, d2z = (np.zeros(total, dtype=complex) for _ in range(3))
    for k, evaluate in enumerate(boundary.segments):
        mask = segment == k
        zs, dzs, d2zs = evaluate(u[mask])
        z[mask], dz[mask], d2z[mask] = zs, dzs * du[mask], d2zs * du[mask] ** 2 + dzs * d2u[mask]
    active = np.minimum(u, 1.0 - u) > CORNER_EXCLUSION
    return Nodes(z, dz, d2z, parameter, total, active)


def operators(nodes: Nodes, double_layer: bool = True) -> tuple[np.ndarray | None, np.ndarray]:
    """The Nyström matrices ``1/2 I - K`` and ``S`` on the active nodes (``None, S`` without the double layer).

    .. math::
        K_{ij} = h\\,\\frac{(x_i - x_j)\\cdot \\nu_j}{2\\pi|x_i - x_j|^2}, \\qquad
        S_{ij} = \\frac{|z'_j|}{4\\pi}\\Big(-R_{i-j} + h\\log\\frac{4\\sin^2((t_i-t_j)/2)}{|x_i-x_j|^2}\\Big),

    ``nu_j = -i z'_j`` (the outward normal times the speed), with the diagonals
    ``K_ii = -h Im(conj(z') z'') / (4 pi |z'|^2)`` and ``S_ii = |z'_i| (-R_0 - 2h log|z'_i|) / (4 pi)``.
    """
    active = nodes.active
    z, dz, d2z = nodes.z[active], nodes.dz[active], nodes.d2z[active]
    size, h = z.size, _TWO_PI / nodes.total
    x, y = np.ascontiguousarray(z.real), np.ascontiguousarray(z.imag)
    nx, ny = dz.imag * (h / _TWO_PI), -dz.real * (h / _TWO_PI)
    speed = np.abs(dz)
    weight = speed / (2.0 * _TWO_PI)
    table = _circulant_table(nodes.total)
    index = np.flatnonzero(active)
    double = np.empty((size, size) if double_layer else (min(size, _BLOCK), size))
    single = np.empty((size, size))
    for first in range(0, size, _BLOCK):
        rows = slice(first, min(first + _BLOCK, size))
        dx = np.subtract.outer(x[rows], x)
        dy = np.subtract.outer(y[rows], y)
        d2 = np.multiply(dx, dx, out=double[rows] if double_layer else double[:rows.stop - rows.start])
        d2 += dy * dy
        diagonal = (np.arange(rows.start, rows.stop) - rows.start, np.arange(rows.start, rows.stop))
        d2[diagonal] = 1.0
        block = single[rows]
        np.log(d2, out=block)
        block *= -h
        block += table[(index[rows, None] - index[None, :]) % nodes.total]
        block *= weight
        if not double_layer:
            continue
        dx *= nx
        dy *= ny
        dx += dy
        np.divide(dx, d2, out=double[rows])
    np.fill_diagonal(single, weight * (table[0] - 2.0 * h * np.log(speed)))
    if not double_layer:
        return None, single
    curvature = np.imag(np.conj(dz) * d2z) / speed**2
    np.fill_diagonal(double, -h * curvature / (2.0 * _TWO_PI))
    if nodes.cells is not None:
        _exact_cell_columns(double, x + 1j * y, nodes)
    double *= -1.0
    double[np.diag_indices(size)] += 0.5
    return double, single


def _exact_cell_columns(double: np.ndarray, z: np.ndarray, nodes: Nodes) -> None:
    """Replace the double-layer columns of kinked cells by the kernel integrated exactly over their pieces.

    Over a straight piece from ``a`` to ``b`` the double-layer kernel integrates to minus the angle the
    piece subtends at the target over ``2 pi``, ``-arg((b - x)/(a - x)) / 2 pi``, and to 0 from a target on
    the piece: the density is taken constant on the node's cell (second order) where the trapezoidal rule
    would see the kink of the polyline at a distance of one cell (first order).
    """
    node, start, end, own, turn = nodes.cells
    column = np.cumsum(nodes.active) - 1
    keep = nodes.active[node]
    node, start, end, own = column[node[keep]], start[keep], end[keep], own[keep]
    if node.size == 0:
        return
    groups = np.flatnonzero(np.concatenate([[True], node[1:] != node[:-1]]))
    columns = node[groups]
    x, y = z.real, z.imag
    for first in range(0, z.size, _BLOCK):
        rows = slice(first, min(first + _BLOCK, z.size))
        ax = start.real[None, :] - x[rows, None]
        ay = start.imag[None, :] - y[rows, None]
        bx = end.real[None, :] - x[rows, None]
        by = end.imag[None, :] - y[rows, None]
        angles = np.arctan2(ax * by - ay * bx, ax * bx + ay * by)
        mine = own & (node >= rows.start) & (node < rows.stop)
        angles[node[mine] - rows.start, np.flatnonzero(mine)] = 0.0
        double[rows, columns] = np.add.reduceat(angles, groups, axis=1) * (-1.0 / _TWO_PI)
    double[np.diag_indices(z.size)] -= turn[nodes.active] / _TWO_PI
