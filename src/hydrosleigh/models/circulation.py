"""The planar hydrodynamic Chaplygin sleigh with circulation (the model of issue 11).

A circulation ``Gamma`` (counterclockwise positive) around the profile in a fluid of density ``rho`` adds
the Kutta--Joukowski force ``kappa e3 x V_C`` (``kappa = rho Gamma``) at the profile's conformal centre C
(Chaplygin; Lamb, *Hydrodynamics*; [3]). In the momentum form of the EPS equations it is the gyroscopic
covector ``S xi`` of :func:`hydrosleigh.kernels.circulation.gyroscopic_matrix`:

.. math::
    \\dot k = v_2p_1 - v_1p_2 + \\kappa(c_1v_1 + c_2v_2), \\quad
    \\dot p_1 = \\omega p_2 - \\kappa(v_2 + \\omega c_1), \\quad
    \\dot p_2 = -\\omega p_1 + \\kappa(v_1 - \\omega c_2) + \\lambda ,

and with the blade constraint ``v2 = 0`` the reduced equations, the shifted line of equilibria, the
critical energy and the explicit motion of :mod:`hydrosleigh.kernels.circulation` follow. The derivation
is checked in ``tests/circulation`` against a Lagrange--d'Alembert derivation (sympy) with the extra
generalised force and against the generic EPS engine with :class:`~hydrosleigh.forces.GyroscopicForce`.

References
----------
.. [1] Yu. N. Fedorov and L. C. Garcia-Naranjo, "The hydrodynamic Chaplygin sleigh",
   J. Phys. A: Math. Theor. 43 (2010) 434013, arXiv:1004.4484.
.. [2] Yu. N. Fedorov, L. C. Garcia-Naranjo and J. Vankerschaver, "The motion of the 2D hydrodynamic
   Chaplygin sleigh in the presence of circulation", Discrete Contin. Dyn. Syst. A 33 (2013) 4017-4040,
   arXiv:1201.5054.
.. [3] J. Vankerschaver, E. Kanso and J. E. Marsden, "The dynamics of a rigid body in potential flow
   with circulation", Regul. Chaotic Dyn. 15 (2010) 606-629, arXiv:1003.0080.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np

from .._types import PlanarTrajectory
from .._validate import finite_float, finite_vector
from ..eps import EPSSystem
from ..errors import HydrosleighError
from ..forces import GyroscopicForce
from ..kernels import circulation as kc
from ..kernels import circulation_paths as kp
from ..sleigh.asymptotics import Asymptotics
from ..sleigh.planar import PlanarSleigh, SleighFields

__all__ = ["CirculationSleigh", "circulatory_force", "chaplygin_lamb_body",
           "conformal_center_value", "shape_conformal_center"]

DEFAULT_PSI_SPAN = {kc.ASYMPTOTIC: 12.0, kc.CRITICAL: 30.0}  # default time grids, in the phase psi


def conformal_center_value(value, name: str = "conformal_center") -> tuple[float, float]:
    """``value`` as two finite floats, or an error naming ``name``."""
    centre = finite_vector(value, name, 2)
    return float(centre[0]), float(centre[1])


def shape_conformal_center(geometry) -> tuple[float, float]:
    """The conformal centre of a sleigh geometry's profile (``geometry.conformal_center()`` of an
    :class:`~hydrosleigh.EllipticSleigh` or :class:`~hydrosleigh.RigidSleigh`), in blade axes relative
    to P; an error naming the missing profile when there is none."""
    conformal = getattr(geometry, "conformal_center", None)
    if conformal is None:
        raise HydrosleighError("circulation needs a profile: give a [shape] (or [inertia] with conformal_center)")
    return conformal_center_value(conformal())


def circulatory_force(circulation: float, density: float = 1.0, conformal_center=(0.0, 0.0)) -> GyroscopicForce:
    """The Kutta--Joukowski force ``rho Gamma e3 x V_C`` at the conformal centre, as a gyroscopic force
    on se(2) (matrix of :func:`hydrosleigh.kernels.circulation.gyroscopic_matrix`)."""
    kappa = finite_float(density, "density", nonnegative=True) * finite_float(circulation, "circulation")
    c1, c2 = conformal_center_value(conformal_center)
    return GyroscopicForce(kc.gyroscopic_matrix(kappa, c1, c2))


def chaplygin_lamb_body(inertia, circulation: float, density: float = 1.0, conformal_center=(0.0, 0.0)) -> EPSSystem:
    """The unconstrained planar body with circulation (the Chaplygin--Lamb equations): se(2), total
    tensor ``inertia`` about the body origin, the circulatory force of :func:`circulatory_force`."""
    return EPSSystem("se2", inertia, forces=[circulatory_force(circulation, density, conformal_center)])


@dataclass(frozen=True)
class CirculationSleigh(SleighFields):
    """The reduced sleigh with circulation ``Gamma`` in a fluid of density ``rho``.

    Its fields are those of :class:`~hydrosleigh.sleigh.planar.SleighFields`, shared with
    :class:`~hydrosleigh.PlanarSleigh`.

    Parameters
    ----------
    inertia : PlanarInertia or (3, 3) array
        Total tensor about the contact point P in blade axes (section 3 of [1]).
    circulation : float
        ``Gamma``, counterclockwise positive.
    density : float
        ``rho``; ``kappa = rho Gamma``.
    conformal_center : (c1, c2)
        Body coordinates of the profile's conformal centre C relative to P, in blade axes.
    """

    @classmethod
    def from_geometry(cls, geometry) -> CirculationSleigh:
        """The sleigh of an :class:`~hydrosleigh.EllipticSleigh` or :class:`~hydrosleigh.RigidSleigh`: its
        total tensor, circulation, density and the conformal centre of its profile."""
        return cls(geometry.total_inertia(), geometry.circulation, geometry.density, shape_conformal_center(geometry))

    # -- parameters ---------------------------------------------------------------------------------
    @property
    def chi(self) -> float:
        """``chi = kappa c1``: the shift of the line of equilibria (``c2`` does not enter the motion)."""
        return self.kappa * self.conformal_center[0]

    def _constants(self):
        I = self.inertia
        return I.J, I.L1, I.L2, I.M, I.Z

    # -- reduced equations ---------------------------------------------------------------------------
    def reduced_rhs(self, omega, v1):
        """The reduced equations (:meth:`PlanarSleigh.reduced_rhs` of :attr:`planar`,
        :func:`hydrosleigh.kernels.circulation.reduced_rhs`)."""
        return self.planar.reduced_rhs(omega, v1)

    def energy(self, omega, v1):
        """``H = (J omega^2 - 2 L2 omega v1 + M v1^2)/2``, a first integral with circulation too."""
        I = self.inertia
        return kc.energy(I.J, I.L2, I.M, np.asarray(omega, dtype=np.float64), np.asarray(v1, dtype=np.float64))

    @property
    def critical_energy(self) -> float:
        """``H_c = D chi^2 / (2E)`` (``inf`` when ``E = 0``, ``chi != 0``)."""
        return float(kc.critical_energy(*self._constants(), self.chi))

    def equilibrium_line(self, s):
        """Points ``tangent + s (-Z, L1)`` of the shifted line ``L1 omega + Z v1 = kappa c1``
        (:meth:`PlanarSleigh.equilibrium_line` of :attr:`planar`; ``tangent`` is
        :func:`~hydrosleigh.kernels.circulation.tangent_point`, the origin when ``chi = 0``); ``s > 0`` is
        stable, with eigenvalue ``-s E/D`` (:meth:`equilibrium_eigenvalue`)."""
        return self.planar.equilibrium_line(s)

    def linearization(self, s) -> np.ndarray:
        """Jacobian of the reduced field at ``equilibrium_line(s)`` (:meth:`PlanarSleigh.linearization`)."""
        return self.planar.linearization(s)

    def equilibrium_eigenvalue(self, s) -> float:
        """The nonzero eigenvalue ``-s E/D`` at ``equilibrium_line(s)`` (the trace of
        :meth:`linearization`; the tangent point contributes ``n^T Omega K x_t / D = 0``)."""
        return -float(s) * self.inertia.E / self.inertia.D

    # -- the generic engine -------------------------------------------------------------------------
    @property
    def force(self) -> GyroscopicForce:
        """The circulatory force on se(2) (:func:`circulatory_force`)."""
        return self._force

    @functools.cached_property
    def _force(self) -> GyroscopicForce:
        return GyroscopicForce(kc.gyroscopic_matrix(self.kappa, *self.conformal_center))

    def engine(self) -> EPSSystem:
        """The EPS system: se(2), blade ``v2 = 0``, the circulatory force (its multiplier includes it)."""
        return self._engine

    @functools.cached_property
    def _engine(self) -> EPSSystem:
        return EPSSystem.planar_sleigh(self.inertia.matrix).with_forces(self._force)

    # -- motion -------------------------------------------------------------------------------------
    @functools.cached_property
    def _plain(self) -> PlanarSleigh:
        return PlanarSleigh(self.inertia)

    @functools.cached_property
    def planar(self) -> PlanarSleigh:
        """The same sleigh as a :class:`~hydrosleigh.PlanarSleigh` (whose trajectory and asymptotic data
        with circulation this model returns)."""
        return PlanarSleigh(self.inertia, self.circulation, self.density, self.conformal_center)

    def parameters(self, omega0, v10) -> kc.Parameters:
        """Regime and phase of the motion through ``(omega0, v10)``
        (:func:`hydrosleigh.kernels.circulation.parameters`)."""
        return kc.parameters(*self._constants(), self.chi, finite_float(omega0, "omega0", normal=True),
                             finite_float(v10, "v10", normal=True))

    def motion(self, omega0, v10) -> str:
        """"periodic", "asymptotic", "critical", "equilibrium" or "rest" (the zero-circulation names
        mapped likewise when ``kappa c1 = 0``)."""
        if self.chi == 0.0:
            return kp.ZERO_CHI_MOTION[self._plain.solution(omega0, v10).regime]
        return kc.MOTIONS[int(self.parameters(omega0, v10).motion)]

    def trajectory(self, omega0, v10, t, phi0=0.0, x0=0.0, y0=0.0, method="exact", **options) -> PlanarTrajectory:
        """The motion sampled at ``t`` from the state at ``t = 0``: :meth:`PlanarSleigh.trajectory` of
        :attr:`planar`.

        ``method="exact"``: closed-form ``omega, v1, phi`` and the quadrature of
        :mod:`hydrosleigh.kernels.circulation_paths` for ``x, y`` (periodic motion by the group property
        of one period, so any ``|t|``); ``method="numeric"``: the EPS engine with the circulatory force.
        With ``kappa = 0`` it is the sleigh without circulation bit for bit; with ``kappa c1 = 0`` its
        motion too (only the blade's reaction differs).
        """
        return self.planar.trajectory(omega0, v10, t, phi0, x0, y0, method=method, **options)

    def default_times(self, omega0, v10, samples: int = 1001) -> np.ndarray:
        """A time grid showing the motion: three periods, the transition (``psi`` in [-12, 12]), the
        critical loop (``psi`` in [-30, 30]), or ``t`` in [-10, 10] for uniform motions."""
        if self.chi == 0.0:
            sol = self._plain.solution(omega0, v10)
            if sol.A > 0.0 and sol.regime == "transition":
                return sol.time_shift + np.linspace(-12.0, 12.0, samples) / sol.A
            return np.linspace(-10.0, 10.0, samples)
        prm = self.parameters(omega0, v10)
        if prm.motion == kc.PERIODIC:
            return np.linspace(-1.5, 1.5, samples) * float(kc.period(prm))
        span = DEFAULT_PSI_SPAN.get(int(prm.motion))
        if span is None:
            return np.linspace(-10.0, 10.0, samples)
        return (np.linspace(-span, span, samples) - float(prm.psi0)) / float(prm.rate)

    # -- asymptotic data ------------------------------------------------------------------------------
    def asymptotics(self, omega0=None, v10=None, phi0=0.0, x0=0.0, y0=0.0) -> Asymptotics:
        """:meth:`PlanarSleigh.asymptotics` of :attr:`planar`: the zero-circulation fields and those of the
        motion with circulation (``motion``, ``critical_energy``, ``period``, ``rotation_per_period``,
        ``drift_center``, ``drift_velocity``, ``past_radius``, ``future_radius``)."""
        return self.planar.asymptotics(omega0, v10, phi0, x0, y0)
