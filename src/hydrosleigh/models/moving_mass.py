"""The hydrodynamic sleigh driven by an internal point mass moving along a prescribed path.

The reduced equations in ``(omega, v1)`` are those of :mod:`hydrosleigh.kernels.moving_mass` (derived
there by Lagrange--d'Alembert from the EPS form of eq. (10) of [1] with a time-dependent momentum; the
tests check them against an independent sympy derivation in the configuration ``(x, y, phi)`` of the
sleigh, with the added inertia, to ``rtol = 1e-12``, and against the free sleigh, eq. (20) of [1], when
the mass is at rest). Every run integrates the work of the actuator on the mass, from Newton's law of the
mass alone, and checks the energy balance ``H(t) - H(0) = W_actuator + W_losses``.

The same mechanism without fluid (``Z = 0``, ``M = N``, no added inertia) is the sleigh steered by a
moving mass of Osborne and Zenkov [2] and the sleigh with friction driven by oscillations of an internal
mass of Bizyaev, Borisov and Kuznetsov [3] (their viscous friction is the ``damping`` here).

References
----------
.. [1] Yu. N. Fedorov and L. C. Garcia-Naranjo, "The hydrodynamic Chaplygin sleigh",
   J. Phys. A: Math. Theor. 43 (2010) 434013, arXiv:1004.4484.
.. [2] J. M. Osborne and D. V. Zenkov, "Steering the Chaplygin sleigh by a moving mass", Proc. 44th IEEE
   Conference on Decision and Control (2005) 1114--1118.
.. [3] I. A. Bizyaev, A. V. Borisov and S. P. Kuznetsov, "The Chaplygin sleigh with friction moving due to
   periodic oscillations of an internal mass", Nonlinear Dyn. 95 (2019) 699--714, arXiv:1807.06340.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import ClassVar

import numpy as np

from .._types import make_trajectory
from .._validate import finite_float, time_grid
from ..errors import HydrosleighError
from ..forces import total_force
from ..kernels import moving_mass as kmm
from ..lie import se2
from ..sleigh.planar_inertia import PlanarInertia
from .driven import DrivenSleigh, integrate_reduced, period_means
from .energy import EnergyAccount, integrate_with_account
from .laws import TimeLaw, as_time_law

__all__ = ["MovingMassSleigh", "MassRun"]


def _path_law(value, name: str, period) -> TimeLaw:
    if isinstance(value, str):
        return TimeLaw.from_expression(value, name, period)
    law = as_time_law(value, name)
    if law is None or not law.has_derivatives:
        raise HydrosleighError(f"{name}: the path must know its first and second derivatives "
                               "(a number, an expression string, or a TimeLaw with rate and acceleration)")
    return law


@dataclass(frozen=True, eq=False, kw_only=True)
class MassRun(EnergyAccount):
    """A motion driven by the moving mass, with the energy account
    (:class:`~hydrosleigh.models.energy.EnergyAccount`): ``mass_position`` is the mass's body-frame position
    ``(X, Y)`` and ``force`` the actuator's force on the mass (body components), both ``(N, 2)``;
    ``input_power = F . r'``, ``work`` its integral from ``t = 0``, ``dissipated`` the energy taken by the
    losses; ``energy_balance_residual = H(t) - H(0) - work + dissipated``."""

    mass_position: np.ndarray
    force: np.ndarray
    _sampled: ClassVar[tuple[str, ...]] = ("mass_position", "force")


@dataclass(frozen=True, eq=False)
class MovingMassSleigh:
    """The planar sleigh (body + fluid tensor ``inertia``, without the mass) carrying a point mass ``mass``
    at the body-frame position ``path = (X(t), Y(t))`` relative to the contact point, in blade axes.

    Parameters
    ----------
    inertia : PlanarInertia or (3, 3) array
        Body and added fluid inertia about the contact point, without the moving mass.
    mass : float
        The moving point mass (positive).
    path : pair of laws
        ``X(t)`` and ``Y(t)``: numbers, safe expression strings of ``t`` (:mod:`hydrosleigh.expression`) or
        :class:`~hydrosleigh.models.laws.TimeLaw` with both derivatives.
    period : float, optional
        The period of the path (needed for limit cycles); defaults to a common period of the laws.
    damping, forces
        Linear viscous losses and further body forces, as in
        :class:`~hydrosleigh.models.driven.DrivenSleigh`.
    """

    inertia: PlanarInertia
    mass: float
    path: tuple
    period: float | None = None
    damping: object = (0.0, 0.0)
    forces: tuple = ()
    _loads: DrivenSleigh = field(init=False, repr=False)

    def __post_init__(self):
        if not isinstance(self.inertia, PlanarInertia):
            object.__setattr__(self, "inertia", PlanarInertia.from_matrix(self.inertia))
        object.__setattr__(self, "mass", finite_float(self.mass, "mass", positive=True))
        if isinstance(self.path, str) or len(self.path) != 2:
            raise HydrosleighError("mass_path must be a pair (X(t), Y(t)) of laws")
        period = None if self.period is None else finite_float(self.period, "period", positive=True)
        laws = tuple(_path_law(v, f"mass_path[{i}]", period) for i, v in enumerate(self.path))
        if period is None:
            known = {law.period for law in laws if law.period is not None}
            period = known.pop() if len(known) == 1 else None
        object.__setattr__(self, "path", laws)
        object.__setattr__(self, "period", period)
        object.__setattr__(self, "_loads", DrivenSleigh(self.inertia, damping=self.damping, forces=self.forces))

    # -- the model ------------------------------------------------------------------------------------
    def input(self, t):
        """The mass's position ``(X, Y)`` at ``t`` (shape ``t.shape + (2,)``): the input of the drive."""
        return np.stack([np.asarray(law(t), dtype=np.float64) for law in self.path], axis=-1)

    def _kinematics(self, t):
        (x, y) = self.path
        return x(t), y(t), x.derivative(t), y.derivative(t), x.second_derivative(t), y.second_derivative(t)

    def _constants(self):
        I = self.inertia
        return self.mass, I.J, I.L1, I.L2, I.M

    def loaded_inertia(self, t) -> PlanarInertia:
        """The locked tensor with the mass at its place at time ``t`` (a number)."""
        X, Y = (float(law(float(t))) for law in self.path)
        J, L1, L2, M = kmm.loaded_inertia(X, Y, *self._constants())
        return PlanarInertia(J=J, L1=L1, L2=L2, M=M, N=self.inertia.N + self.mass, Z=self.inertia.Z)

    def body_forces(self, t, omega, v1):
        """``(f_omega, f_1)`` of the losses and external forces."""
        return self._loads.body_forces(t, omega, v1)

    def reduced_rhs(self, t, omega, v1):
        """``(omega', v1')`` (:func:`~hydrosleigh.kernels.moving_mass.moving_mass_rhs`)."""
        f_omega, f_1 = self.body_forces(t, omega, v1)
        return kmm.moving_mass_rhs(omega, v1, *self._kinematics(t), f_omega, f_1, *self._constants(), self.inertia.Z)

    def reduced_jacobian(self, t, omega: float, v1: float) -> np.ndarray:
        """The 2x2 Jacobian of :meth:`reduced_rhs` in ``(omega, v1)``."""
        jf = self._loads._force_jacobian(t, float(omega), float(v1))
        X, Y, dX, dY, _, _ = self._kinematics(t)
        entries = kmm.moving_mass_jacobian(omega, v1, X, Y, dX, dY, jf[0, 0], jf[0, 1], jf[1, 0], jf[1, 1],
                                           *self._constants(), self.inertia.Z)
        return np.array(entries, dtype=np.float64).reshape(2, 2)

    def energy(self, t, omega, v1):
        """``H``: the kinetic energy of the body, the fluid and the mass."""
        X, Y, dX, dY, _, _ = self._kinematics(t)
        return kmm.moving_mass_energy(np.asarray(omega), np.asarray(v1), X, Y, dX, dY, *self._constants())

    def actuator(self, t, omega, v1):
        """``(F, F . r')``: the actuator's force on the mass (body components) and its power."""
        _, _, F1, F2, power, _ = self._step(t, omega, v1)
        return np.stack(np.broadcast_arrays(F1, F2), axis=-1), power

    def _step(self, t, omega, v1):
        """``(omega', v1', F1, F2, F . r', f . xi)`` from one evaluation of the path."""
        kin = self._kinematics(t)
        f_omega, f_1 = self.body_forces(t, omega, v1)
        d_omega, d_v1 = kmm.moving_mass_rhs(omega, v1, *kin, f_omega, f_1, *self._constants(), self.inertia.Z)
        F1, F2 = kmm.actuator_force(omega, v1, d_omega, d_v1, *kin, self.mass)
        return d_omega, d_v1, F1, F2, F1 * kin[2] + F2 * kin[3], f_omega * omega + f_1 * v1

    def blade_reaction(self, t, omega, v1):
        """``lambda``, the blade's reaction along ``E2``, from the third row ``p2' = -omega p1 + f_2 + lambda``
        of the EPS equations (module docstring of :mod:`hydrosleigh.kernels.moving_mass`)."""
        kin = self._kinematics(t)
        d_omega, d_v1 = self.reduced_rhs(t, omega, v1)
        _, p1, _ = kmm.moving_mass_momentum(omega, v1, *kin[:4], *self._constants(), self.inertia.Z)
        m = self.mass
        d_p2 = m * kin[2] * omega + (self.inertia.L1 + m * kin[0]) * d_omega + self.inertia.Z * d_v1 + m * kin[5]
        f_2 = _third_row(self._loads, t, omega, v1) if self._loads.all_forces else 0.0
        return d_p2 + omega * p1 - f_2

    def scaled(self, amplitude: float = 1.0, frequency: float = 1.0) -> MovingMassSleigh:
        """The same sleigh with the path ``A r(W t)`` (both coordinates scaled, period divided by ``W``)."""
        path = tuple(law.scaled(amplitude, frequency) for law in self.path)
        period = None if self.period is None else self.period / finite_float(frequency, "frequency", positive=True)
        return replace(self, path=path, period=period)

    # -- motion ---------------------------------------------------------------------------------------
    def reduced_solution(self, omega0, v10, t, t0: float = 0.0, rtol: float = 1e-11, atol: float = 1e-13):
        """``(omega, v1)`` at the times ``t >= t0`` from ``(omega0, v10)`` at ``t0``."""
        return integrate_reduced(self, omega0, v10, t, t0, rtol, atol)

    def trajectory(self, omega0, v10, t, phi0=0.0, x0=0.0, y0=0.0, *, rotor_rate0: float = 0.0, rtol: float = 1e-11,
                   atol: float = 1e-13, balance_tolerance: float | None = 1e-6) -> MassRun:
        """The motion from ``(omega0, v10)`` at ``t = 0`` (the grid may reach negative times), with the energy
        account; raises when the balance fails by more than ``balance_tolerance`` (relative). ``rotor_rate0``
        is accepted for the scenario interface of the rotor drive and must be 0 (there is no rotor)."""
        if rotor_rate0 != 0.0:
            raise HydrosleighError("rotor_rate0: a moving-mass drive has no rotor")
        t = time_grid(t)
        y_start = np.array([finite_float(omega0, "omega0"), finite_float(v10, "v10"), finite_float(phi0, "phi0"),
                            finite_float(x0, "x0"), finite_float(y0, "y0")])

        def rhs(time, y):
            d_omega, d_v1, _, _, power, loss = self._step(time, y[0], y[1])
            rec = se2.reconstruction_rhs(y[2:5], np.array([y[0], y[1], 0.0]))
            return [float(d_omega), float(d_v1), *rec], float(power), -float(loss)

        states, work, dissipated = integrate_with_account(rhs, y_start, t, "DOP853", rtol, atol)
        energy0 = float(self.energy(0.0, y_start[0], y_start[1]))
        return self._run(t, *states.T, work, dissipated, energy0, balance_tolerance)

    def _run(self, t, omega, v1, phi, x, y, work, dissipated, energy0, balance_tolerance) -> MassRun:
        kin = self._kinematics(t)
        energy = self.energy(t, omega, v1)
        force, power = self.actuator(t, omega, v1)
        f_omega, f_1 = self.body_forces(t, omega, v1)
        k, p1, p2 = kmm.moving_mass_momentum(omega, v1, *kin[:4], *self._constants(), self.inertia.Z)
        multiplier = self.blade_reaction(t, omega, v1)
        xi = np.stack([omega, v1, np.zeros_like(omega)], axis=-1)
        trajectory = make_trajectory(t=t, xi=xi, mu=np.stack([k, p1, p2], axis=-1), multipliers=multiplier[:, None],
                                     orientation=phi, position=np.stack([x, y], axis=-1), energy=energy,
                                     constraint_residual=np.zeros_like(t), method="DOP853 (reduced)")
        run = MassRun(trajectory=trajectory, initial_energy=energy0, input_power=power,
                      loss_power=-(f_omega * omega + f_1 * v1), work=work, dissipated=dissipated,
                      mass_position=np.stack(kin[:2], axis=-1), force=force)
        run.check_balance(balance_tolerance)
        return run

    # -- periodic orbits --------------------------------------------------------------------------------
    def orbit_means(self, omega0, v10, period, t0: float = 0.0, rtol: float = 1e-12, atol: float = 1e-14) -> dict:
        """Averages over one period from ``(omega0, v10)``: ``omega``, ``v1``, ``input_power`` (``<F . r'>``),
        ``loss_power`` (``<-f . xi>``, the power the losses take, as :attr:`MassRun.loss_power`), ``end`` (the
        end state)."""
        def rhs(time, omega, v1):
            d_omega, d_v1, _, _, power, loss = self._step(time, omega, v1)
            return [float(d_omega), float(d_v1), omega, v1, float(power), -float(loss)]

        return period_means(rhs, ("omega", "v1", "input_power", "loss_power"), omega0, v10, period, t0, rtol, atol)

    def balance_laws(self, means: dict) -> dict:
        """On a periodic orbit the energy returns, so ``<F . r'> - <-f . xi> = 0`` (key ``power``): the
        actuator's mean power equals the mean losses."""
        return {"power": means["input_power"] - means["loss_power"]}


def _third_row(loads: DrivenSleigh, t, omega, v1):
    """The v2-component of the losses and forces at ``v2 = 0`` (it only loads the blade)."""
    xi = np.stack(np.broadcast_arrays(np.asarray(omega, dtype=np.float64), np.asarray(v1, dtype=np.float64),
                                      np.zeros(np.shape(omega))), axis=-1)
    return total_force(loads.all_forces, t, xi)[..., 2]
