"""The planar hydrodynamic Chaplygin sleigh: reduced equations, equilibria, explicit motion (sections 3 and 4
of [1]_).

References
----------
.. [1] Yu. N. Fedorov and L. C. Garcia-Naranjo, "The hydrodynamic Chaplygin sleigh",
   J. Phys. A: Math. Theor. 43 (2010) 434013, arXiv:1004.4484.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np

from .._types import PlanarTrajectory
from .._validate import finite_float, finite_vector, time_grid
from ..errors import HydrosleighError
from ..kernels import circulation, circulation_paths
from ..kernels import sleigh as kernel_sleigh
from . import compiled_path, single_path
from .asymptotics import Asymptotics, asymptotic_data, has_invariant_measure
from .centres import limit_centres
from .explicit import TRANSITION, ExplicitSolution, explicit_solution
from .planar_inertia import PlanarInertia
from .trajectory import exact_fields, exact_state

__all__ = ["PlanarSleigh", "SleighFields", "check_sleigh_fields"]


def check_sleigh_fields(sleigh) -> None:
    """Validate the fields a sleigh with circulation has (``inertia``, ``circulation``, ``density``,
    ``conformal_center``) on the frozen dataclass ``sleigh`` (:class:`SleighFields`)."""
    if not isinstance(sleigh.inertia, PlanarInertia):
        object.__setattr__(sleigh, "inertia", PlanarInertia.from_matrix(sleigh.inertia))
    object.__setattr__(sleigh, "circulation", finite_float(sleigh.circulation, "circulation"))
    object.__setattr__(sleigh, "density", finite_float(sleigh.density, "density", nonnegative=True))
    centre = finite_vector(sleigh.conformal_center, "conformal_center", 2)
    object.__setattr__(sleigh, "conformal_center", (float(centre[0]), float(centre[1])))


@dataclass(frozen=True)
class SleighFields:
    """The fields of a planar sleigh, shared by :class:`PlanarSleigh` and
    :class:`hydrosleigh.models.circulation.CirculationSleigh` (validated by :func:`check_sleigh_fields`).

    ``inertia``: the total tensor about P in blade axes (a :class:`PlanarInertia` or a symmetric
    positive-definite 3x3 matrix); ``circulation`` ``Gamma`` (counterclockwise positive); ``density``
    ``rho``; ``conformal_center`` ``(c1, c2)``, the profile's conformal centre relative to P in blade axes.
    """

    inertia: PlanarInertia
    circulation: float = 0.0
    density: float = 1.0
    conformal_center: tuple = (0.0, 0.0)

    def __post_init__(self):
        check_sleigh_fields(self)

    @property
    def kappa(self) -> float:
        """``kappa = rho Gamma``; ``kappa c1`` shifts the line of equilibria."""
        return self.density * self.circulation


@dataclass(frozen=True)
class PlanarSleigh(SleighFields):
    """The reduced sleigh of section 3 of [1]_ for a total tensor ``inertia``.

    ``inertia`` is a :class:`PlanarInertia` or a symmetric positive-definite 3x3 matrix. A ``circulation``
    ``Gamma`` in a fluid of ``density`` ``rho`` adds the Kutta--Joukowski force at the profile's
    ``conformal_center`` (blade axes, relative to P): the motion of
    :mod:`hydrosleigh.kernels.circulation` (issue 11); ``circulation = 0`` is the paper's sleigh.
    """

    def _circulation_constants(self):
        I = self.inertia
        return I.J, I.L1, I.L2, I.M, I.Z, self.kappa * self.conformal_center[0]

    # -- reduced equations ---------------------------------------------------------------------------
    def reduced_rhs(self, omega, v1):
        """Eq. (16) of [1]_:

        .. math::
            \\dot\\omega = \\tfrac1D (L_1\\omega + Zv_1)(L_2\\omega - Mv_1), \\qquad
            \\dot v_1 = \\tfrac1D (L_1\\omega + Zv_1)(J\\omega - L_2v_1).

        Checked against the EPS engine and a Lagrange--d'Alembert derivation in the tests. With circulation
        (``kappa c1 != 0``) the factor is ``L1 omega + Z v1 - kappa c1``
        (:func:`hydrosleigh.kernels.circulation.reduced_rhs`).
        """
        constants = self._circulation_constants()
        if constants[-1] != 0.0:
            return circulation.reduced_rhs(*constants, np.asarray(omega, dtype=np.float64),
                                           np.asarray(v1, dtype=np.float64))
        I = self.inertia
        factor = (I.L1 * np.asarray(omega) + I.Z * np.asarray(v1)) / I.D
        return factor * (I.L2 * omega - I.M * v1), factor * (I.J * omega - I.L2 * v1)

    def energy(self, omega, v1):
        """``H = 1/2 (J omega^2 + M v1^2 - 2 L2 omega v1)`` (section 3)."""
        I = self.inertia
        omega, v1 = np.asarray(omega), np.asarray(v1)
        return 0.5 * (I.J * omega**2 + I.M * v1**2 - 2.0 * I.L2 * omega * v1)

    def poisson_bracket(self, grad_f, grad_g, omega, v1):
        """The bracket of the Remark in section 3 of [1]_, from the gradients ``(dF/domega, dF/dv1)``:

        .. math:: \\{F, G\\} = -\\tfrac1D (L_1\\omega + Zv_1)(F_\\omega G_{v_1} - F_{v_1} G_\\omega).

        With it the reduced equations are ``x' = {x, H}``. With circulation the factor is the shifted one of
        :meth:`reduced_rhs`, ``L1 omega + Z v1 - kappa c1``: the circulatory force does no work, so the
        reduced field is still the energy's Hamiltonian field for the bracket with that factor.
        """
        I = self.inertia
        factor = -(I.L1 * omega + I.Z * v1 - self._circulation_constants()[-1]) / I.D
        return factor * (grad_f[0] * grad_g[1] - grad_f[1] * grad_g[0])

    def equilibrium_line(self, s):
        """Points ``(omega, v1) = s (-Z, L1)`` of the line ``L1 omega + Z v1 = 0``; ``s > 0`` is stable.

        With circulation the shifted line ``L1 omega + Z v1 = kappa c1``: ``tangent + s (-Z, L1)``, with
        ``tangent`` the point of :func:`hydrosleigh.kernels.circulation.tangent_point` (``E > 0``).
        """
        s = np.asarray(s, dtype=np.float64)
        constants = self._circulation_constants()
        if constants[-1] != 0.0:
            w0, v0 = circulation.tangent_point(*constants)
            return w0 - self.inertia.Z * s, v0 + self.inertia.L1 * s
        return -self.inertia.Z * s, self.inertia.L1 * s

    def linearization(self, s) -> np.ndarray:
        """Jacobian of the reduced field at the equilibrium ``equilibrium_line(s)``:
        ``(1/D) (L2 omega - M v1, J omega - L2 v1)^T (L1, Z)`` (the factor vanishes on the line)."""
        I = self.inertia
        omega, v1 = self.equilibrium_line(s)
        rows = np.array([I.L2 * omega - I.M * v1, I.J * omega - I.L2 * v1]) / I.D
        return np.outer(rows, [I.L1, I.Z])

    def equilibrium_eigenvalue(self, s) -> float:
        """The nonzero eigenvalue at ``s (-Z, L1)``: ``-s E / D``.

        .. note:: **Discrepancy with the reference paper.** Proposition 3.2 of [1]_ states ``-s E``; the
           linearisation of eq. (16) carries the factor ``1/D``, which the
           paper's matrix drops, and its proof parametrises the line with the opposite sign
           (``v1 = -L1 s``, ``omega = Z s``) to its statement. With the statement's parametrisation the
           eigenvalue is ``-s E / D``: ``s > 0`` stable, as stated. Checked against the numerical
           Jacobian in the tests.
        """
        return -float(s) * float(kernel_sleigh.stability_rate(self.inertia.E, self.inertia.D))

    def has_invariant_measure(self) -> bool:
        """Smooth invariant measure iff ``L1 = Z = 0`` (Proposition in section 3 of [1]_)."""
        return has_invariant_measure(self.inertia)

    # -- motion -------------------------------------------------------------------------------------
    def solution(self, omega0, v10, phi0: float = 0.0) -> ExplicitSolution:
        """The explicit solution (eqs. (20)-(22) of [1]_) through ``(omega0, v10)`` at ``t = 0``."""
        return explicit_solution(
            self.inertia,
            finite_float(omega0, "omega0", normal=True),
            finite_float(v10, "v10", normal=True),
            finite_float(phi0, "phi0"),
        )

    @functools.cached_property
    def eps_system(self):
        """The generic EPS system of this sleigh (se(2), constraint ``v2 = 0``), which ``method="numeric"``
        integrates."""
        from ..eps import EPSSystem

        system = EPSSystem.planar_sleigh(self.inertia.matrix)
        if self.kappa == 0.0:
            return system
        from ..forces import GyroscopicForce

        return system.with_forces(GyroscopicForce(circulation.gyroscopic_matrix(self.kappa, *self.conformal_center)))

    @functools.cached_property
    def _one_call_constants(self) -> tuple | None:
        """The tensor's arguments of the one-call trajectories of both engines
        (:func:`hydrosleigh.sleigh.compiled_path.kernel_constants`, taken by :mod:`~hydrosleigh.sleigh.compiled_path`
        and :func:`hydrosleigh.sleigh.single_path.trajectory`), or ``None`` where they do not apply (circulation,
        near-classical tensors)."""
        return compiled_path.kernel_constants(self.inertia) if self.kappa == 0.0 else None

    def trajectory(self, omega0, v10, t, phi0=0.0, x0=0.0, y0=0.0, method="exact", *, engine="auto",
                   **options) -> PlanarTrajectory:
        """The motion sampled at ``t`` from the state at ``t = 0``.

        ``method="exact"`` uses the explicit solution and quadrature (positions exact to ~1e-12 of the
        length scale), with the momenta and the multiplier in closed form (:mod:`hydrosleigh.kernels.reaction`);
        ``engine`` selects its backend (:mod:`hydrosleigh.sleigh.engine`); with ``engine="numba"`` a trajectory
        on an equally spaced grid is one compiled call (:mod:`hydrosleigh.sleigh.compiled_path`), about 12 us at
        11 samples and 65 us at 1001 on the machine of ``benchmarks/results.md``; with NumPy it is one call too
        (:func:`hydrosleigh.sleigh.single_path.trajectory`), taking the drift of C from the sleigh's table up to
        2048 samples (:mod:`hydrosleigh.sleigh.drift_table`, built at the first trajectory): about 100 us at 11
        samples and 165 us at 1001. ``method="numeric"`` integrates the EPS equations with the core engine
        (``options`` go to :func:`hydrosleigh.simulate.integrate`).
        """
        if method == "exact" and not options and self._one_call_constants is not None:  # one call, either engine
            constants = self._one_call_constants
            result = compiled_path.trajectory(constants, omega0, v10, t, phi0, x0, y0, engine)
            if result is None:
                result = single_path.trajectory(constants, omega0, v10, t, phi0, x0, y0, engine)
            if result is not None:
                return result
        t = time_grid(t)
        x0, y0 = finite_float(x0, "x0"), finite_float(y0, "y0")
        if method == "numeric":
            return self.eps_system.simulate(
                [finite_float(omega0, "omega0"), finite_float(v10, "v10"), 0.0], t,
                orientation0=finite_float(phi0, "phi0"), position0=[x0, y0], **options,
            )
        if method != "exact":
            raise HydrosleighError(f"method must be 'exact' or 'numeric', got {method!r}")
        if options:
            raise HydrosleighError(f"unknown options for method='exact': {', '.join(sorted(options))}")
        if self.kappa == 0.0:  # closed forms throughout, eq. (14)'s multiplier included
            sol = self.solution(omega0, v10, phi0)
            xi, mu, multipliers, phi, position = exact_fields(sol, t, x0, y0, engine)
            energy = np.empty(t.size)
            energy.fill(sol.energy)
            return PlanarTrajectory._of_fields(t=t, xi=xi, mu=mu, multipliers=multipliers, orientation=phi,
                                               position=position, energy=energy,
                                               constraint_residual=np.zeros((t.size, 1)), method="exact")
        constants = self._circulation_constants()
        # circulation: the multiplier includes the gyroscopic force (the generic EPS engine)
        if constants[-1] != 0.0:  # kappa c1 != 0: the motion with circulation
            omega0, v10 = finite_float(omega0, "omega0", normal=True), finite_float(v10, "v10", normal=True)
            phi0 = finite_float(phi0, "phi0")
            omega, v1, phi, x, y = circulation_paths.exact_state(*constants, omega0, v10, t, phi0, x0, y0)
            energy = float(self.energy(omega0, v10))
        else:
            sol = self.solution(omega0, v10, phi0)
            omega, v1, phi, x, y = exact_state(sol, t, x0, y0, engine)
            energy = sol.energy
        xi = np.stack([omega, v1, np.zeros_like(omega)], axis=1)
        system = self.eps_system
        mu = system.momentum(xi)
        multipliers = system.multipliers(mu, t)
        position = np.empty((t.size, 2))
        position[:, 0], position[:, 1] = x, y
        return PlanarTrajectory(
            t=t, xi=xi, mu=mu, multipliers=multipliers, orientation=phi, position=position,
            energy=np.full(t.shape, energy), constraint_residual=np.zeros((t.size, 1)), method="exact",
        )

    # -- asymptotic data ------------------------------------------------------------------------------
    def asymptotics(self, omega0=None, v10=None, phi0=0.0, x0=0.0, y0=0.0) -> Asymptotics:
        """Asymptotic data (the JSON contract of ``hydrosleigh asymptotics``); with initial data also
        ``energy, A, sigma``, the signed turning angle and the two limit centres in the plane (past, future)."""
        data = asymptotic_data(self.inertia)
        if (omega0 is None) != (v10 is None):
            raise HydrosleighError("asymptotics: give both omega0 and v10, or neither")
        constants = self._circulation_constants()
        if omega0 is None:
            return Asymptotics(**circulation_paths.asymptotic_fields(data, *constants))
        initial = tuple(finite_float(v, n) for v, n in zip((omega0, v10, phi0, x0, y0),
                                                          ("omega0", "v10", "phi0", "x0", "y0"), strict=True))
        if constants[-1] != 0.0:
            return Asymptotics(**circulation_paths.asymptotic_fields(data, *constants, initial))
        sol = self.solution(omega0, v10, phi0)
        data.update(energy=sol.energy, A=sol.A, sigma=sol.sigma, regime=sol.regime, time_shift=sol.time_shift)
        if sol.regime == TRANSITION:
            if data["turning_angle"] is not None:
                data["turning_angle"] = sol.sigma * sol.c1 * np.pi
            if self.inertia.Z != 0.0:
                data["limit_centers"] = self._limit_centers(sol, x0, y0)
        return Asymptotics(**circulation_paths.asymptotic_fields(data, *constants, initial))

    def _limit_centers(self, sol: ExplicitSolution, x0: float, y0: float):
        """Positions of C for ``t -> -inf`` and ``t -> +inf`` (the centres of the limit circles)."""
        centres = limit_centres(sol.arrays(x0, y0))[0]
        return (float(centres[0]), float(centres[1])), (float(centres[2]), float(centres[3]))
