"""Result types shared by every layer: planar and spatial trajectories.

A trajectory holds samples of a motion at the times ``t``. The planar and the spatial kinds have the
names that make sense for them and no others: a planar trajectory has ``omega, v1, v2, phi, x, y``; a
spatial one has ``omega`` and ``V`` of shape ``(N, 3)``, ``rotation`` and ``position``. Nothing returns a
component under a name that belongs to the other kind. Batch results add a leading axis to the same field
names.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["Trajectory", "PlanarTrajectory", "SpatialTrajectory", "make_trajectory"]


@dataclass(frozen=True, eq=False)
class Trajectory:
    """Samples of a motion at the times ``t`` (the fields common to both kinds).

    Attributes
    ----------
    t : (N,) array
    xi, mu : (N, dim) arrays
        Body velocities and momenta.
    multipliers : (N, n_constraints) array
        The Lagrange multipliers (the constraint reaction).
    orientation : (N,) array of angles ``phi`` (se(2)) or (N, 3, 3) rotation matrices body -> space (se(3)).
    position : (N, 2) or (N, 3) array
        Spatial coordinates of the body frame's origin.
    energy : (N,) array
    constraint_residual : (N, n_constraints) array of ``<nu_i, xi>``.
    method : str
        How the samples were computed ("exact" or the integrator's name).
    """

    t: np.ndarray
    xi: np.ndarray
    mu: np.ndarray
    multipliers: np.ndarray
    orientation: np.ndarray
    position: np.ndarray
    energy: np.ndarray
    constraint_residual: np.ndarray
    method: str

    @property
    def energy_drift(self) -> float:
        """Largest relative deviation of the energy from its value at the first sample."""
        reference = self.energy[0]
        scale = abs(reference) if reference != 0.0 else 1.0
        return float(np.max(np.abs(self.energy - reference)) / scale)

    @property
    def max_constraint_residual(self) -> float:
        return float(np.max(np.abs(self.constraint_residual))) if self.constraint_residual.size else 0.0


@dataclass(frozen=True, eq=False)
class PlanarTrajectory(Trajectory):
    """A motion on SE(2): ``xi = (omega, v1, v2)``, orientation the angle ``phi``, position ``(x, y)`` of P."""

    @property
    def omega(self) -> np.ndarray:
        return self.xi[..., 0]

    @property
    def v1(self) -> np.ndarray:
        return self.xi[..., 1]

    @property
    def v2(self) -> np.ndarray:
        return self.xi[..., 2]

    @property
    def phi(self) -> np.ndarray:
        return self.orientation

    @property
    def x(self) -> np.ndarray:
        return self.position[..., 0]

    @property
    def y(self) -> np.ndarray:
        return self.position[..., 1]


@dataclass(frozen=True, eq=False)
class SpatialTrajectory(Trajectory):
    """A motion on SE(3): ``xi = (omega, V)``, orientation the rotation matrices body -> space."""

    @property
    def omega(self) -> np.ndarray:
        """Body angular velocity, shape ``(N, 3)``."""
        return self.xi[..., :3]

    @property
    def V(self) -> np.ndarray:
        """Body linear velocity of the frame's origin, shape ``(N, 3)``."""
        return self.xi[..., 3:]

    @property
    def rotation(self) -> np.ndarray:
        return self.orientation


def make_trajectory(**fields) -> Trajectory:
    """A :class:`PlanarTrajectory` or :class:`SpatialTrajectory`, chosen by the width of ``xi``."""
    width = np.shape(fields["xi"])[-1]
    if width == 3:
        return PlanarTrajectory(**fields)
    if width == 6:
        return SpatialTrajectory(**fields)
    raise ValueError(f"xi must have 3 (se(2)) or 6 (se(3)) components, got {width}")
