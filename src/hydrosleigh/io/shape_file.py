"""Added-inertia files: a ``[shape]`` table and optionally ``[fluid] density`` (the tables of
:data:`hydrosleigh.io.schema.ADDED_INERTIA_TABLES`); any other table or key is an error."""

from __future__ import annotations

import math
from pathlib import Path

from ..errors import HydrosleighError, ScenarioError
from .schema import ADDED_INERTIA_TABLES
from .shape_table import shape_from_mapping
from .toml_files import read_toml_file

__all__ = ["read_shape_file"]

_TABLES = tuple(table.name for table in ADDED_INERTIA_TABLES)


def read_shape_file(path: str, density: float | None = None):
    """``(shape, density)`` of an added-inertia file; ``density`` (if given) overrides ``[fluid] density``."""
    data = read_toml_file(path)
    for key in data:
        if key not in _TABLES:
            raise ScenarioError(f"unknown table or key (allowed: {', '.join(_TABLES)}); added-inertia takes a "
                                "shape file ([shape], optionally [fluid]), not a scenario of any kind",
                                source=path, field=key)
    if not isinstance(data.get("shape"), dict):
        raise ScenarioError("missing: a [shape] table is required", source=path, field="shape")
    density = _density(data, path, density)
    try:
        shape = shape_from_mapping(data["shape"], base_dir=Path(path).parent)
    except ScenarioError as exc:
        raise ScenarioError(str(exc), source=path) from exc
    return shape, density


def _density(data: dict, path: str, override: float | None) -> float:
    fluid = data.get("fluid", {})
    if not isinstance(fluid, dict):
        raise ScenarioError("must be a table", source=path, field="fluid")
    for key in fluid:
        if key != "density":
            raise ScenarioError("unknown key (allowed: density)", source=path, field=f"fluid.{key}")
    if override is not None:
        if not math.isfinite(override) or override < 0.0:
            raise HydrosleighError(f"--density must be a finite number >= 0, got {override}")
        return override
    density = fluid.get("density", 1.0)
    if isinstance(density, bool) or not isinstance(density, int | float) or not math.isfinite(density) \
            or density < 0.0:
        raise ScenarioError(f"must be a finite number >= 0, got {density!r}", source=path, field="fluid.density")
    return float(density)
