"""Polygons for the boundary-integral solver: collinear vertices merged, graded nodes at the true corners only.

A polygon from a CAD outline or an image contour has hundreds or thousands of vertices, most of them
collinear or nearly so. Grading the nodes at every vertex (as for a curve with a few corners) would need
several nodes per vertex; instead

* vertices where the outline does not turn (``|theta| <= COLLINEAR`` radians) are removed: the polygon is
  the same set of points;
* a vertex is a *true corner* when its turning angle ``|theta|`` is at least ``corner_angle`` (or when the
  polygon has at most ``FEW_VERTICES`` vertices left, in which case every vertex is one): the nodes are
  graded there by Kress's sigmoidal map, which resolves the corner singularity of the potential
  (``r^(pi/beta)`` in a fluid wedge of angle ``beta``);
* between true corners the outline is one *run*, parametrised by arc length, whose near-flat vertices
  are left ungraded. A node of the trapezoidal rule then carries the turning of its cell,
  ``kappa_j = (sum of theta over the cell) / (cell length)``, as its curvature on the diagonal of the
  double layer: the cell integral of the double-layer kernel is the angle the cell subtends,
  ``theta / 2`` from a point on it, which is what the smooth-curve diagonal ``-kappa |z'| h / 4 pi`` gives.

A near-flat vertex carries a weak singularity (``r^(1 - theta/pi)`` in the potential), and the cells
carry their vertices' turning exactly: the double layer is integrated exactly over each cell's straight
pieces (the density constant on the cell) and the Neumann data are the cell means, so the runs converge at
second order, and the solver extrapolates (Richardson). Measured on regular ``n``-gons against their exact
Schwarz-Christoffel added mass, at the default ``rtol = 1e-6``: graded (``n <= 45``, 8 degrees or more)
``1e-11`` to ``1e-9`` at 800 to 2048 nodes; ungraded ``1e-7`` to ``5e-7`` for ``n = 46 .. 200`` at 1024
to 2048 nodes (some ``n`` in that range raise ConvergenceError instead, as their estimate does not reach
``rtol`` by 2048 nodes), ``2e-7`` to ``7e-9`` for ``n = 300 .. 2000`` at 256 to 512 nodes.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .nystrom import CORNER_EXCLUSION, Nodes, graded_parameters, segment_node_counts

__all__ = ["PolygonOutline", "polygon_outline", "discretize_polygon", "COLLINEAR", "CORNER_ANGLE"]

_TWO_PI = 2.0 * np.pi
COLLINEAR = 1e-12  # turning angles (radians) at most this are straight: the vertex is removed
CORNER_ANGLE = np.deg2rad(8.0)  # default: turning angles at least this are graded as true corners
FEW_VERTICES = 16  # at most this many vertices (after merging): every vertex is a true corner
MINIMUM_RUN_NODES = 4


@dataclass(frozen=True)
class PolygonOutline:
    """A counterclockwise polygon with its collinear vertices removed, and where its true corners are.

    ``vertices`` complex; ``turning[k]`` the angle (radians, positive to the left) between the edge into
    vertex ``k`` and the edge out of it; ``corners`` the indices of the true corners (ascending).
    """

    vertices: np.ndarray
    turning: np.ndarray
    corners: np.ndarray

    @property
    def edges(self) -> np.ndarray:
        return np.roll(self.vertices, -1) - self.vertices

    @property
    def arc(self) -> np.ndarray:
        """Arc length at each vertex from vertex 0, with the perimeter appended."""
        return np.concatenate([[0.0], np.cumsum(np.abs(self.edges))])

    def scaled(self, origin: complex, scale: float) -> PolygonOutline:
        """The same outline in coordinates ``(z - origin) / scale`` (the angles do not change)."""
        return PolygonOutline((self.vertices - origin) / scale, self.turning, self.corners)

    def run_lengths(self) -> np.ndarray:
        """Arc lengths of the runs between consecutive true corners (the perimeter when there is none)."""
        arc = self.arc
        if self.corners.size == 0:
            return arc[-1:]
        starts = arc[self.corners]
        return np.diff(np.concatenate([starts, [starts[0] + arc[-1]]]))

    def minimum_nodes(self) -> int:
        """The smallest even node count that gives every run its minimum share."""
        return 2 * max(16, MINIMUM_RUN_NODES * self.corners.size // 2 + 1)


def _turning(vertices: np.ndarray) -> np.ndarray:
    edges = np.roll(vertices, -1) - vertices
    return np.angle(edges / np.roll(edges, 1))


def polygon_outline(vertices, corner_angle: float = CORNER_ANGLE) -> PolygonOutline:
    """Merge the collinear vertices of a counterclockwise simple polygon and find its true corners."""
    points = np.asarray(vertices, dtype=np.float64)
    z = points[:, 0] + 1j * points[:, 1] if points.ndim == 2 else points.astype(complex)
    while True:
        turning = _turning(z)
        keep = np.abs(turning) > COLLINEAR
        if keep.all():
            break
        z = z[keep]
    if z.size <= FEW_VERTICES:
        corners = np.arange(z.size)
    else:
        corners = np.flatnonzero(np.abs(turning) >= corner_angle * (1.0 - 1e-9))  # ties are corners
    return PolygonOutline(z, turning, corners)


def _point(outline: PolygonOutline, position: np.ndarray):
    """The point at arc length ``position`` (any real, taken modulo the perimeter) and its edge's direction."""
    arc = outline.arc
    wrapped = np.mod(position, arc[-1])
    edge = np.clip(np.searchsorted(arc, wrapped, side="right") - 1, 0, outline.vertices.size - 1)
    direction = outline.edges[edge] / np.abs(outline.edges[edge])
    return outline.vertices[edge] + direction * (wrapped - arc[edge]), direction


def _cell_bounds(position: np.ndarray, perimeter: float):
    """Arc-length ends of each node's cell: the midpoints to its neighbours (positions ascend by less than
    one lap, so the first node's cell starts and the last one's ends across the start of the arc length)."""
    before = np.roll(position, 1)
    after = np.roll(position, -1)
    before[0] -= perimeter
    after[-1] += perimeter
    return 0.5 * (before + position), 0.5 * (position + after)


def _kinked_cells(outline: PolygonOutline, position: np.ndarray, run: np.ndarray) -> tuple:
    """The straight pieces of the cells that contain near-flat vertices: ``(node, start, end, own, turn)``.

    Every cell of a run with such a vertex is included (one piece when it has no vertex): mixing these
    exact cell integrals with the trapezoidal rule along one run would leave the trapezoidal rule's
    first-order error next to each kink. ``own`` marks the pieces through the node itself (they
    add nothing to its own double-layer entry) and ``turn[j]`` is the turning at a vertex on which node
    ``j`` sits: the jump of the double-layer potential there is ``1 - alpha / 2 pi`` for the interior angle
    ``alpha = pi - turn``. True corners are cell ends, never inside a cell.
    """
    arc, perimeter = outline.arc, outline.arc[-1]
    flat = np.setdiff1d(np.arange(outline.vertices.size), outline.corners)
    lower, upper = _cell_bounds(position, perimeter)
    kinks = np.concatenate([arc[flat] - perimeter, arc[flat], arc[flat] + perimeter])
    turning = np.tile(outline.turning[flat], 3)
    first = np.searchsorted(kinks, lower, side="right")
    count = np.searchsorted(kinks, upper, side="right") - first
    node = np.repeat(np.arange(position.size), count + 1)
    piece = np.arange(node.size) - np.repeat(np.cumsum(count + 1) - (count + 1), count + 1)
    kinked_runs = np.unique(run[count > 0])
    inside = np.flatnonzero(np.isin(run[node], kinked_runs))
    node, piece = node[inside], piece[inside]
    last = kinks.size - 1
    begin = np.where(piece == 0, lower[node], kinks[np.clip(first[node] + piece - 1, 0, last)])
    finish = np.where(piece == count[node], upper[node], kinks[np.clip(first[node] + piece, 0, last)])
    slack = 1e-12 * perimeter
    own = (begin <= position[node] + slack) & (position[node] - slack <= finish)
    table = np.concatenate([[0.0], np.cumsum(turning)])
    turn = (table[np.searchsorted(kinks, position + slack, side="right")]
            - table[np.searchsorted(kinks, position - slack, side="left")])
    return node, _point(outline, begin)[0], _point(outline, finish)[0], own, turn


def discretize_polygon(outline: PolygonOutline, total: int, grading: int = 8) -> Nodes:
    """``total`` nodes on the outline: graded at the true corners, uniform in arc length along the runs."""
    arc = outline.arc
    parameter = _TWO_PI * np.arange(total) / total
    lengths = outline.run_lengths()
    periodic = outline.corners.size == 0
    if periodic:
        run = np.zeros(total, dtype=int)
        u, du = np.arange(total) / total, np.full(total, 1.0 / _TWO_PI)
        run_start = np.zeros(1)
    else:
        counts = segment_node_counts(lengths, total, MINIMUM_RUN_NODES)
        run, u, du, _ = graded_parameters(counts, total, grading)
        run_start = arc[outline.corners]
    position = run_start[run] + u * lengths[run]
    z, direction = _point(outline, position)
    cells = _kinked_cells(outline, position, run)
    dz = direction * lengths[run] * du
    active = np.ones(total, dtype=bool) if periodic else np.minimum(u, 1.0 - u) > CORNER_EXCLUSION
    return Nodes(z, dz, np.zeros(total, dtype=complex), parameter, total, active, cells)
