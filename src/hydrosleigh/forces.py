"""Body-frame forces for the generic EPS engine: gyroscopic, dissipative and external terms.

A force is a covector field ``f(t, xi)`` on the algebra (the body-frame torque and force in the
``(omega, V)`` order of the momentum). It enters the EPS equations of
:class:`~hydrosleigh.eps.EPSSystem` as an extra term beside ``ad*``,

.. math:: \\dot\\mu = \\operatorname{ad}^*_{\\xi}\\mu + f(t, \\xi) + \\sum_i \\lambda_i \\nu_i ,

and the multipliers are computed with it, so that the constraints stay exact. Its power is
``<f, xi>``: zero for a gyroscopic force (circulation), non-positive for a dissipative one (friction,
viscous losses); the energy balance ``dH/dt = <f, xi>`` holds along every constrained motion because the
reaction ``lambda . nu`` does no work.

Every force broadcasts over leading axes: ``xi`` of shape ``(..., n)`` and ``t`` a scalar or an array
broadcasting against ``xi[..., 0]``.
"""

from __future__ import annotations

import abc
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ._validate import real_array
from .errors import HydrosleighError

__all__ = ["Force", "GyroscopicForce", "LinearDamping", "ExternalForce", "as_force", "total_force", "total_power"]


class Force(abc.ABC):
    """A covector field ``f(t, xi)`` in the body frame (see the module docstring)."""

    #: True when the force can change the energy (anything but a gyroscopic force).
    does_work: bool = True

    @abc.abstractmethod
    def __call__(self, t, xi: np.ndarray) -> np.ndarray:
        """The force at time ``t`` and body velocity ``xi`` (same shape as ``xi``)."""

    def power(self, t, xi: np.ndarray) -> np.ndarray:
        """``<f(t, xi), xi>``, the rate of work done on the body."""
        xi = np.asarray(xi, dtype=np.float64)
        return np.einsum("...i,...i->...", self(t, xi), xi)


def _square_matrix(value, name: str) -> np.ndarray:
    matrix = real_array(value, name)
    if matrix.ndim != 2 or matrix.shape[0] != matrix.shape[1] or matrix.shape[0] not in (3, 6):
        raise HydrosleighError(f"{name} must be a 3x3 (se(2)) or 6x6 (se(3)) matrix, got shape {matrix.shape}")
    if not np.all(np.isfinite(matrix)):
        raise HydrosleighError(f"{name} must be finite")
    return matrix


@dataclass(frozen=True, eq=False)
class GyroscopicForce(Force):
    """``f = S xi`` with ``S`` antisymmetric: a force that does no work (``<S xi, xi> = 0``).

    The Kutta--Joukowski force of a circulation is of this kind (a linear map of the velocity of the
    profile's conformal centre, rotated by a right angle).
    """

    matrix: np.ndarray
    does_work = False

    def __post_init__(self):
        matrix = _square_matrix(self.matrix, "gyroscopic matrix")
        scale = max(float(np.max(np.abs(matrix))), np.finfo(np.float64).tiny)
        if np.max(np.abs(matrix + matrix.T)) > 1e-12 * scale:
            raise HydrosleighError("gyroscopic matrix must be antisymmetric (S^T = -S): such a force does no work")
        object.__setattr__(self, "matrix", 0.5 * (matrix - matrix.T))

    def __call__(self, t, xi):
        return np.asarray(xi, dtype=np.float64) @ self.matrix.T


@dataclass(frozen=True, eq=False)
class LinearDamping(Force):
    """``f = -C xi`` with ``C`` symmetric positive semidefinite: linear viscous losses.

    ``coefficients`` is either the matrix ``C`` or the vector of its diagonal (one loss coefficient per
    velocity component). The power ``-xi^T C xi`` is never positive.
    """

    coefficients: np.ndarray

    def __post_init__(self):
        value = real_array(self.coefficients, "damping coefficients") if not callable(self.coefficients) else None
        if value is None:
            raise HydrosleighError("damping coefficients must be numbers, not a callable")
        if value.ndim == 1:
            if not np.all(np.isfinite(value)) or np.any(value < 0.0):
                raise HydrosleighError(f"damping coefficients must be finite and non-negative, got {value.tolist()}")
            value = np.diag(value)
        matrix = _square_matrix(value, "damping matrix")
        if np.max(np.abs(matrix - matrix.T)) > 1e-12 * max(float(np.max(np.abs(matrix))), 1e-300):
            raise HydrosleighError("damping matrix must be symmetric")
        matrix = 0.5 * (matrix + matrix.T)
        if np.min(np.linalg.eigvalsh(matrix)) < -1e-12 * max(float(np.max(np.abs(matrix))), 1e-300):
            raise HydrosleighError("damping matrix must be positive semidefinite (losses never add energy)")
        object.__setattr__(self, "coefficients", matrix)

    def __call__(self, t, xi):
        return -(np.asarray(xi, dtype=np.float64) @ self.coefficients.T)


@dataclass(frozen=True, eq=False)
class ExternalForce(Force):
    """A prescribed body-frame force and torque: a constant covector, a callable ``f(t, xi)``, or samples.

    Parameters
    ----------
    value : (n,) array, callable, or None
        A constant covector, or a callable ``value(t, xi) -> (..., n)`` (it must broadcast like the
        forces of this module).
    times, samples : (K,) and (K, n) arrays, optional
        Instead of ``value``: samples of the force, linearly interpolated in time (constant beyond the
        ends).
    """

    value: object = None
    times: np.ndarray | None = None
    samples: np.ndarray | None = None

    def __post_init__(self):
        if (self.value is None) == (self.times is None):
            raise HydrosleighError("ExternalForce needs either value or (times, samples)")
        if self.times is not None:
            times = real_array(self.times, "ExternalForce times")
            samples = real_array(self.samples, "ExternalForce samples")
            if times.ndim != 1 or times.size < 2 or np.any(np.diff(times) <= 0.0) or not np.all(np.isfinite(times)):
                raise HydrosleighError("ExternalForce times must be strictly increasing and finite (2+ samples)")
            if samples.ndim != 2 or samples.shape[0] != times.size or not np.all(np.isfinite(samples)):
                raise HydrosleighError(f"ExternalForce samples must be finite with shape ({times.size}, n)")
            object.__setattr__(self, "times", times)
            object.__setattr__(self, "samples", samples)
        elif not callable(self.value):
            vector = real_array(self.value, "ExternalForce value")
            if vector.ndim != 1 or not np.all(np.isfinite(vector)):
                raise HydrosleighError("ExternalForce value must be a finite covector or a callable f(t, xi)")
            object.__setattr__(self, "value", vector)

    def __call__(self, t, xi):
        xi = np.asarray(xi, dtype=np.float64)
        if self.times is not None:
            t_arr = np.asarray(t, dtype=np.float64)
            columns = [np.interp(t_arr, self.times, self.samples[:, j]) for j in range(self.samples.shape[1])]
            return np.broadcast_to(np.stack(columns, axis=-1), xi.shape).copy()
        if callable(self.value):
            force = np.asarray(self.value(t, xi), dtype=np.float64)
            if force.shape != xi.shape:
                force = np.broadcast_to(force, xi.shape).copy()
            if not np.all(np.isfinite(force)):
                raise HydrosleighError(f"external force is not finite at t = {np.asarray(t).ravel()[:1]}")
            return force
        return np.broadcast_to(self.value, xi.shape).copy()


def total_force(forces, t, xi: np.ndarray) -> np.ndarray:
    """The sum of ``forces`` at ``(t, xi)``; zeros when there are none."""
    xi = np.asarray(xi, dtype=np.float64)
    total = np.zeros_like(xi)
    for force in forces:
        total = total + force(t, xi)
    return total


def total_power(forces, t, xi: np.ndarray) -> np.ndarray:
    """``<sum of forces, xi>``."""
    xi = np.asarray(xi, dtype=np.float64)
    return np.einsum("...i,...i->...", total_force(forces, t, xi), xi)


def as_force(value: Force | Callable, name: str = "force") -> Force:
    """Accept a :class:`Force` or a callable ``f(t, xi)`` (wrapped as an :class:`ExternalForce`)."""
    if isinstance(value, Force):
        return value
    if callable(value):
        return ExternalForce(value)
    raise HydrosleighError(f"{name} must be a hydrosleigh.forces.Force or a callable f(t, xi)")
