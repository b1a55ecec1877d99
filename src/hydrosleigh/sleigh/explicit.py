"""The explicit solution of the reduced sleigh equations (section 4 of [1]_).

.. math::
    \\omega(t) = A(\\alpha\\tanh T + \\sigma c_1 \\operatorname{sech} T), \\qquad
    v_1(t) = A(\\beta\\tanh T + \\sigma c_2 \\operatorname{sech} T), \\qquad T = A t + \\tau_0

(eq. (20) of [1]_) with the constants ``alpha, beta, c1, c2`` of eq. (21), ``A >= 0`` fixed by the energy
``H = D^2 A^2 / (2E)`` and ``sigma = +-1`` the branch. The paper writes the solution with the time origin at
the transition; here ``tau_0`` carries the initial data at ``t = 0``. The heading is eq. (22),
``phi = sigma c1 gd(T) + alpha log cosh T + const`` (``gd`` the Gudermannian). Every formula is a kernel of
:mod:`hydrosleigh.kernels.sleigh`, computed on the tensor divided by a power of two near its largest entry
(exact; the motion does not depend on the tensor's scale, only ``energy`` scales with it).

References
----------
.. [1] Yu. N. Fedorov and L. C. Garcia-Naranjo, "The hydrodynamic Chaplygin sleigh",
   J. Phys. A: Math. Theor. 43 (2010) 434013, arXiv:1004.4484.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import HydrosleighError
from ..kernels import sleigh as ks
from ..kernels.special import LOG2, sech
from .planar_inertia import PlanarInertia
from .records import Regime, SolutionArrays

__all__ = ["ALL_EQUILIBRIA", "EQUILIBRIUM", "REST", "TRANSITION", "ExplicitSolution", "explicit_solution",
           "solution_constants"]

TRANSITION, EQUILIBRIUM, ALL_EQUILIBRIA, REST = (Regime.TRANSITION, Regime.EQUILIBRIUM, Regime.ALL_EQUILIBRIA,
                                                 Regime.REST)
ON_LINE_TOLERANCE = ks.ON_LINE_TOLERANCE


def solution_constants(inertia: PlanarInertia) -> dict[str, float] | None:
    """``alpha, beta, c1, c2`` of eq. (21) of [1]_; ``None`` when ``E = 0`` (``L1 = Z = 0``)."""
    _D, E, *constants = inertia.normalised_constants
    if E == 0.0:
        return None
    return dict(zip(("alpha", "beta", "c1", "c2"), (float(c) for c in constants), strict=True))


@dataclass(frozen=True)
class ExplicitSolution:
    """The motion in the reduced plane (omega, v1) and the angle phi, from the data at ``t = 0``.

    Attributes
    ----------
    regime : Regime
        ``"transition"``, ``"equilibrium"`` (data on the line of equilibria), ``"all-equilibria"``
        (``L1 = Z = 0``) or ``"rest"`` (zero energy).
    A, sigma, tau0 : float
        Amplitude, branch and the value of ``T = A t + tau0`` at ``t = 0``; ``sigma`` and ``tau0`` are 0
        outside the transition regime.
    time_shift : float
        The time of the transition's centre, ``-tau0 / A`` (0 outside the transition).
    energy : float
    """

    inertia: PlanarInertia
    omega0: float
    v10: float
    phi0: float
    regime: Regime
    A: float
    sigma: int
    tau0: float
    energy: float
    alpha: float | None
    beta: float | None
    c1: float | None
    c2: float | None

    @property
    def time_shift(self) -> float:
        return -self.tau0 / self.A if self.regime == TRANSITION else 0.0

    def phase(self, t) -> np.ndarray:
        """``T = A t + tau0``."""
        return self.A * np.asarray(t, dtype=np.float64) + self.tau0

    def _velocities(self, t):
        T = self.phase(t)
        return ks.unit_velocities(self.alpha, self.beta, self.sigma * self.c1, self.sigma * self.c2, np.tanh(T),
                                  sech(T))

    def omega(self, t) -> np.ndarray:
        t = np.asarray(t, dtype=np.float64)
        if self.regime != TRANSITION:
            return np.full(t.shape, self.omega0)
        return self.A * self._velocities(t)[0]

    def v1(self, t) -> np.ndarray:
        t = np.asarray(t, dtype=np.float64)
        if self.regime != TRANSITION:
            return np.full(t.shape, self.v10)
        return self.A * self._velocities(t)[1]

    def phase_angle(self, T) -> np.ndarray:
        """``Phi(T) = sigma c1 gd(T) + alpha log cosh T`` (eq. (22) of [1]_ up to its constant)."""
        return ks.heading(np.asarray(T, dtype=np.float64), self.sigma * self.c1, self.alpha, -LOG2 * self.alpha)[0]

    def phi(self, t) -> np.ndarray:
        """The heading angle, eq. (22) of [1]_, finite and stable for every ``t``."""
        t = np.asarray(t, dtype=np.float64)
        if self.regime != TRANSITION:
            return self.phi0 + self.omega0 * t
        sigma_c1 = self.sigma * self.c1
        offset = ks.heading_offset(self.tau0, sigma_c1, self.alpha, self.phi0)
        return ks.heading(self.phase(t), sigma_c1, self.alpha, offset)[0]

    def constants(self, x0: float = 0.0, y0: float = 0.0) -> tuple:
        """The fields of :class:`~hydrosleigh.sleigh.records.SolutionArrays` of this transition as floats, in
        their order (with the normalised ``Z, L1, D``)."""
        n = self.inertia.normalised
        return (self.A, self.tau0, float(self.sigma), self.alpha, self.beta, self.c1, self.c2, float(n.Z),
                float(n.L1), float(self.inertia.normalised_constants[0]), self.phi0, float(x0), float(y0))

    def arrays(self, x0: float = 0.0, y0: float = 0.0) -> SolutionArrays:
        """This transition as a batch of one (:meth:`constants` as ``(1,)`` arrays)."""
        return SolutionArrays.from_rows(np.array(self.constants(x0, y0), dtype=np.float64)[:, None])


def explicit_solution(inertia: PlanarInertia, omega0: float, v10: float, phi0: float = 0.0) -> ExplicitSolution:
    """Find ``A``, ``sigma`` and ``tau0`` from ``(omega0, v10)``
    (:func:`~hydrosleigh.kernels.sleigh.explicit_constants`; eqs. (20), (21) of [1]_).

    Raises
    ------
    HydrosleighError
        When the energy of ``(omega0, v10)`` overflows float64.
    """
    n = inertia.normalised
    D, E, alpha, beta, c1, c2 = inertia.normalised_constants
    with np.errstate(divide="ignore", invalid="ignore"):
        H, A, sigma, tau0, code = ks.explicit_constants(n.J, n.L1, n.L2, n.M, n.Z, D, E, omega0, v10, n.scale)
    energy = float(H)
    if not (math.isfinite(energy) and math.isfinite(A)):
        raise HydrosleighError(f"omega0, v10: the energy of ({omega0:g}, {v10:g}) overflows float64")
    if E == 0.0:
        alpha = beta = c1 = c2 = None
    else:
        alpha, beta, c1, c2 = float(alpha), float(beta), float(c1), float(c2)
    solution = object.__new__(ExplicitSolution)  # the frozen __init__'s fields, set at once (no validation to skip)
    solution.__dict__.update(inertia=inertia, omega0=omega0, v10=v10, phi0=phi0, regime=Regime.from_code(code),
                             A=float(A), sigma=int(sigma), tau0=float(tau0), energy=energy, alpha=alpha, beta=beta,
                             c1=c1, c2=c2)
    return solution
