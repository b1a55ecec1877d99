"""The explicit solution of the reduced sleigh equations (section 4 of the reference paper).

.. math::
    \\omega(t) = A(\\alpha\\tanh T + \\sigma c_1 \\operatorname{sech} T), \\qquad
    v_1(t) = A(\\beta\\tanh T + \\sigma c_2 \\operatorname{sech} T), \\qquad T = A t + \\tau_0

(eq. sol) with the constants of eq. (pars)

.. math::
    \\alpha = -\\frac{DZ}{E},\\; \\beta = \\frac{DL_1}{E},\\;
    c_1 = \\sqrt D\\,\\frac{ZL_2 + ML_1}{E},\\; c_2 = \\sqrt D\\,\\frac{L_1L_2 + ZJ}{E},

``A >= 0`` fixed by the energy ``H = D^2 A^2 / (2E)`` and ``sigma = +-1`` the branch. The paper writes the
solution with the time origin at the transition; here ``tau_0`` carries the initial data at ``t = 0``,
found without cancellation from

.. math::
    \\sigma\\operatorname{sech}\\tau_0 = \\frac{L_1\\omega_0 + Zv_{10}}{A\\sqrt D},\\qquad
    \\tanh\\tau_0 = \\frac{(ZL_2+ML_1)v_{10} - (L_1L_2+ZJ)\\omega_0}{AD}.

The angle (eq. phi's) is ``phi = phi_0 + Phi(T) - Phi(tau_0)`` with
``Phi(T) = sigma c_1 gd(T) + alpha log cosh T`` (``gd`` the Gudermannian, ``2 arctan(e^T) - pi/2``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .planar_inertia import PlanarInertia
from .special import gudermannian, log_cosh, sech

# Regimes of the explicit solution.
TRANSITION = "transition"  # heteroclinic arc between two equilibria of the line L1 w + Z v1 = 0
EQUILIBRIUM = "equilibrium"  # the initial state lies on the line of equilibria: uniform motion
ALL_EQUILIBRIA = "all-equilibria"  # L1 = Z = 0: every state is an equilibrium
REST = "rest"  # zero energy

# sech(tau0) below this (|tau0| > 36) is rounding noise of data meant to lie on the line of equilibria
ON_LINE_TOLERANCE = 8.0 * np.finfo(np.float64).eps


def solution_constants(inertia: PlanarInertia) -> dict[str, float] | None:
    """``alpha, beta, c1, c2`` of eq. (pars); ``None`` when ``E = 0`` (``L1 = Z = 0``)."""
    D, E = inertia.D, inertia.E
    if E == 0.0:
        return None
    J, L1, L2, M, Z = inertia.J, inertia.L1, inertia.L2, inertia.M, inertia.Z
    root_d = float(np.sqrt(D))
    return {
        "alpha": -D * Z / E,
        "beta": D * L1 / E,
        "c1": root_d * (Z * L2 + M * L1) / E,
        "c2": root_d * (L1 * L2 + Z * J) / E,
    }


@dataclass(frozen=True)
class ExplicitSolution:
    """The motion in the reduced plane (omega, v1) and the angle phi, from the data at ``t = 0``.

    Attributes
    ----------
    regime : str
        ``"transition"``, ``"equilibrium"`` (data on the line of equilibria), ``"all-equilibria"``
        (``L1 = Z = 0``) or ``"rest"`` (zero energy).
    A, sigma, tau0 : float
        Amplitude, branch and the value of ``T = A t + tau0`` at ``t = 0``; ``sigma`` is 0 and ``tau0``
        is ``inf``-free (0) outside the transition regime.
    time_shift : float
        The time of the transition's centre, ``-tau0 / A`` (``nan``-free: 0 outside the transition).
    energy : float
    """

    inertia: PlanarInertia
    omega0: float
    v10: float
    phi0: float
    regime: str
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

    def omega(self, t) -> np.ndarray:
        t = np.asarray(t, dtype=np.float64)
        if self.regime != TRANSITION:
            return np.full(t.shape, self.omega0)
        T = self.phase(t)
        return self.A * (self.alpha * np.tanh(T) + self.sigma * self.c1 * sech(T))

    def v1(self, t) -> np.ndarray:
        t = np.asarray(t, dtype=np.float64)
        if self.regime != TRANSITION:
            return np.full(t.shape, self.v10)
        T = self.phase(t)
        return self.A * (self.beta * np.tanh(T) + self.sigma * self.c2 * sech(T))

    def phase_angle(self, T) -> np.ndarray:
        """``Phi(T) = sigma c1 gd(T) + alpha log cosh T`` (eq. phi's up to its constant)."""
        T = np.asarray(T, dtype=np.float64)
        return self.sigma * self.c1 * gudermannian(T) + self.alpha * log_cosh(T)

    def phi(self, t) -> np.ndarray:
        """The heading angle, eq. (phi's), finite and stable for every ``t``."""
        t = np.asarray(t, dtype=np.float64)
        if self.regime != TRANSITION:
            return self.phi0 + self.omega0 * t
        # Phi(T) - Phi(tau0) split so that the large linear parts cancel exactly in log cosh
        T = self.phase(t)
        return self.phi0 + (self.phase_angle(T) - self.phase_angle(self.tau0))


def explicit_solution(inertia: PlanarInertia, omega0: float, v10: float, phi0: float = 0.0) -> ExplicitSolution:
    """Find ``A``, ``sigma`` and ``tau0`` from ``(omega0, v10)`` (eqs. sol and pars)."""
    J, L1, L2, M, Z, D = inertia.J, inertia.L1, inertia.L2, inertia.M, inertia.Z, inertia.D
    energy = 0.5 * (J * omega0**2 + M * v10**2 - 2.0 * L2 * omega0 * v10)
    constants = solution_constants(inertia)
    common = dict(inertia=inertia, omega0=omega0, v10=v10, phi0=phi0, energy=energy)
    if constants is None:
        return ExplicitSolution(regime=ALL_EQUILIBRIA, A=0.0, sigma=0, tau0=0.0,
                                alpha=None, beta=None, c1=None, c2=None, **common)
    A = float(np.sqrt(2.0 * energy * inertia.E) / D) if energy > 0.0 else 0.0
    if A == 0.0:
        return ExplicitSolution(regime=REST, A=0.0, sigma=0, tau0=0.0, **constants, **common)
    signed_sech = (L1 * omega0 + Z * v10) / (A * np.sqrt(D))
    tanh0 = ((Z * L2 + M * L1) * v10 - (L1 * L2 + Z * J) * omega0) / (A * D)
    if abs(signed_sech) <= ON_LINE_TOLERANCE:
        return ExplicitSolution(regime=EQUILIBRIUM, A=A, sigma=0, tau0=0.0, **constants, **common)
    sigma = 1 if signed_sech > 0.0 else -1
    tau0 = float(np.arcsinh(tanh0 / abs(signed_sech)))  # sinh = tanh / sech: no loss near |tanh| = 1
    return ExplicitSolution(regime=TRANSITION, A=A, sigma=sigma, tau0=tau0, **constants, **common)
