"""Added (fluid) inertia: closed forms and numerical potential-flow solvers."""

from .api import AddedInertia, added_inertia
from .ellipse import ellipse_added_inertia, ellipse_added_inertia_principal
from .ellipsoid import ellipsoid_added_inertia, ellipsoid_coefficients

__all__ = [
    "AddedInertia",
    "added_inertia",
    "ellipse_added_inertia",
    "ellipse_added_inertia_principal",
    "ellipsoid_added_inertia",
    "ellipsoid_coefficients",
]
