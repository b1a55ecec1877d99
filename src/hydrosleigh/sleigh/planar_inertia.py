"""The total inertia tensor of a planar sleigh in the layout of section 3 of [1]_.

References
----------
.. [1] Yu. N. Fedorov and L. C. Garcia-Naranjo, "The hydrodynamic Chaplygin sleigh",
   J. Phys. A: Math. Theor. 43 (2010) 434013, arXiv:1004.4484.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from .._validate import finite_float, subnormal, symmetric_positive_definite
from ..errors import InertiaError
from ..kernels import sleigh as ks

__all__ = ["Normalised", "PlanarInertia", "check_line_energy"]

_FIELDS = ("J", "L1", "L2", "M", "N", "Z")
Normalised = NamedTuple("Normalised", [("scale", float)] + [(name, float) for name in _FIELDS])
Normalised.__doc__ = "The tensor divided by ``scale`` (:func:`~hydrosleigh.kernels.sleigh.power_of_two_scale`)."


@dataclass(frozen=True)
class PlanarInertia:
    """Total (body + fluid) inertia about the contact point P in blade axes (section 3 of [1]_).

    .. math::
        \\mathbb I = \\begin{pmatrix} J & -L_2 & L_1 \\\\ -L_2 & M & Z \\\\ L_1 & Z & N \\end{pmatrix}

    in the (omega, v1, v2) order. It must be symmetric positive
    definite. The classical sleigh has ``Z = 0``, ``M = N = m``, ``L1 = m a``, ``L2 = m b``.
    """

    J: float
    L1: float
    L2: float
    M: float
    N: float
    Z: float

    def __post_init__(self):
        for name in _FIELDS:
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
        """``D = M J - L2^2`` (:func:`~hydrosleigh.kernels.sleigh.reduced_determinant`, after eq. (16) of [1]_)."""
        return float(ks.reduced_determinant(self.J, self.L2, self.M))

    @property
    def E(self) -> float:
        """``E = J Z^2 + 2 L1 L2 Z + M L1^2 >= 0`` (:func:`~hydrosleigh.kernels.sleigh.line_energy`, eq. (19)
        of [1]_); zero exactly when ``L1 = Z = 0``."""
        return float(ks.line_energy(self.J, self.L1, self.L2, self.M, self.Z))

    @functools.cached_property
    def normalised(self) -> Normalised:
        """The components divided by :func:`~hydrosleigh.kernels.sleigh.power_of_two_scale` of the largest diagonal
        entry: exact, and every closed form is homogeneous, so the motion computed from them is that of this
        tensor at any scale."""
        values = (self.J, self.L1, self.L2, self.M, self.N, self.Z)
        scale = float(ks.power_of_two_scale(max(self.J, self.M, self.N)))
        return Normalised(scale, *(v / scale for v in values))

    @functools.cached_property
    def normalised_constants(self) -> tuple:
        """``D, E, alpha, beta, c1, c2`` of :attr:`normalised` (:func:`~hydrosleigh.kernels.sleigh.solution_constants`,
        eq. (21) of [1]_; NaN constants where ``E = 0``), computed once: every explicit solution of this tensor
        starts from them.

        Raises
        ------
        InertiaError
            When ``E`` is subnormal (:func:`check_line_energy`)."""
        n = self.normalised
        with np.errstate(divide="ignore", invalid="ignore"):
            constants = ks.solution_constants(n.J, n.L1, n.L2, n.M, n.Z)
        check_line_energy(constants[1])
        return constants

    def as_dict(self) -> dict[str, float]:
        return {name: getattr(self, name) for name in _FIELDS}


def check_line_energy(E, name: str = "inertia") -> None:
    """Refuse a normalised ``E = J Z^2 + 2 L1 L2 Z + M L1^2`` (eq. (19) of the reference paper) that is
    subnormal: it has lost digits, and every constant of eq. (21) divides by it (``Z = 0, L1 = 1e-160``
    beside a unit diagonal gave ``c1`` 1e-5 wrong). ``E`` is that of the normalised tensor, a scalar or an
    array; ``E >= 0`` (a quadratic form of a positive-definite tensor), and ``E = 0`` (``L1 = Z = 0``) is the
    sleigh with an invariant measure.

    Raises
    ------
    InertiaError
        Naming ``name`` (with the index for arrays).
    """
    E = np.asarray(E, dtype=np.float64)
    if E.min() >= np.finfo(np.float64).tiny:  # one reduction clears the usual case (E >= 0 throughout)
        return
    bad = subnormal(E)
    if np.any(bad):
        i = int(np.argmax(np.ravel(bad)))
        where = f"{name}[{i}]" if np.ndim(bad) else name
        raise InertiaError(f"{where}: L1 and Z are too small beside the diagonal for the closed forms (E = J Z^2 "
                           f"+ 2 L1 L2 Z + M L1^2 of section 3 is {float(np.ravel(E)[i]):.3g}, below float64's "
                           "normal range, whatever the tensor's scale); set them to 0 for the sleigh with an "
                           "invariant measure")
