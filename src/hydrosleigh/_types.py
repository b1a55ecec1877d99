"""Result types shared by every layer: planar and spatial trajectories, single and in batches.

A trajectory holds samples of a motion at the times ``t``. The planar and the spatial kinds have the
names that make sense for them and no others: a planar trajectory has ``omega, v1, v2, phi, x, y``; a
spatial one has ``omega`` and ``V`` of shape ``(N, 3)``, ``rotation`` and ``position``. Nothing returns a
component under a name that belongs to the other kind. A batch of ``B`` motions on one time grid
(:class:`TrajectoryBatch`) has the same field names with the system index first: ``omega`` is ``(B, N)``
in the plane and ``(B, N, 3)`` in space, ``t`` stays ``(N,)``; ``batch[i]`` is the ``i``-th trajectory.
"""

from __future__ import annotations

from dataclasses import dataclass, fields

import numpy as np

__all__ = ["Trajectory", "PlanarTrajectory", "SpatialTrajectory", "make_trajectory", "TrajectoryBatch",
           "PlanarTrajectoryBatch", "SpatialTrajectoryBatch", "make_trajectory_batch"]


@dataclass(frozen=True, eq=False)
class _Samples:
    """The fields common to every result (see :class:`Trajectory`)."""

    t: np.ndarray
    xi: np.ndarray
    mu: np.ndarray
    multipliers: np.ndarray
    orientation: np.ndarray
    position: np.ndarray
    energy: np.ndarray
    constraint_residual: np.ndarray
    method: str

    @classmethod
    def _of_fields(cls, **fields_):
        """The result holding ``fields_``, which must name every field: what the generated ``__init__`` makes
        (it converts and checks nothing either), without its ``object.__setattr__`` per field (internal)."""
        result = object.__new__(cls)
        result.__dict__.update(fields_)
        return result

    @property
    def max_constraint_residual(self) -> float:
        return float(np.max(np.abs(self.constraint_residual))) if self.constraint_residual.size else 0.0


class _PlanarNames:
    """``xi = (omega, v1, v2)``, orientation the angle ``phi``, position ``(x, y)`` (any leading axes)."""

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


class _SpatialNames:
    """``xi = (omega, V)``, orientation the rotation matrices body -> space (any leading axes)."""

    @property
    def omega(self) -> np.ndarray:
        """Body angular velocity, shape ``(..., N, 3)``."""
        return self.xi[..., :3]

    @property
    def V(self) -> np.ndarray:
        """Body linear velocity of the frame's origin, shape ``(..., N, 3)``."""
        return self.xi[..., 3:]

    @property
    def rotation(self) -> np.ndarray:
        return self.orientation


@dataclass(frozen=True, eq=False)
class Trajectory(_Samples):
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

    @property
    def energy_drift(self) -> float:
        """Largest relative deviation of the energy from its value at the first sample."""
        reference = self.energy[0]
        scale = abs(reference) if reference != 0.0 else 1.0
        return float(np.max(np.abs(self.energy - reference)) / scale)


@dataclass(frozen=True, eq=False)
class PlanarTrajectory(_PlanarNames, Trajectory):
    """A motion on SE(2): ``xi = (omega, v1, v2)``, orientation the angle ``phi``, position ``(x, y)`` of P."""


@dataclass(frozen=True, eq=False)
class SpatialTrajectory(_SpatialNames, Trajectory):
    """A motion on SE(3): ``xi = (omega, V)``, orientation the rotation matrices body -> space."""


@dataclass(frozen=True, eq=False)
class TrajectoryBatch(_Samples):
    """``B`` motions sampled on one grid ``t`` ``(N,)``: the fields of :class:`Trajectory` with the system
    index first, and ``steps`` ``(B,)`` (integrator steps per system, or ``None``)."""

    steps: np.ndarray | None = None

    def __len__(self) -> int:
        return self.xi.shape[0]

    def __getitem__(self, i: int) -> Trajectory:
        return self.trajectory(i)

    def trajectory(self, i: int) -> Trajectory:
        """The ``i``-th motion as a single :class:`Trajectory`."""
        n = len(self)
        if isinstance(i, bool) or not isinstance(i, int | np.integer) or not -n <= i < n:
            raise IndexError(f"trajectory index must be an integer in [{-n}, {n}), got {i!r}")
        single = {f.name: getattr(self, f.name) for f in fields(_Samples)}
        single.update({name: single[name][i] for name in single if name not in ("t", "method")})
        return make_trajectory(**single)

    @property
    def energy_drift(self) -> np.ndarray:
        """Per system ``(B,)``: largest relative deviation of the energy from its first sample."""
        reference = self.energy[:, :1]
        scale = np.where(reference != 0.0, np.abs(reference), 1.0)
        return np.max(np.abs(self.energy - reference) / scale, axis=1)


@dataclass(frozen=True, eq=False)
class PlanarTrajectoryBatch(_PlanarNames, TrajectoryBatch):
    """Planar motions in a batch: ``omega, v1, v2, phi, x, y`` of shape ``(B, N)``."""


@dataclass(frozen=True, eq=False)
class SpatialTrajectoryBatch(_SpatialNames, TrajectoryBatch):
    """Spatial motions in a batch: ``omega, V`` ``(B, N, 3)``, ``rotation`` ``(B, N, 3, 3)``."""


def _width(fields_: dict) -> int:
    width = np.shape(fields_["xi"])[-1]
    if width not in (3, 6):
        raise ValueError(f"xi must have 3 (se(2)) or 6 (se(3)) components, got {width}")
    return width


def make_trajectory(**fields_) -> Trajectory:
    """A :class:`PlanarTrajectory` or :class:`SpatialTrajectory`, chosen by the width of ``xi``."""
    return (PlanarTrajectory if _width(fields_) == 3 else SpatialTrajectory)(**fields_)


def make_trajectory_batch(**fields_) -> TrajectoryBatch:
    """A :class:`PlanarTrajectoryBatch` or :class:`SpatialTrajectoryBatch`, chosen by the width of ``xi``."""
    return (PlanarTrajectoryBatch if _width(fields_) == 3 else SpatialTrajectoryBatch)(**fields_)
