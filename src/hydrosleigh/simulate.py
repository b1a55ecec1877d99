"""The numerical integration of EPS systems with reconstruction.

The momentum equations of :class:`~hydrosleigh.eps.EPSSystem` are integrated together with the
reconstruction ``g^-1 g' = hat(xi)`` (eq. E:Reconstruction_Equations; in the plane
eq. E:Reconstruction_Equations_2D) by SciPy's ``solve_ivp`` or one of its step-by-step solvers.
Initial data are given at ``t = 0``; a time grid may extend to negative times, which are reached by
integrating backwards.
"""

from __future__ import annotations

import numpy as np
import scipy.integrate

from ._types import Trajectory, make_trajectory
from ._validate import finite_float, time_grid
from .errors import HydrosleighError
from .lie import se2, se3

_PROJECTABLE = ("RK23", "RK45", "DOP853")
_METHODS = ("RK23", "RK45", "DOP853", "Radau", "BDF", "LSODA")


def _state_layout(system):
    """Pack/unpack helpers for the ODE state ``(mu, configuration)``."""
    dim = system.dim
    if system.algebra.name == "se2":

        def rhs(t, y):
            mu = y[:3]
            xi = system.velocity(mu)
            return np.concatenate([system.vector_field(mu, t), se2.reconstruction_rhs(y[3:6], xi)])

        def initial(mu0, orientation0, position0):
            return np.concatenate([mu0, [orientation0], position0])

        def split(states):
            return states[:, :3], states[:, 3], states[:, 4:6]

        def tidy(y):
            return y

        return rhs, initial, split, tidy

    def rhs(t, y):
        mu = y[:dim]
        xi = system.velocity(mu)
        rotation = y[6:15].reshape(3, 3)
        d_rotation, d_position = se3.reconstruction_rhs(rotation, xi)
        return np.concatenate([system.vector_field(mu, t), d_rotation.ravel(), d_position])

    def initial(mu0, orientation0, position0):
        return np.concatenate([mu0, np.asarray(orientation0, dtype=np.float64).ravel(), position0])

    def split(states):
        return states[:, :6], states[:, 6:15].reshape(-1, 3, 3), states[:, 15:18]

    def tidy(y):
        # nearest rotation matrix (polar decomposition) keeps R in SO(3) when projecting
        u, _, vt = np.linalg.svd(y[6:15].reshape(3, 3))
        y = y.copy()
        y[6:15] = (u @ vt).ravel()
        return y

    return rhs, initial, split, tidy


def _integrate_one_way(rhs, y0, targets, method, rtol, atol, project, max_steps):
    """States at ``targets`` (sorted away from 0, all of one sign) integrating from ``t = 0``.

    SciPy's solver is stepped here (as ``solve_ivp`` does) so that ``project`` can act after each step and
    the step count is bounded: a time grid far beyond what ``max_steps`` can reach is refused early (the
    rate measured over the first steps predicts the total) instead of running for hours.
    """
    if targets.size == 0:
        return np.empty((0, y0.size))
    t_end = float(targets[-1])
    solver = getattr(scipy.integrate, method)(rhs, 0.0, y0, t_end, rtol=rtol, atol=atol)
    out = np.empty((targets.size, y0.size))
    filled = steps = 0
    direction = np.sign(t_end)
    while filled < targets.size:
        message = solver.step()
        steps += 1
        if solver.status == "failed":
            raise HydrosleighError(f"integration failed: {message}")
        _check_step_budget(steps, solver.t, t_end, max_steps)
        interpolant = solver.dense_output()
        while filled < targets.size and direction * (targets[filled] - solver.t) <= 0.0:
            state = interpolant(targets[filled])
            out[filled] = state if project is None else project(state)
            filled += 1
        if project is not None:
            solver.y = project(solver.y)
            solver.f = rhs(solver.t, solver.y)
    return out


def _check_step_budget(steps: int, t_now: float, t_end: float, max_steps: int) -> None:
    predicted = steps * abs(t_end / t_now) if t_now != 0.0 else np.inf
    if steps > max_steps or (steps >= min(1000, max_steps) and predicted > max_steps):
        raise HydrosleighError(
            f"t: reaching t = {t_end:g} needs about {predicted:.3g} steps, more than max_steps = {max_steps} "
            "(shorten the time grid, loosen rtol/atol, or raise max_steps)"
        )


def integrate(
    system,
    xi0,
    t,
    *,
    orientation0=None,
    position0=None,
    method: str = "DOP853",
    rtol: float = 1e-10,
    atol: float = 1e-12,
    project: bool = False,
    max_steps: int = 500_000,
) -> Trajectory:
    """Integrate an :class:`~hydrosleigh.eps.EPSSystem` from the body velocity ``xi0`` at ``t = 0``.

    Parameters
    ----------
    system : EPSSystem
    xi0 : (dim,) array
        Initial body velocity; one that violates the constraints is rejected with its residual.
    t : (N,) array
        Strictly increasing output times; negative times are reached by integrating backwards.
    orientation0, position0
        Initial configuration: ``phi0`` and ``(x0, y0)`` in the plane, a 3x3 rotation and ``x0`` in space
        (identity/zero by default).
    method, rtol, atol
        SciPy ``solve_ivp`` method and tolerances.
    project : bool
        After each step, project the momentum back onto the constraint subspace and the initial energy
        level (explicit Runge--Kutta methods only), and the rotation back onto SO(3). With forces that do
        work (``system.conservative`` false) the energy is not conserved and only the constraint and the
        rotation are projected.
    max_steps : int
        Bound on the steps in each direction of time; a grid that would need more is refused early.
    """
    if method not in _METHODS:
        raise HydrosleighError(f"method must be one of {', '.join(_METHODS)}, got {method!r}")
    if project and method not in _PROJECTABLE:
        raise HydrosleighError(f"project=True needs an explicit Runge-Kutta method ({', '.join(_PROJECTABLE)})")
    rtol = finite_float(rtol, "rtol", positive=True)
    atol = finite_float(atol, "atol", positive=True)
    t = time_grid(t)
    xi0 = system.check_initial_velocity(xi0)
    planar = system.algebra.name == "se2"
    if orientation0 is None:
        orientation0 = 0.0 if planar else np.eye(3)
    if position0 is None:
        position0 = np.zeros(2 if planar else 3)
    rhs, initial, split, tidy = _state_layout(system)
    mu0 = system.momentum(xi0)
    y0 = initial(mu0, orientation0, np.asarray(position0, dtype=np.float64))
    energy0 = float(system.energy(mu0))
    dim = system.dim
    conservative = system.conservative
    projector = None
    if project:

        def projector(y):
            y = tidy(y)
            y[:dim] = system.project(y[:dim], energy0 if conservative else None)
            return y

    if isinstance(max_steps, bool) or not isinstance(max_steps, int | np.integer) or max_steps < 1:
        raise HydrosleighError(f"max_steps must be a positive integer, got {max_steps!r}")
    forward = _integrate_one_way(rhs, y0, t[t > 0.0], method, rtol, atol, projector, int(max_steps))
    backward = _integrate_one_way(rhs, y0, t[t < 0.0][::-1], method, rtol, atol, projector, int(max_steps))[::-1]
    at_zero = y0[None, :] if np.any(t == 0.0) else np.empty((0, y0.size))
    states = np.concatenate([backward, at_zero, forward])
    mu, orientation, position = split(states)
    xi = system.velocity(mu)
    return make_trajectory(
        t=t,
        xi=xi,
        mu=mu,
        multipliers=system.multipliers(mu, t),
        orientation=orientation,
        position=position,
        energy=system.energy(mu),
        constraint_residual=system.constraint_residual(xi),
        method=method,
    )
