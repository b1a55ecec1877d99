"""Body shapes: planar outlines and closed surfaces, validated once at construction.

Every shape is a frozen dataclass in body coordinates (in the plane the blade frame: origin at the contact
point P, E1 along the blade; the body frame in space). Its added inertia is
:func:`hydrosleigh.inertia.added.added_inertia`; the uniform-lamina inertia of a planar shape is
:func:`lamina_inertia`.

Planar shapes
    :class:`Ellipse`, :class:`Circle`, :class:`Superellipse`, :class:`FourierCurve` (smooth: the
    boundary-integral solver converges spectrally, or algebraically as stated in each class), and
    :class:`Polygon`, :class:`Naca4` (corners or curvature jumps: solved on graded meshes), and
    :class:`Points` (a user's point list, taken as the closed periodic cubic spline through the points).
Spatial shapes
    :class:`Ellipsoid` (Lamb's closed form) and :class:`Mesh` (any closed triangle/quad surface, by
    Capytaine).

A planar shape exposes its boundary through ``boundary()``: either a :class:`SmoothBoundary` (one periodic
parametrisation ``z(t)``, ``0 <= t < 2 pi``) or a :class:`PiecewiseBoundary` (smooth segments
``z(u)``, ``0 <= u <= 1``, joined at corners), counterclockwise, points as complex numbers ``x + i y``.

Shapes are built from Python values only; reading them from files is :mod:`hydrosleigh.io`
(:func:`hydrosleigh.io.shape_from_mapping` for a scenario's ``[shape]`` table,
:func:`hydrosleigh.io.read_mesh` for STL and OBJ files).
"""

from ._kinds import PLANAR_SHAPES, SPATIAL_SHAPES
from .boundary import PiecewiseBoundary, SmoothBoundary
from .lamina import LaminaInertia, lamina_inertia
from .naca import Naca4
from .planar import Circle, Ellipse, FourierCurve, Points, Polygon, Superellipse
from .spatial import Ellipsoid, Mesh

__all__ = [
    "Ellipse",
    "Circle",
    "Superellipse",
    "FourierCurve",
    "Polygon",
    "Naca4",
    "Points",
    "Ellipsoid",
    "Mesh",
    "SmoothBoundary",
    "PiecewiseBoundary",
    "LaminaInertia",
    "lamina_inertia",
    "PLANAR_SHAPES",
    "SPATIAL_SHAPES",
]
