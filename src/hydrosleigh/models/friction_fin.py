"""The fin of the underwater sleigh realised by friction: the free Kirchhoff body in space with a viscous
force ``-chi (n . V) n`` along the fin normal ``n`` (no constraint).

As ``chi -> infinity`` its motion tends to that of the EPS system
:meth:`hydrosleigh.eps.EPSSystem.underwater_sleigh` (the constraint ``F . V = 0`` of section 2, case 2,
of [1]) at the rate ``1/chi`` on bounded time intervals (checked in ``tests/realisation/test_fin.py``);
the argument is the planar one of :mod:`hydrosleigh.kernels.realisation` with the normal velocity
``n . V`` as the fast variable, relaxing at the rate ``chi (nu^T I^-1 nu)`` with ``nu = (0, n)``.

References
----------
.. [1] Yu. N. Fedorov and L. C. Garcia-Naranjo, "The hydrodynamic Chaplygin sleigh",
   J. Phys. A: Math. Theor. 43 (2010) 434013, arXiv:1004.4484.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np

from .._types import SpatialTrajectory
from .._validate import finite_float, finite_vector, symmetric_positive_definite
from ..eps import EPSSystem
from ..errors import HydrosleighError
from ..forces import LinearDamping
from ._stiff import integrate_stiff
from .friction import nonnegative_times, validate_friction

__all__ = ["FrictionFin"]


@dataclass(frozen=True, eq=False)
class FrictionFin:
    """The underwater body of total inertia ``inertia`` (6x6) with friction ``chi`` along ``fin_normal``."""

    inertia: np.ndarray
    fin_normal: np.ndarray
    friction: float

    def __post_init__(self):
        object.__setattr__(self, "inertia", symmetric_positive_definite(self.inertia, "inertia", 6))
        normal = finite_vector(self.fin_normal, "fin_normal", 3)
        if not np.any(normal):
            raise HydrosleighError("fin_normal must be a non-zero vector")
        object.__setattr__(self, "fin_normal", normal / np.linalg.norm(normal))
        object.__setattr__(self, "friction", validate_friction(self.friction))

    @functools.cached_property
    def system(self) -> EPSSystem:
        """se(3), no constraint, ``LinearDamping`` with ``chi n n^T`` on the linear velocity."""
        damping = np.zeros((6, 6))
        damping[3:, 3:] = self.friction * np.outer(self.fin_normal, self.fin_normal)
        return EPSSystem("se3", self.inertia, forces=[LinearDamping(damping)])

    @functools.cached_property
    def ideal(self) -> EPSSystem:
        """The EPS system with the fin as a constraint, the limit ``chi -> infinity``."""
        return EPSSystem.underwater_sleigh(self.inertia, self.fin_normal)

    @property
    def relaxation_rate(self) -> float:
        """``chi nu^T I^-1 nu``: the rate at which ``n . V`` relaxes (``nu = (0, n)``)."""
        nu = np.concatenate([np.zeros(3), self.fin_normal])
        return self.friction * float(nu @ self.system.inertia_inverse @ nu)

    def trajectory(self, xi0, t, rotation0=None, position0=None, method="Radau", *, rtol=1e-10, atol=1e-12,
                   max_steps=200_000) -> SpatialTrajectory:
        """The motion at the times ``t >= 0`` from the body velocity ``xi0 = (omega, V)`` at ``t = 0``.

        Methods as for :meth:`hydrosleigh.FrictionSleigh.trajectory` (implicit ones with the analytic
        Jacobian). ``multipliers`` holds the fin force ``-chi n . V``, ``constraint_residual`` the slip
        ``n . V``.
        """
        t = nonnegative_times(t)
        xi0 = finite_vector(xi0, "xi0", 6)
        rotation0 = np.eye(3) if rotation0 is None else np.asarray(rotation0, dtype=np.float64)
        if rotation0.shape != (3, 3) or not np.allclose(rotation0.T @ rotation0, np.eye(3), atol=1e-10):
            raise HydrosleighError("rotation0 must be a 3x3 rotation matrix")
        position0 = np.zeros(3) if position0 is None else finite_vector(position0, "position0", 3)
        traj = integrate_stiff(self.system, xi0, t, orientation0=rotation0, position0=position0, method=method,
                               rtol=finite_float(rtol, "rtol", positive=True),
                               atol=finite_float(atol, "atol", positive=True), max_steps=max_steps)
        slip = traj.xi[:, 3:] @ self.fin_normal
        return SpatialTrajectory(t=traj.t, xi=traj.xi, mu=traj.mu, multipliers=-self.friction * slip[:, None],
                                 orientation=traj.orientation, position=traj.position, energy=traj.energy,
                                 constraint_residual=slip[:, None], method=method)
