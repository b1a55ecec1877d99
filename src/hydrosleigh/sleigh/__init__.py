"""The planar hydrodynamic Chaplygin sleigh (sections 3 and 4 of [1]_).

References
----------
.. [1] Yu. N. Fedorov and L. C. Garcia-Naranjo, "The hydrodynamic Chaplygin sleigh",
   J. Phys. A: Math. Theor. 43 (2010) 434013, arXiv:1004.4484.
"""

from .asymptotics import Asymptotics, center_distance, limit_radius
from .explicit import ExplicitSolution, explicit_solution, solution_constants
from .geometry import EllipticSleigh, RigidSleigh
from .planar import PlanarSleigh
from .planar_inertia import PlanarInertia
from .records import Regime, SolutionArrays

__all__ = [
    "Asymptotics",
    "EllipticSleigh",
    "ExplicitSolution",
    "PlanarInertia",
    "PlanarSleigh",
    "Regime",
    "RigidSleigh",
    "SolutionArrays",
    "center_distance",
    "explicit_solution",
    "limit_radius",
    "solution_constants",
]
