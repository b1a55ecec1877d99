"""Helpers shared by the subcommands: loading scenarios and formatting numbers."""

from __future__ import annotations

import json
import math

import numpy as np

from .._format import fmt  # noqa: F401 - the subcommands format numbers through _common


def jsonable(value):
    """Convert NumPy scalars/arrays and tuples for ``json.dumps``; non-finite floats become ``None``."""
    if isinstance(value, dict):
        return {str(k): jsonable(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [jsonable(v) for v in value]
    if isinstance(value, np.ndarray):
        return jsonable(value.tolist())
    if isinstance(value, np.bool_ | bool):
        return bool(value)
    if isinstance(value, np.integer):
        return int(value)
    if isinstance(value, float | np.floating):
        value = float(value)
        return value if math.isfinite(value) else None
    return value


def dumps(data) -> str:
    return json.dumps(jsonable(data), indent=2, sort_keys=False) + "\n"
