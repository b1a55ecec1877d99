"""The numerical integration of EPS systems with reconstruction.

The momentum equations of :class:`~hydrosleigh.eps.EPSSystem` are integrated together with the
reconstruction ``g^-1 g' = hat(xi)`` (eq. (1) of [1]_; in the plane eq. (8)) by one of SciPy's
step-by-step solvers. Initial data are given at ``t = 0``; a time grid may extend to negative times,
which are reached by integrating backwards. The state packing is :class:`hydrosleigh.lie.state.StateLayout`,
shared with the batch integrator :mod:`hydrosleigh.batch_eps`.

References
----------
.. [1] Yu. N. Fedorov and L. C. Garcia-Naranjo, "The hydrodynamic Chaplygin sleigh",
   J. Phys. A: Math. Theor. 43 (2010) 434013, arXiv:1004.4484.
"""

from __future__ import annotations

import numpy as np

from ._types import Trajectory, make_trajectory
from ._validate import checked_options, finite_array, finite_float, rotation_matrix, time_grid
from .errors import HydrosleighError
from .lie import se3
from .lie.state import StateLayout

__all__ = ["integrate", "INTEGRATORS", "initial_configuration"]

_PROJECTABLE = ("RK23", "RK45", "DOP853")
INTEGRATORS = ("RK23", "RK45", "DOP853", "Radau", "BDF", "LSODA")


def _integrator(integrator, method) -> str:
    """The integrator's name from ``integrator`` or its former name ``method`` (not both)."""
    if integrator is not None and method is not None:
        raise HydrosleighError(f"give integrator or method (its former name), not both: {integrator!r}, {method!r}")
    name, word = (integrator, "integrator") if method is None else (method, "method")
    name = "DOP853" if name is None else name
    if not isinstance(name, str) or name not in INTEGRATORS:
        raise HydrosleighError(f"{word} must be one of {', '.join(INTEGRATORS)}, got {name!r}")
    return name


def initial_configuration(layout: StateLayout, orientation0, position0, leading: tuple = ()):
    """Validated initial orientations and positions (identity and origin when ``None``), with the
    systems' leading shape ``leading``: angles ``leading`` or rotations ``leading + (3, 3)``, positions
    ``leading + (2 | 3,)``."""
    planar = layout.planar
    if orientation0 is None:
        orientation0 = np.zeros(leading) if planar else np.broadcast_to(np.eye(3), leading + (3, 3))
    elif planar:
        orientation0 = finite_array(orientation0, "orientation0", leading)
    else:
        orientation0 = se3.nearest_rotation(rotation_matrix(orientation0, "orientation0", leading=leading))
    if position0 is None:
        position0 = np.zeros(leading + (2 if planar else 3,))
    else:
        position0 = finite_array(position0, "position0", leading + (2 if planar else 3,))
    return orientation0, position0


def _integrate_one_way(rhs, y0, targets, integrator, rtol, atol, project, max_steps):
    """States at ``targets`` (sorted away from 0, all of one sign) integrating from ``t = 0``.

    SciPy's solver is stepped here (as ``solve_ivp`` does) so that ``project`` can act after each step and
    the step count is bounded: a time grid far beyond what ``max_steps`` can reach is refused early (the
    rate measured over the first steps predicts the total) instead of running for hours.
    """
    if targets.size == 0:
        return np.empty((0, y0.size))
    t_end = float(targets[-1])
    import scipy.integrate  # imported when first used: `import hydrosleigh` stays free of it

    solver = getattr(scipy.integrate, integrator)(rhs, 0.0, y0, t_end, rtol=rtol, atol=atol)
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


@checked_options
def integrate(
    system,
    xi0,
    t,
    *,
    orientation0=None,
    position0=None,
    integrator: str | None = None,
    rtol: float = 1e-10,
    atol: float = 1e-12,
    project: bool = False,
    max_steps: int = 500_000,
    method: str | None = None,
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
    integrator : {"DOP853", "RK23", "RK45", "Radau", "BDF", "LSODA"}
        SciPy's integrator (see :data:`INTEGRATORS`); DOP853 by default. The trajectory's ``method`` is its
        name.
    rtol, atol : float
        Its relative and absolute tolerances (positive).
    project : bool
        After each step, project the momentum back onto the constraint subspace and the initial energy
        level (explicit Runge--Kutta methods only), and the rotation back onto SO(3). With forces that do
        work (``system.conservative`` false) the energy is not conserved and only the constraint and the
        rotation are projected.
    max_steps : int
        Bound on the steps in each direction of time; a grid that would need more is refused early.
    method : str, optional
        The former name of ``integrator`` (scenario files call it ``[integration] method``); give one of
        the two. (``PlanarSleigh.trajectory``'s ``method`` chooses exact or numeric; its ``integrator``
        option comes here.)

    Raises
    ------
    HydrosleighError
        For bad input, naming the argument (unknown options included), and when the integration fails.
    """
    integrator = _integrator(integrator, method)
    if not isinstance(project, bool | np.bool_):
        raise HydrosleighError(f"project must be True or False, got {project!r}")
    if project and integrator not in _PROJECTABLE:
        raise HydrosleighError(f"project=True needs an explicit Runge-Kutta integrator ({', '.join(_PROJECTABLE)})")
    rtol = finite_float(rtol, "rtol", positive=True)
    atol = finite_float(atol, "atol", positive=True)
    if isinstance(max_steps, bool) or not isinstance(max_steps, int | np.integer) or max_steps < 1:
        raise HydrosleighError(f"max_steps must be a positive integer, got {max_steps!r}")
    t = time_grid(t)
    xi0 = system.check_initial_velocity(xi0)
    layout = StateLayout(system.algebra)
    orientation0, position0 = initial_configuration(layout, orientation0, position0)
    mu0 = system.momentum(xi0)
    y0 = layout.pack(mu0, orientation0, position0)
    energy0 = float(system.energy(mu0)) if system.conservative else None
    dim = system.dim

    def rhs(time, y):
        mu = y[:dim]
        return layout.rhs(y, system.vector_field(mu, time), system.velocity(mu))

    projector = None
    if project:

        def projector(y):
            return layout.with_momentum(y, system.project(y[:dim], energy0))

    forward = _integrate_one_way(rhs, y0, t[t > 0.0], integrator, rtol, atol, projector, int(max_steps))
    backward = _integrate_one_way(rhs, y0, t[t < 0.0][::-1], integrator, rtol, atol, projector, int(max_steps))[::-1]
    at_zero = y0[None, :] if np.any(t == 0.0) else np.empty((0, y0.size))
    mu, orientation, position = layout.unpack(np.concatenate([backward, at_zero, forward]))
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
        method=integrator,
    )
