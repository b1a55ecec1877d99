"""STL (ASCII or binary) and Wavefront OBJ files -> :class:`hydrosleigh.shapes.Mesh`."""

from __future__ import annotations

import os
import struct

import numpy as np

from ..errors import ShapeError
from ..shapes import Mesh

__all__ = ["read_mesh"]


def _error(message: str) -> ShapeError:
    error = ShapeError(f"path {message}")
    error.parameter = "path"
    return error


def read_mesh(path) -> Mesh:
    """Read an STL (ASCII or binary) or Wavefront OBJ file; coincident STL vertices are merged.

    The format is chosen by the suffix (``.stl`` or ``.obj``); the result is validated as any
    :class:`~hydrosleigh.shapes.Mesh` (closed, consistently oriented).
    """
    path = os.fspath(path)
    suffix = os.path.splitext(path)[1].lower()
    if suffix not in (".stl", ".obj"):
        raise _error(f"{path}: unknown mesh format {suffix!r} (use .stl or .obj)")
    with open(path, "rb") as handle:
        data = handle.read()
    vertices, faces = (_read_stl if suffix == ".stl" else _read_obj)(data, path)
    return Mesh(vertices, faces)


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
        raise _error(f"{path}: not a valid STL file (no complete facets found)")
    try:
        array = np.array(corners, dtype=np.float64).reshape(-1, 3, 3)
    except ValueError as exc:
        raise _error(f"{path}: not a valid STL file (bad vertex line)") from exc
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
            raise _error(f"{path}:{number}: cannot read {line.strip()!r}") from exc
    if not vertices or not faces:
        raise _error(f"{path}: no vertices or faces found")
    return vertices, faces

