"""The driven planar hydrodynamic sleigh: an internal rotor, viscous losses and external forces.

The reduced equations in ``(omega, v1)`` are those of :mod:`hydrosleigh.kernels.drive` (derived there
from the forced EPS equations with the rotor's momentum; checked in the tests against the generic engine
of :mod:`hydrosleigh.models.rotor`, against a Lagrange--d'Alembert derivation of the classical rotor-driven
sleigh, and, without inputs, against the explicit solution of the free sleigh, eq. (20) of [1]).

For the classical sleigh without fluid (``Z = 0``, ``M = N = m``, ``L1 = m a``, ``L2 = 0``; ``a`` the
distance from the blade to the centre of mass along the blade) with the rotor torque ``tau`` as input and
losses ``-(c_omega omega, c_1 v1)`` they are

.. math:: (I_c + m a^2)\\,\\dot\\omega = -m a\\,v_1\\omega - c_\\omega\\omega - \\tau, \\qquad
          m\\dot v_1 = m a\\,\\omega^2 - c_1 v_1 ,

``I_c + m a^2 = J - J_r`` the body's inertia about the blade point without the rotor's axial part: the
dissipative rotor-driven Chaplygin sleigh studied by Fedonyuk and Tallapragada [2].

References
----------
.. [1] Yu. N. Fedorov and L. C. Garcia-Naranjo, "The hydrodynamic Chaplygin sleigh",
   J. Phys. A: Math. Theor. 43 (2010) 434013, arXiv:1004.4484.
.. [2] V. Fedonyuk and P. Tallapragada, "Sinusoidal control and limit cycle analysis of the dissipative
   Chaplygin sleigh", Nonlinear Dyn. 93 (2018) 835--846.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .. import _scipy as scipy  # scipy.integrate on first use
from .._validate import finite_float, time_grid
from ..eps import EPSSystem
from ..errors import HydrosleighError
from ..forces import ExternalForce, Force, GyroscopicForce, LinearDamping, as_force, total_force
from ..kernels.drive import balance_residuals, driven_sleigh_energy, driven_sleigh_jacobian, driven_sleigh_rhs
from ..sleigh.planar_inertia import PlanarInertia
from .laws import TimeLaw, as_time_law
from .rotor import DrivenRun, DrivenSystem, Rotor

__all__ = ["DrivenSleigh", "integrate_reduced", "period_means"]

_MEAN_KEYS = ("omega", "v1", "omega2", "omega_v1", "v1_2", "u", "u_omega", "f_omega", "f_1", "f_power")


def _damping(value) -> LinearDamping | None:
    if isinstance(value, LinearDamping):
        return value
    array = np.asarray(value, dtype=np.float64)
    if array.shape == (2,):
        array = np.append(array, 0.0)
    elif array.shape == (2, 2):
        array = np.pad(array, ((0, 1), (0, 1)))
    if not np.any(array):
        return None
    try:
        return LinearDamping(array)
    except HydrosleighError as exc:
        raise HydrosleighError(f"damping: {exc}") from None


def _constant(force) -> bool:
    return isinstance(force, ExternalForce) and force.times is None and not callable(force.value)


@dataclass(frozen=True, eq=False)
class DrivenSleigh:
    """The planar sleigh (locked total inertia ``inertia``) with a rotor, losses and external forces.

    Parameters
    ----------
    inertia : PlanarInertia or (3, 3) array
        The total inertia with the rotor locked (body, rotor as a rigid part, added fluid inertia).
    rotor_inertia : float
        The rotor's axial inertia ``J_r`` (positive when a law is given).
    torque, angle : TimeLaw, optional
        The motor torque on the rotor, or the rotor's angle relative to the body (at most one).
    damping : 2 or 3 numbers, a (2, 2) or (3, 3) matrix, or LinearDamping
        Linear viscous losses ``f = -C xi`` on ``(omega, v1[, v2])``; the v2-row only loads the blade.
    forces : sequence of Force
        Further body-frame forces ``f(t, xi)`` on se(2) (thrust, external torque).
    """

    inertia: PlanarInertia
    rotor_inertia: float = 0.0
    torque: TimeLaw | None = None
    angle: TimeLaw | None = None
    damping: object = (0.0, 0.0)
    forces: tuple = ()
    _losses: LinearDamping | None = field(init=False, repr=False)

    def __post_init__(self):
        if not isinstance(self.inertia, PlanarInertia):
            object.__setattr__(self, "inertia", PlanarInertia.from_matrix(self.inertia))
        j_r = finite_float(self.rotor_inertia, "rotor_inertia", nonnegative=True)
        object.__setattr__(self, "rotor_inertia", j_r)
        object.__setattr__(self, "torque", as_time_law(self.torque, "torque"))
        object.__setattr__(self, "angle", as_time_law(self.angle, "angle"))
        if (self.torque is not None or self.angle is not None) and j_r == 0.0:
            raise HydrosleighError("rotor_inertia must be positive when a torque or angle law is given")
        object.__setattr__(self, "_losses", _damping(self.damping))
        object.__setattr__(self, "forces", tuple(as_force(f, f"forces[{i}]") for i, f in enumerate(self.forces)))
        if self.rotor is not None:
            self.engine()  # validates the rotor (J_r below the locked J, angle law with derivatives)

    # -- the model ------------------------------------------------------------------------------------
    @property
    def rotor(self) -> Rotor | None:
        if self.rotor_inertia == 0.0:
            return None
        return Rotor(self.rotor_inertia, torque=self.torque, angle=self.angle)

    @property
    def effective_J(self) -> float:
        """``J_e``: ``J - J_r`` when the rotor's torque is the input (or the rotor is free), else ``J``."""
        return self.inertia.J - (self.rotor_inertia if self.angle is None else 0.0)

    @property
    def period(self) -> float | None:
        law = self.torque if self.torque is not None else self.angle
        return None if law is None else law.period

    @property
    def all_forces(self) -> tuple[Force, ...]:
        return ((self._losses,) if self._losses is not None else ()) + self.forces

    def input(self, t):
        """``u(t)``, the reaction of the rotor on the body: ``tau(t)`` or ``J_r theta''(t)``."""
        if self.torque is not None:
            return self.torque(t)
        if self.angle is not None:
            return self.rotor_inertia * self.angle.second_derivative(t)
        return np.zeros(np.shape(t))

    def body_forces(self, t, omega, v1):
        """``(f_omega, f_1)`` of the losses and external forces at ``xi = (omega, v1, 0)``."""
        c = self._losses.coefficients if self._losses is not None else np.zeros((3, 3))
        if isinstance(omega, float) and isinstance(v1, float) and all(map(_constant, self.forces)):
            f_omega, f_1 = -(c[0, 0] * omega + c[0, 1] * v1), -(c[1, 0] * omega + c[1, 1] * v1)
            for force in self.forces:
                f_omega, f_1 = f_omega + force.value[0], f_1 + force.value[1]
            return f_omega, f_1
        omega, v1 = np.asarray(omega, dtype=np.float64), np.asarray(v1, dtype=np.float64)
        f_omega, f_1 = -(c[0, 0] * omega + c[0, 1] * v1), -(c[1, 0] * omega + c[1, 1] * v1)
        if self.forces:
            xi = np.stack(np.broadcast_arrays(omega, v1, np.zeros_like(omega)), axis=-1)
            force = total_force(self.forces, t, xi)
            f_omega, f_1 = f_omega + force[..., 0], f_1 + force[..., 1]
        return f_omega, f_1

    def _force_jacobian(self, t, omega, v1) -> np.ndarray:
        """``d(f_omega, f_1)/d(omega, v1)``: exact for linear forces, central differences for callables."""
        jac = np.zeros((2, 2))
        for force in self.all_forces:
            if isinstance(force, LinearDamping):
                jac -= force.coefficients[:2, :2]
            elif isinstance(force, GyroscopicForce):
                jac += force.matrix[:2, :2]
            elif isinstance(force, ExternalForce) and not callable(force.value):
                continue
            else:
                for j, h in enumerate((1e-6 * max(1.0, abs(omega)), 1e-6 * max(1.0, abs(v1)))):
                    step = np.array([omega, v1, 0.0])
                    step[j] += h
                    up = force(t, step)
                    step[j] -= 2.0 * h
                    jac[:, j] += (up[:2] - force(t, step)[:2]) / (2.0 * h)
        return jac

    def reduced_rhs(self, t, omega, v1):
        """``(omega', v1')``: the reduced equations of :mod:`hydrosleigh.kernels.drive`."""
        I = self.inertia
        f_omega, f_1 = self.body_forces(t, omega, v1)
        return driven_sleigh_rhs(omega, v1, self.input(t), f_omega, f_1, self.effective_J, I.L1, I.L2, I.M, I.Z)

    def reduced_jacobian(self, t, omega: float, v1: float) -> np.ndarray:
        """The 2x2 Jacobian of :meth:`reduced_rhs` in ``(omega, v1)`` at one state."""
        I = self.inertia
        jf = self._force_jacobian(t, float(omega), float(v1))
        entries = driven_sleigh_jacobian(omega, v1, jf[0, 0], jf[0, 1], jf[1, 0], jf[1, 1], self.effective_J,
                                         I.L1, I.L2, I.M, I.Z)
        return np.array(entries, dtype=np.float64).reshape(2, 2)

    def energy(self, omega, v1):
        """``H_e``: the energy of the body and the fluid without the rotor's spin."""
        return driven_sleigh_energy(np.asarray(omega), np.asarray(v1), self.effective_J, self.inertia.L2,
                                    self.inertia.M)

    def engine(self) -> DrivenSystem:
        """The generic forced EPS system with the rotor (:class:`~hydrosleigh.models.rotor.DrivenSystem`)."""
        return DrivenSystem(EPSSystem.planar_sleigh(self.inertia.matrix).with_forces(*self.all_forces), self.rotor)

    # -- motion ---------------------------------------------------------------------------------------
    def trajectory(self, omega0, v10, t, phi0=0.0, x0=0.0, y0=0.0, rotor_rate0=0.0, **options) -> DrivenRun:
        """The motion from ``(omega0, v10)`` at ``t = 0`` by the generic engine, with the energy account.

        ``rotor_rate0`` is the rotor's rate relative to the body at ``t = 0`` (torque input only);
        ``options`` go to :meth:`DrivenSystem.simulate`.
        """
        xi0 = [finite_float(omega0, "omega0"), finite_float(v10, "v10"), 0.0]
        return self.engine().simulate(xi0, t, rotor_rate0=rotor_rate0, orientation0=finite_float(phi0, "phi0"),
                                      position0=[finite_float(x0, "x0"), finite_float(y0, "y0")], **options)

    def reduced_solution(self, omega0, v10, t, t0: float = 0.0, rtol: float = 1e-11, atol: float = 1e-13):
        """``(omega, v1)`` at the times ``t >= t0`` from ``(omega0, v10)`` at ``t0`` (reduced equations)."""
        return integrate_reduced(self, omega0, v10, t, t0, rtol, atol)

    def orbit_means(self, omega0, v10, period, t0: float = 0.0, rtol: float = 1e-12, atol: float = 1e-14) -> dict:
        """Averages over ``[t0, t0 + period]`` along the orbit from ``(omega0, v10)``, by quadrature with the
        motion: ``omega, v1, omega2, omega_v1, v1_2, u, u_omega, f_omega, f_1, f_power`` and the end state
        ``end`` (the start again on a periodic orbit)."""

        def rhs(time, omega, v1):
            u = float(self.input(time))
            f_omega, f_1 = (float(f) for f in self.body_forces(time, omega, v1))
            I = self.inertia
            d = driven_sleigh_rhs(omega, v1, u, f_omega, f_1, self.effective_J, I.L1, I.L2, I.M, I.Z)
            return [d[0], d[1], omega, v1, omega * omega, omega * v1, v1 * v1, u, u * omega, f_omega, f_1,
                    f_omega * omega + f_1 * v1]

        return period_means(rhs, _MEAN_KEYS, omega0, v10, period, t0, rtol, atol)

    def balance_laws(self, means: dict) -> dict:
        """The residuals of the exact balance laws on a periodic orbit (:func:`~hydrosleigh.kernels.drive.
        balance_residuals`), from :meth:`orbit_means`."""
        return balance_residuals(means, self.inertia.L1, self.inertia.Z)


def integrate_reduced(model, omega0, v10, t, t0: float = 0.0, rtol: float = 1e-11, atol: float = 1e-13):
    """``(omega, v1)`` at the times ``t >= t0`` of ``model.reduced_rhs`` from ``(omega0, v10)`` at ``t0``."""
    t = time_grid(t)
    if t[0] < t0:
        raise HydrosleighError("t must not start before t0")

    def rhs(time, y):
        return np.array(model.reduced_rhs(time, y[0], y[1]), dtype=np.float64)

    sol = scipy.integrate.solve_ivp(rhs, (t0, float(t[-1])), [float(omega0), float(v10)], method="DOP853",
                                    t_eval=t, rtol=rtol, atol=atol)
    if sol.status != 0:
        raise HydrosleighError(f"integration failed: {sol.message}")
    return sol.y[0], sol.y[1]


def period_means(rhs, keys, omega0, v10, period, t0: float = 0.0, rtol: float = 1e-12, atol: float = 1e-14) -> dict:
    """Averages over ``[t0, t0 + period]`` of integrands along the orbit from ``(omega0, v10)`` at ``t0``.

    .. math:: \\langle g_k\\rangle = \\frac1T\\int_{t_0}^{t_0 + T} g_k(t, \\omega, v_1)\\,\\mathrm dt,

    integrated with the motion (DOP853): ``rhs(time, omega, v1)`` returns ``omega', v1'`` followed by one
    integrand per name of ``keys``. Returns ``{key: mean}`` and ``end``, the state at ``t0 + period``.
    """
    period = finite_float(period, "period", positive=True)

    def augmented(time, y):
        return rhs(time, y[0], y[1])

    y0 = np.zeros(2 + len(keys))
    y0[:2] = omega0, v10
    sol = scipy.integrate.solve_ivp(augmented, (t0, t0 + period), y0, method="DOP853", rtol=rtol, atol=atol)
    if sol.status != 0:
        raise HydrosleighError(f"integration failed: {sol.message}")
    end = sol.y[:, -1]
    means = {key: float(value) / period for key, value in zip(keys, end[2:], strict=True)}
    means["end"] = (float(end[0]), float(end[1]))
    return means
