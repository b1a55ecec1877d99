"""Added (fluid) inertia: closed forms and numerical potential-flow solvers."""

from .ellipse import ellipse_added_inertia, ellipse_added_inertia_principal

__all__ = ["ellipse_added_inertia", "ellipse_added_inertia_principal"]
