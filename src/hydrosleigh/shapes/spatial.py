"""Closed surfaces in space: the ellipsoid and triangle/quad meshes."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ._checks import _array, _shape_error

__all__ = ["Ellipsoid", "Mesh"]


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
