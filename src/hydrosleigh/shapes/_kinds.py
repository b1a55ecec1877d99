"""The shape classes grouped by dimension (for ``isinstance`` checks)."""

from __future__ import annotations

from .naca import Naca4
from .planar import Circle, Ellipse, FourierCurve, Points, Polygon, Superellipse
from .spatial import Ellipsoid, Mesh

__all__ = ["PLANAR_SHAPES", "SPATIAL_SHAPES"]

PLANAR_SHAPES = (Ellipse, Circle, Superellipse, FourierCurve, Polygon, Naca4, Points)
SPATIAL_SHAPES = (Ellipsoid, Mesh)
