"""The state of a motion on SE(2) or SE(3) as one flat array: momentum, then configuration.

Both integrators (:mod:`hydrosleigh.simulate`, one system stepped by SciPy, and
:mod:`hydrosleigh.batch_eps`, many systems at once) pack and unpack their states here, with any number of
leading axes:

- se(2): ``(k, p1, p2, phi, x, y)``, 6 numbers;
- se(3): ``(k, p, R row by row, x)``, 18 numbers (the rotation body -> space in row-major order).

The configuration obeys the reconstruction equations ``g^-1 g' = hat(xi)``, eq. (1) of [1]_ (in the plane
eq. (8)):

.. math:: \\dot R = R\\,\\widehat\\omega, \\qquad \\dot{\\mathbf x} = R\\,\\mathbf V .

References
----------
.. [1] Yu. N. Fedorov and L. C. Garcia-Naranjo, "The hydrodynamic Chaplygin sleigh",
   J. Phys. A: Math. Theor. 43 (2010) 434013, arXiv:1004.4484.
"""

from __future__ import annotations

import numpy as np

from . import se2, se3
from .algebra import Algebra, get_algebra

__all__ = ["StateLayout"]

class StateLayout:
    """Packing of ``(mu, orientation, position)`` into flat states of one algebra (leading axes allowed)."""

    def __init__(self, algebra: str | Algebra):
        self.algebra = get_algebra(algebra)
        self.dim = self.algebra.dim
        self.planar = self.algebra.name == "se2"
        self.size = self.dim + (3 if self.planar else 12)

    def pack(self, mu, orientation, position) -> np.ndarray:
        """One state array ``(..., size)`` from momenta ``(..., dim)``, orientations (angles ``(...)`` or
        rotations ``(..., 3, 3)``) and positions ``(..., 2 | 3)``."""
        mu = np.asarray(mu, dtype=np.float64)
        lead = mu.shape[:-1]
        orientation = np.asarray(orientation, dtype=np.float64)
        if self.planar:
            orientation = np.broadcast_to(orientation, lead)[..., None]
        else:
            orientation = np.broadcast_to(orientation, lead + (3, 3)).reshape(lead + (9,))
        position = np.broadcast_to(np.asarray(position, dtype=np.float64), lead + (2 if self.planar else 3,))
        return np.concatenate([mu, orientation, position], axis=-1)

    def unpack(self, y: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``(mu, orientation, position)`` of states ``(..., size)``."""
        d = self.dim
        if self.planar:
            return y[..., :d], y[..., d], y[..., d + 1:d + 3]
        return y[..., :d], y[..., d:d + 9].reshape(y.shape[:-1] + (3, 3)), y[..., d + 9:d + 12]

    def configuration_rhs(self, y: np.ndarray, xi: np.ndarray) -> np.ndarray:
        """The configuration part of ``y'`` (shape ``(..., size - dim)``) for body velocities ``xi``."""
        d = self.dim
        if self.planar:
            return se2.reconstruction_rhs(y[..., d:d + 3], xi)
        rotation = y[..., d:d + 9].reshape(y.shape[:-1] + (3, 3))
        d_rotation, d_position = se3.reconstruction_rhs(rotation, xi)
        return np.concatenate([d_rotation.reshape(y.shape[:-1] + (9,)), d_position], axis=-1)

    def rhs(self, y: np.ndarray, d_mu: np.ndarray, xi: np.ndarray) -> np.ndarray:
        """``y' = (mu', g')`` from the momentum equations' ``d_mu`` and the velocities ``xi``."""
        return np.concatenate([d_mu, self.configuration_rhs(y, xi)], axis=-1)

    def with_momentum(self, y: np.ndarray, mu: np.ndarray) -> np.ndarray:
        """A copy of ``y`` with the momentum replaced by ``mu`` and the rotation put back onto SO(3)."""
        y = np.array(y, dtype=np.float64)
        y[..., :self.dim] = mu
        if not self.planar:
            d = self.dim
            rotation = y[..., d:d + 9].reshape(y.shape[:-1] + (3, 3))
            y[..., d:d + 9] = se3.nearest_rotation(rotation).reshape(y.shape[:-1] + (9,))
        return y
