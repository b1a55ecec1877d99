"""The forced EPS equations with an internal rotor (a gyrostat under constraints), on se(2)* and se(3)*.

A balanced axisymmetric rotor of axial inertia ``J_r`` spins about a body-fixed axis ``a`` (in the plane:
the vertical). ``I`` is the *locked* total inertia (body, rotor held fixed, added fluid inertia); ``theta``
is the rotor's angle relative to the body and ``e = (a, 0)`` the covector of its axis. The body momentum
conjugate to ``xi`` is

.. math:: \\mu = \\mathbb I\\xi + J_r\\dot\\theta\\, e = \\mathbb I'\\xi + \\sigma e, \\qquad
          \\mathbb I' = \\mathbb I - J_r e e^T, \\qquad \\sigma = J_r(\\langle e, \\xi\\rangle + \\dot\\theta),

``sigma`` being the rotor's absolute axial momentum. The motor torque ``tau`` on the rotor is internal to
the body + rotor system, so (the EPS equations of the reference paper, eq. (10) of [1], with body-frame forces)

.. math:: \\dot\\mu = \\operatorname{ad}^*_\\xi\\mu + f(t, \\xi) + \\sum_i\\lambda_i\\nu_i, \\qquad
          \\dot\\sigma = \\tau

(for an axisymmetric rotor the gyroscopic couples are normal to ``a``). Two inputs:

* the torque ``tau(t)``: ``sigma`` is a state and ``xi = I'^{-1}(mu - sigma e)``;
* the relative angle ``theta(t)``: ``xi = I^{-1}(mu - J_r theta' e)`` and ``tau = J_r(<e, xi'> + theta'')``.

Writing ``xi = A^{-1}(mu - s e)`` (``A = I'``, ``s = sigma`` or ``A = I``, ``s = J_r theta'``), the
differentiated constraints ``N A^{-1}(mu' - s' e) = 0`` give the multipliers

.. math:: (N A^{-1} N^T)\\lambda = -N A^{-1}\\left(\\operatorname{ad}^*_\\xi\\mu + f - \\dot s\\,e\\right),

so the constraints stay exact. The energy ``H = 1/2 xi^T I' xi + sigma^2/(2 J_r)`` (body, fluid and rotor)
obeys ``H' = <f, xi> + tau theta'`` (the reaction does no work), which every run checks by integrating
the work of the inputs and the losses along with the motion.

References
----------
.. [1] Yu. N. Fedorov and L. C. Garcia-Naranjo, "The hydrodynamic Chaplygin sleigh",
   J. Phys. A: Math. Theor. 43 (2010) 434013, arXiv:1004.4484.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np

from .._types import make_trajectory
from .._validate import finite_float, finite_vector, symmetric_positive_definite, time_grid
from ..eps import EPSSystem
from ..errors import HydrosleighError
from ..forces import LinearDamping, total_force
from ..lie.state import StateLayout
from .energy import EnergyAccount, energy_balance_error, integrate_with_account
from .laws import TimeLaw, as_time_law

__all__ = ["Rotor", "DrivenSystem", "DrivenRun", "energy_balance_error"]


@dataclass(frozen=True, eq=False)
class Rotor:
    """An internal rotor: axial inertia, and either a torque law or a relative angle law (or neither: free).

    ``angle`` must know its first two derivatives (a :class:`~hydrosleigh.models.laws.TimeLaw` from
    ``TimeLaw.sine`` or from an expression). ``axis`` is the body-frame spin axis on se(3) (ignored on se(2),
    where the rotor spins about the vertical).
    """

    inertia: float
    torque: TimeLaw | None = None
    angle: TimeLaw | None = None
    axis: tuple = (0.0, 0.0, 1.0)

    def __post_init__(self):
        object.__setattr__(self, "inertia", finite_float(self.inertia, "rotor inertia", positive=True))
        if self.torque is not None and self.angle is not None:
            raise HydrosleighError("rotor: give either a torque law or an angle law, not both")
        object.__setattr__(self, "torque", as_time_law(self.torque, "rotor torque"))
        object.__setattr__(self, "angle", as_time_law(self.angle, "rotor angle"))
        if self.angle is not None and not self.angle.has_derivatives:
            raise HydrosleighError("rotor angle: the law must know its first and second derivatives")
        axis = finite_vector(self.axis, "rotor axis", 3)
        if not np.any(axis):
            raise HydrosleighError("rotor axis must be a non-zero vector")
        object.__setattr__(self, "axis", tuple(axis / np.linalg.norm(axis)))

    @property
    def mode(self) -> str:
        """"angle" when the angle is prescribed, else "torque" (a free rotor has zero torque)."""
        return "angle" if self.angle is not None else "torque"

    def torque_at(self, t):
        return np.zeros(np.shape(t)) if self.torque is None else self.torque(t)


@dataclass(frozen=True, eq=False, kw_only=True)
class DrivenRun(EnergyAccount):
    """A driven motion: the body's :class:`~hydrosleigh._types.Trajectory` and the energy account
    (:class:`~hydrosleigh.models.energy.EnergyAccount`), with the rotor's samples.

    ``work`` is the work done by the inputs (rotor motor and external forces), ``dissipated`` the energy
    taken by the losses (:class:`~hydrosleigh.forces.LinearDamping`), both from ``t = 0``;
    ``energy_balance_residual`` is ``H(t) - H(0) - work + dissipated`` (zero for the exact motion).
    ``rotor_momentum`` is the rotor's absolute axial momentum ``sigma``, ``rotor_rate`` its rate relative to
    the body and ``rotor_torque`` the motor torque.
    """

    rotor_momentum: np.ndarray
    rotor_rate: np.ndarray
    rotor_torque: np.ndarray
    _sampled: ClassVar[tuple[str, ...]] = ("rotor_momentum", "rotor_rate", "rotor_torque")


@dataclass(frozen=True, eq=False)
class DrivenSystem:
    """An :class:`~hydrosleigh.eps.EPSSystem` (locked inertia, constraints, forces) with an internal rotor."""

    system: EPSSystem
    rotor: Rotor | None = None
    _e: np.ndarray = field(init=False, repr=False)
    _a_inverse: np.ndarray = field(init=False, repr=False)
    _reduced: np.ndarray = field(init=False, repr=False)

    def __post_init__(self):
        if not isinstance(self.system, EPSSystem):
            raise HydrosleighError("system must be a hydrosleigh.EPSSystem")
        n = self.system.dim
        e = np.zeros(n)
        if n == 3:
            e[0] = 1.0
        else:
            e[:3] = self.rotor.axis if self.rotor is not None else (0.0, 0.0, 1.0)
        j_r = self.rotor.inertia if self.rotor is not None else 0.0
        reduced = self.system.inertia - j_r * np.outer(e, e)
        if self.rotor is not None:
            reduced = symmetric_positive_definite(reduced, "inertia minus the rotor's axial inertia", n)
        a = reduced if self.torque_driven else self.system.inertia
        object.__setattr__(self, "_e", e)
        object.__setattr__(self, "_reduced", reduced)
        object.__setattr__(self, "_a_inverse", np.linalg.inv(a))

    @property
    def torque_driven(self) -> bool:
        return self.rotor is not None and self.rotor.mode == "torque"

    @property
    def axis_covector(self) -> np.ndarray:
        return self._e.copy()

    def _spin(self, t, sigma):
        """``(s, s')`` with ``xi = A^-1 (mu - s e)``."""
        rotor = self.rotor
        if rotor is None:
            return np.zeros(np.shape(t)), np.zeros(np.shape(t))
        if rotor.mode == "torque":
            return sigma, rotor.torque_at(t)
        return rotor.inertia * rotor.angle.derivative(t), rotor.inertia * rotor.angle.second_derivative(t)

    def evaluate(self, t, mu, sigma=None) -> dict:
        """Everything at ``(t, mu, sigma)`` (batched over a leading axis): ``xi``, ``dmu``, ``dsigma``,
        ``multipliers``, ``energy``, ``sigma``, ``rotor_rate``, ``torque``, ``input_power``, ``loss_power``."""
        system = self.system
        mu = np.asarray(mu, dtype=np.float64)
        t = np.asarray(t, dtype=np.float64)
        s, ds = self._spin(t, sigma)
        s, ds = np.asarray(s)[..., None], np.asarray(ds)[..., None]
        xi = (mu - s * self._e) @ self._a_inverse
        forces = system.forces
        force = system.algebra.ad_star(xi, mu) + (total_force(forces, t, xi) if forces else 0.0)
        nu = system.constraint_matrix
        if nu.size:
            gram = nu @ self._a_inverse @ nu.T
            lam = np.linalg.solve(gram, -(nu @ self._a_inverse @ np.moveaxis(force - ds * self._e, -1, 0)))
            lam = np.moveaxis(lam, 0, -1)
            dmu = force + lam @ nu
        else:
            lam, dmu = np.zeros(xi.shape[:-1] + (0,)), force
        j_r = self.rotor.inertia if self.rotor is not None else 0.0
        along = xi @ self._e
        if self.torque_driven:
            sig, torque = s[..., 0], ds[..., 0]
        elif self.rotor is not None:
            sig = j_r * along + s[..., 0]
            torque = j_r * (((dmu - ds * self._e) @ self._a_inverse) @ self._e) + ds[..., 0]
        else:
            sig, torque = np.zeros(along.shape), np.zeros(along.shape)
        rate = sig / j_r - along if self.rotor is not None else np.zeros(along.shape)
        losses = [f for f in forces if isinstance(f, LinearDamping)]
        inputs = [f for f in forces if f.does_work and not isinstance(f, LinearDamping)]
        dot = np.einsum
        loss_power = -sum((dot("...i,...i->...", f(t, xi), xi) for f in losses), np.zeros(along.shape))
        input_power = torque * rate + sum((dot("...i,...i->...", f(t, xi), xi) for f in inputs), np.zeros(along.shape))
        energy = 0.5 * dot("...i,...i->...", xi @ self._reduced, xi) + (0.5 * sig**2 / j_r if j_r else 0.0)
        return {"xi": xi, "dmu": dmu, "dsigma": torque if self.torque_driven else None, "multipliers": lam,
                "energy": energy, "sigma": sig, "rotor_rate": rate, "torque": torque,
                "input_power": input_power, "loss_power": loss_power}

    def initial_momentum(self, xi0, rotor_rate0: float = 0.0) -> tuple[np.ndarray, float]:
        """``(mu0, sigma0)`` from the body velocity and (torque input) the rotor's relative rate at ``t = 0``."""
        xi0 = self.system.check_initial_velocity(xi0)
        if self.torque_driven:
            sigma0 = self.rotor.inertia * (float(xi0 @ self._e) + finite_float(rotor_rate0, "rotor_rate0"))
            return xi0 @ self._reduced + sigma0 * self._e, sigma0
        s, _ = self._spin(0.0, None)
        return xi0 @ np.linalg.inv(self._a_inverse) + float(s) * self._e, 0.0

    def simulate(self, xi0, t, *, rotor_rate0: float = 0.0, orientation0=None, position0=None,
                 method: str = "DOP853", rtol: float = 1e-10, atol: float = 1e-12,
                 balance_tolerance: float | None = 1e-6) -> DrivenRun:
        """Integrate from the body velocity ``xi0`` at ``t = 0`` (the grid may reach negative times).

        The work of the inputs and the dissipated energy are integrated with the motion; the run raises
        :class:`~hydrosleigh.errors.HydrosleighError` when the energy balance fails by more than
        ``balance_tolerance`` (relative to the energy scale; ``None`` skips the check).
        """
        t = time_grid(t)
        n = self.system.dim
        layout = StateLayout(self.system.algebra)
        mu0, sigma0 = self.initial_momentum(xi0, rotor_rate0)
        if layout.planar:
            orientation0 = 0.0 if orientation0 is None else finite_float(orientation0, "orientation0")
        else:
            orientation0 = np.eye(3) if orientation0 is None else np.asarray(orientation0, dtype=np.float64)
        position0 = (np.zeros(2 if layout.planar else 3) if position0 is None
                     else finite_vector(position0, "position0", 2 if layout.planar else 3))
        size = layout.size  # the state: the layout's (mu, orientation, position), then sigma
        y0 = np.concatenate([layout.pack(mu0, orientation0, position0), [sigma0]])

        def rhs(time, y):
            state = self.evaluate(time, y[:n], y[size])
            dsigma = state["dsigma"] if state["dsigma"] is not None else 0.0
            return (np.concatenate([layout.rhs(y[:size], state["dmu"], state["xi"]), [dsigma]]),
                    state["input_power"], state["loss_power"])

        states, work, dissipated = integrate_with_account(rhs, y0, t, method, rtol, atol)
        mu, orientation, position = layout.unpack(states[:, :size])
        state = self.evaluate(t, mu, states[:, size])
        trajectory = make_trajectory(
            t=t, xi=state["xi"], mu=mu, multipliers=state["multipliers"], orientation=orientation,
            position=position, energy=state["energy"], constraint_residual=self.system.constraint_residual(state["xi"]),
            method=method,
        )
        run = DrivenRun(trajectory=trajectory, initial_energy=float(self.evaluate(0.0, mu0, sigma0)["energy"]),
                        input_power=state["input_power"], loss_power=state["loss_power"], work=work,
                        dissipated=dissipated, rotor_momentum=state["sigma"], rotor_rate=state["rotor_rate"],
                        rotor_torque=state["torque"])
        run.check_balance(balance_tolerance)
        return run

