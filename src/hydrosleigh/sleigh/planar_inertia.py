"""The total inertia tensor of a planar sleigh in the paper's layout (section 3)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._validate import finite_float, symmetric_positive_definite
from ..errors import InertiaError


@dataclass(frozen=True)
class PlanarInertia:
    """Total (body + fluid) inertia about the contact point P in blade axes.

    .. math::
        \\mathbb I = \\begin{pmatrix} J & -L_2 & L_1 \\\\ -L_2 & M & Z \\\\ L_1 & Z & N \\end{pmatrix}

    in the (omega, v1, v2) order (section 3 of the reference paper). It must be symmetric positive
    definite. The classical sleigh has ``Z = 0``, ``M = N = m``, ``L1 = m a``, ``L2 = m b``.
    """

    J: float
    L1: float
    L2: float
    M: float
    N: float
    Z: float

    def __post_init__(self):
        for name in ("J", "L1", "L2", "M", "N", "Z"):
            object.__setattr__(self, name, finite_float(getattr(self, name), name))
        for name in ("J", "M", "N"):
            if getattr(self, name) <= 0.0:
                raise InertiaError(f"{name} must be positive for a positive-definite tensor, got {getattr(self, name)}")
        symmetric_positive_definite(self.matrix, "total inertia [[J, -L2, L1], [-L2, M, Z], [L1, Z, N]]", 3)

    @classmethod
    def from_matrix(cls, matrix) -> PlanarInertia:
        """Read ``J, L1, L2, M, N, Z`` off a symmetric positive-definite 3x3 matrix."""
        m = symmetric_positive_definite(matrix, "inertia matrix", 3)
        return cls(J=m[0, 0], L1=m[0, 2], L2=-m[0, 1], M=m[1, 1], N=m[2, 2], Z=m[1, 2])

    @property
    def matrix(self) -> np.ndarray:
        return np.array(
            [[self.J, -self.L2, self.L1], [-self.L2, self.M, self.Z], [self.L1, self.Z, self.N]],
            dtype=np.float64,
        )

    @property
    def D(self) -> float:
        """``D = M J - L2^2 = det(I) (I^-1)_33 > 0`` (after eq. E:Working_Hydro_Sleigh_Equations)."""
        return self.M * self.J - self.L2**2

    @property
    def E(self) -> float:
        """``E = J Z^2 + 2 L1 L2 Z + M L1^2 = (Z, -L1, 0) I (Z, -L1, 0)^T >= 0`` (eq. E:def_E).

        Zero exactly when ``L1 = Z = 0``.
        """
        return self.J * self.Z**2 + 2.0 * self.L1 * self.L2 * self.Z + self.M * self.L1**2

    def as_dict(self) -> dict[str, float]:
        return {name: getattr(self, name) for name in ("J", "L1", "L2", "M", "N", "Z")}
