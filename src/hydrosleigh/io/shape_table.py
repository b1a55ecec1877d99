"""A scenario's ``[shape]`` table -> a shape object of :mod:`hydrosleigh.shapes`."""

from __future__ import annotations

import math
import os
from collections.abc import Mapping

from .._validate import as_sequence
from ..errors import HydrosleighError, ScenarioError
from ..shapes import Circle, Ellipse, Ellipsoid, FourierCurve, Mesh, Naca4, Points, Polygon, Superellipse
from .mesh_files import read_mesh
from .schema import MATRIX3, NUMBER, NUMBERS, PAIR, PAIRS, SHAPE_KINDS, STRING, TRIPLE, TRIPLES

__all__ = ["shape_from_mapping"]

_CLASSES = {cls.__name__: cls for cls in (Circle, Ellipse, Ellipsoid, FourierCurve, Mesh, Naca4, Points,
                                          Polygon, Superellipse)}


def _is_number(value) -> bool:
    return isinstance(value, int | float) and not isinstance(value, bool) and math.isfinite(value)


def _has_type(value, expected: str) -> bool:
    if expected == NUMBER:
        return _is_number(value)
    if expected == STRING:
        return isinstance(value, str)
    if not as_sequence(value):
        return False
    if expected in (PAIR, TRIPLE):
        return len(value) == (2 if expected == PAIR else 3) and all(map(_is_number, value))
    if expected == NUMBERS:
        return all(map(_is_number, value))
    width = {PAIRS: 2, TRIPLES: 3, MATRIX3: 3}.get(expected)
    if width is None:  # faces
        return all(as_sequence(row) and all(isinstance(i, int) and not isinstance(i, bool) for i in row)
                   for row in value)
    rows_ok = all(as_sequence(row) and len(row) == width and all(map(_is_number, row)) for row in value)
    return rows_ok and (expected != MATRIX3 or len(value) == 3)


def _check_table(table: Mapping, kind: str) -> dict:
    schema = SHAPE_KINDS[kind]
    keys, required = {key.name: key.type for key in schema.keys}, schema.required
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
        return read_mesh(path)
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
        raise ScenarioError(f"missing (one of {', '.join(SHAPE_KINDS)})", field="shape.kind")
    if not isinstance(kind, str) or kind not in SHAPE_KINDS:
        raise ScenarioError(f"unknown shape kind {kind!r} (one of {', '.join(SHAPE_KINDS)})", field="shape.kind")
    arguments = _check_table(table, kind)
    if kind == "ellipse" and "blade_angle" in arguments:
        if "orientation" in arguments:
            raise ScenarioError("give blade_angle or orientation, not both", field="shape.blade_angle")
        arguments["orientation"] = -float(arguments.pop("blade_angle"))
    try:
        if kind == "mesh":
            return _mesh_arguments(arguments, base_dir)
        return _CLASSES[SHAPE_KINDS[kind].class_name](**arguments)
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

