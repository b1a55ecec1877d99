"""hydrosleigh: rigid bodies in an ideal fluid under nonholonomic constraints.

The hydrodynamic Chaplygin sleigh of Fedorov and Garcia-Naranjo, the Euler--Poincare--Suslov equations on
se(2)* and se(3)*, and added-inertia tensors of arbitrary shapes.
"""

from . import shapes
from ._types import PlanarTrajectory, SpatialTrajectory, Trajectory
from .eps import EPSSystem
from .errors import (
    ConstraintError,
    HydrosleighError,
    InertiaError,
    OptionalDependencyError,
    ScenarioError,
    ShapeError,
)
from .inertia.added import added_inertia
from .models.friction import FrictionSleigh
from .sleigh import EllipticSleigh, PlanarInertia, PlanarSleigh, RigidSleigh

__version__ = "0.1.0"

__all__ = [
    "added_inertia",
    "shapes",
    "EPSSystem",
    "EllipticSleigh",
    "RigidSleigh",
    "PlanarInertia",
    "PlanarSleigh",
    "FrictionSleigh",
    "Trajectory",
    "PlanarTrajectory",
    "SpatialTrajectory",
    "HydrosleighError",
    "InertiaError",
    "ConstraintError",
    "ShapeError",
    "ScenarioError",
    "OptionalDependencyError",
]
