"""Exceptions raised for bad input.

Every error a user can cause is a :class:`ValueError` subclass whose message names the field and what is
wrong with it, so the command line can print it on one line and exit with code 2.
"""

from __future__ import annotations

__all__ = ["HydrosleighError", "InertiaError", "ConstraintError", "ShapeError", "ScenarioError",
           "OptionalDependencyError"]


class HydrosleighError(ValueError):
    """Base class of the errors caused by bad input."""


class InertiaError(HydrosleighError):
    """An inertia tensor has the wrong shape, is not symmetric, or is not positive definite."""


class ConstraintError(HydrosleighError):
    """Constraint covectors are dependent or too many, or initial data violate them."""


class ShapeError(HydrosleighError):
    """A body shape is geometrically invalid (open, self-intersecting, degenerate)."""


class ScenarioError(HydrosleighError):
    """A scenario file is malformed, has unknown or missing keys, or values of the wrong type."""

    def __init__(self, message: str, *, source: str | None = None, field: str | None = None):
        self.source = source
        self.field = field
        where = ": ".join(part for part in (source, field) if part)
        super().__init__(f"{where}: {message}" if where else message)


class OptionalDependencyError(ImportError):
    """An optional extra (Capytaine, Dask, ...) is needed but not installed."""
