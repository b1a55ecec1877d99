"""Typed values of a parsed TOML mapping, checked against :mod:`.schema`; errors name file and field."""

from __future__ import annotations

import math

import numpy as np

from .._validate import MAX_MAGNITUDE, TOO_LARGE
from ..errors import ScenarioError
from . import schema

__all__ = ["ValueReader", "type_name"]


class ValueReader:
    """Validation helpers that know the source file, so every error names file and field."""

    def __init__(self, source: str, base_dir=None):
        self.source = source
        self.base_dir = base_dir

    def error(self, field_name: str, message: str) -> ScenarioError:
        return ScenarioError(message, source=self.source, field=field_name)

    def lookup(self, table: dict, table_name: str, key: str, default=None):
        """``table[key]``, or ``default`` when absent; ``None`` as default means the key is required."""
        if key in table:
            return table[key]
        if default is None:
            raise self.error(f"{table_name}.{key}", "missing")
        return default

    def number(self, table: dict, table_name: str, key: str, default=None, *, positive=False,
               nonnegative=False) -> float:
        if key not in table:
            return self.lookup(table, table_name, key, default)
        return self.real(table[key], f"{table_name}.{key}", positive=positive, nonnegative=nonnegative)

    def real(self, value, name: str, *, positive=False, nonnegative=False) -> float:
        """A finite real number (not a boolean), or an error naming ``name``."""
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise self.error(name, f"must be a number, got {type_name(value)}")
        value = float(value)
        if not math.isfinite(value):
            raise self.error(name, f"must be finite, got {value}")
        if abs(value) > MAX_MAGNITUDE:
            raise self.error(name, f"{TOO_LARGE}, got {value:g}")
        if positive and value <= 0.0:
            raise self.error(name, f"must be positive, got {value}")
        if nonnegative and value < 0.0:
            raise self.error(name, f"must be non-negative, got {value}")
        return value

    def pair(self, table: dict, table_name: str, key: str, default=None) -> tuple[float, float]:
        if key not in table:
            return self.lookup(table, table_name, key, default)
        first, second = self.vector(table[key], f"{table_name}.{key}", 2)
        return float(first), float(second)


    def matrix(self, table: dict, table_name: str, key: str, size: int) -> np.ndarray:
        name = f"{table_name}.{key}"
        rows = self.lookup(table, table_name, key)
        if not isinstance(rows, list) or len(rows) != size or any(not isinstance(r, list) or len(r) != size
                                                                  for r in rows):
            raise self.error(name, f"must be a {size}x{size} array of arrays of numbers")
        return np.array([[self.real(v, f"{name}[{i}][{j}]") for j, v in enumerate(row)] for i, row in enumerate(rows)])

    def vector(self, value, name: str, size: int) -> np.ndarray:
        if not isinstance(value, list) or len(value) != size:
            raise self.error(name, f"must be an array of {size} numbers")
        return np.array([self.real(v, f"{name}[{i}]") for i, v in enumerate(value)])


    def values(self, table: dict, table_schema: schema.Table, kind: str = "") -> dict:
        """Every key of ``table_schema`` (for scenario kind ``kind``) read from ``table``: numbers checked
        as the schema says, defaults filled in; unknown keys are errors naming the field."""
        allowed = table_schema.keys_for(kind) if kind else table_schema.names
        for key in table:
            if key not in allowed:
                raise self.error(f"{table_schema.name}.{key}", f"unknown key (allowed: {', '.join(sorted(allowed))})")
        out = {}
        for name in allowed:
            key = table_schema.key(name)
            where = f"{table_schema.name}.{name}"
            if name not in table:
                if key.required:
                    raise self.error(where, "missing")
                out[name] = key.default
            elif key.type == schema.NUMBER:
                out[name] = self.real(table[name], where, positive=key.check == "positive",
                                      nonnegative=key.check == "nonnegative")
            elif key.type == schema.INTEGER:
                out[name] = self.integer(table[name], where)
            elif key.type == schema.BOOLEAN:
                if not isinstance(table[name], bool):
                    raise self.error(where, "must be true or false")
                out[name] = table[name]
            elif key.type == schema.STRING:
                if not isinstance(table[name], str):
                    raise self.error(where, f"must be a string, got {type_name(table[name])}")
                out[name] = table[name]
            elif key.type in (schema.PAIR, schema.TRIPLE):
                out[name] = tuple(self.vector(table[name], where, 2 if key.type == schema.PAIR else 3).tolist())
            else:
                out[name] = table[name]
        return out

    def integer(self, value, name: str) -> int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise self.error(name, f"must be an integer, got {type_name(value)}")
        return value


def type_name(value) -> str:
    return {str: "a string", list: "an array", dict: "a table", bool: "a boolean"}.get(
        type(value), type(value).__name__
    )
