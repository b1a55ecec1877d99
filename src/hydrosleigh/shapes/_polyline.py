"""Closed polylines: signed area, crossing edges, and the check that an outline is simple."""

from __future__ import annotations

import numpy as np

from ._checks import _shape_error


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

