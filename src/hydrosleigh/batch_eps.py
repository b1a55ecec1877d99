"""Many EPS systems integrated at once: a DOP853 vectorised over the batch, with per-system steps.

The equations are those of :class:`hydrosleigh.eps.EPSSystem` (eq. (10) of [1]_) with the
reconstruction ``g^-1 g' = hat(xi)`` (eqs. (1) and (8) of [1]_), computed by the systems' own
:class:`~hydrosleigh.eps.EPSOperators` stacked along a leading axis, and the states packed by
:class:`~hydrosleigh.lie.state.StateLayout` as in :func:`hydrosleigh.simulate.integrate`. This module is
only the stepping loop.

Every system keeps its own time, step size and error control -- the Dormand--Prince 8(5,3) step of
:mod:`hydrosleigh._dop853` [2]_ with the error norm, step-size rule and 7th-order dense output of
``solve_ivp(method="DOP853")`` -- so the tolerance means per system what it means for
:func:`hydrosleigh.simulate.integrate`; only the arithmetic is shared, one NumPy call for all systems of
the batch. With ``project=True`` (the default) each accepted step and each output sample is projected as
in ``integrate(project=True)``: the momentum onto the constraint subspace and (for conservative systems)
the initial energy level, the rotation onto SO(3). Linear forces (:class:`~hydrosleigh.forces.GyroscopicForce`,
:class:`~hydrosleigh.forces.LinearDamping`) are stacked with the operators; other forces are refused.

References
----------
.. [1] Yu. N. Fedorov and L. C. Garcia-Naranjo, "The hydrodynamic Chaplygin sleigh",
   J. Phys. A: Math. Theor. 43 (2010) 434013, arXiv:1004.4484.
.. [2] E. Hairer, S. P. Norsett and G. Wanner, Solving Ordinary Differential Equations I: Nonstiff Problems,
   2nd ed., Springer 1993, sections II.4-II.6.
"""

from __future__ import annotations

import numpy as np

from . import _dop853 as dop
from ._types import TrajectoryBatch, make_trajectory_batch
from ._validate import checked_options, finite_array, finite_float, time_grid
from .eps import EPSOperators, EPSSystem, linear_force_matrix
from .errors import ConstraintError, HydrosleighError
from .lie.state import StateLayout
from .simulate import initial_configuration

__all__ = ["integrate_many", "BatchEPSResult"]

#: The results of :func:`integrate_many`: a planar or spatial :class:`~hydrosleigh._types.TrajectoryBatch`.
BatchEPSResult = TrajectoryBatch


class _Stack:
    """A batch of systems in one loop: the stacked operators, the state layout and the right-hand side."""

    def __init__(self, operators: EPSOperators, layout: StateLayout):
        self.operators = operators
        self.layout = layout

    def take(self, rows: np.ndarray) -> _Stack:
        """The systems ``rows`` (sorted distinct indices, as ``flatnonzero`` gives): all of them is ``self``."""
        if rows.size == self.operators.inertia.shape[0]:
            return self
        return _Stack(self.operators.take(rows), self.layout)

    def rhs(self, y):
        """``y' = (mu', g')`` for states ``(b, size)``."""
        mu = y[:, :self.layout.dim]
        xi = self.operators.velocity(mu)
        return self.layout.rhs(y, self.operators.rate(mu, self.operators.linear_force(xi)), xi)

    def project(self, y, energy0):
        """Constraint subspace (closest in the kinetic metric), energy level (NaN: none), R onto SO(3)."""
        return self.layout.with_momentum(y, self.operators.project(y[:, :self.layout.dim], energy0))

    def project_samples(self, states, energy0):
        """:meth:`project` for the samples ``(B, m, size)`` of every system at once."""
        mu = self.operators.per_sample().project(states[..., :self.layout.dim], energy0[:, None])
        return self.layout.with_momentum(states, mu)


@checked_options
def integrate_many(systems, xi0, t, *, orientation0=None, position0=None, rtol: float = 1e-10,
                   atol: float = 1e-12, project: bool = True, max_steps: int = 1_000_000) -> TrajectoryBatch:
    """Integrate ``B`` EPS systems at once from their body velocities at ``t = 0``.

    Parameters
    ----------
    systems : sequence of EPSSystem
        Validated systems (their constructors check inertia and constraints); all on one algebra with
        the same number of constraints; forces only of the linear kinds (gyroscopic, linear damping).
    xi0 : (B, dim) array
        Initial body velocities; each is checked against its constraints.
    t : (m,) array
        Strictly increasing output times shared by all systems (negative times integrate backwards).
    orientation0, position0 : optional, (B,) / (B, 3, 3) and (B, 2 | 3) arrays
        Initial configurations (identity and origin by default); rotations must be rotation matrices.
    rtol, atol : float
        Per-system tolerances, as for ``solve_ivp(method="DOP853")``.
    project : bool
        Project after each step and at each sample (constraint, energy, SO(3)).
    max_steps : int
        Bound on the steps of the loop in each direction of time.

    Returns
    -------
    TrajectoryBatch
        The fields of a single trajectory with the system index first, and ``steps`` ``(B,)``.
    """
    try:
        systems = list(systems)
    except TypeError:
        systems = []
    if not systems or not all(isinstance(s, EPSSystem) for s in systems):
        raise HydrosleighError("systems must be a non-empty sequence of EPSSystem")
    kinds = {(s.algebra.name, len(s.constraints)) for s in systems}
    if len(kinds) != 1:
        raise HydrosleighError(f"systems must share one algebra and one number of constraints, got {sorted(kinds)}")
    rtol, atol = finite_float(rtol, "rtol", positive=True), finite_float(atol, "atol", positive=True)
    if not isinstance(project, bool | np.bool_):
        raise HydrosleighError(f"project must be True or False, got {project!r}")
    if isinstance(max_steps, bool) or not isinstance(max_steps, int | np.integer) or max_steps < 1:
        raise HydrosleighError(f"max_steps must be a positive integer, got {max_steps!r}")
    t = time_grid(t)
    n, layout = len(systems), StateLayout(systems[0].algebra)
    xi0 = finite_array(xi0, "xi0")
    if xi0.shape != (n, layout.dim):
        raise HydrosleighError(f"xi0 must have shape ({n}, {layout.dim}), got {xi0.shape}")
    for i, (system, xi) in enumerate(zip(systems, xi0, strict=True)):
        try:
            system.check_initial_velocity(xi)
        except HydrosleighError as exc:
            raise ConstraintError(f"xi0[{i}]: {exc}") from None
    forces = []
    for i, system in enumerate(systems):
        try:
            forces.append(linear_force_matrix(system.forces, layout.dim))
        except HydrosleighError as exc:
            raise HydrosleighError(f"systems[{i}]: {exc}") from None
    stack = _Stack(EPSOperators.stack([s.operators for s in systems], forces), layout)
    orientation0, position0 = initial_configuration(layout, orientation0, position0, (n,))
    y0 = layout.pack(stack.operators.momentum(xi0), orientation0, position0)
    energy0 = np.where([s.conservative for s in systems], stack.operators.energy(y0[:, :layout.dim]), np.nan)
    options = dict(rtol=rtol, atol=atol, energy0=energy0 if project else None, max_steps=int(max_steps))
    forward, steps_f = _integrate_one_way(stack, y0, t[t > 0.0], **options)
    backward, steps_b = _integrate_one_way(stack, y0, t[t < 0.0][::-1], **options)
    at_zero = y0[:, None, :] if np.any(t == 0.0) else np.empty((n, 0, layout.size))
    states = np.concatenate([backward[:, ::-1], at_zero, forward], axis=1)
    return _result(stack, t, states, steps_f + steps_b)


def _result(stack: _Stack, t, states, steps) -> TrajectoryBatch:
    ops = stack.operators.per_sample()
    mu, orientation, position = stack.layout.unpack(states)
    xi = ops.velocity(mu)
    unconstrained = stack.layout.algebra.ad_star(xi, mu)
    linear = ops.linear_force(xi)
    return make_trajectory_batch(
        t=t, xi=xi, mu=mu, multipliers=ops.multipliers(unconstrained if linear is None else unconstrained + linear),
        orientation=orientation, position=position, energy=ops.energy(mu),
        constraint_residual=ops.constraint_residual(xi), method="DOP853-batch", steps=steps,
    )


def _integrate_one_way(stack, y0, targets, *, rtol, atol, energy0, max_steps):
    """States ``(B, len(targets), size)`` at ``targets`` (sorted away from 0, one sign) from ``t = 0``."""
    n = y0.shape[0]
    out = np.empty((n, targets.size, y0.shape[1]))
    steps = np.zeros(n, dtype=np.int64)
    if targets.size == 0:
        return out, steps
    direction = float(np.sign(targets[-1]))
    t_end = float(targets[-1])
    project = (lambda s, rows, y: s.project(y, energy0[rows])) if energy0 is not None else None
    y = y0.copy()
    f = stack.rhs(y)
    t_now = np.zeros(n)
    h_abs = dop.initial_step(stack.rhs, y, f, direction, abs(t_end), rtol, atol)
    filled = np.zeros(n, dtype=np.int64)
    rejected = np.zeros(n, dtype=bool)
    active = np.arange(n)
    for _ in range(max_steps):
        if active.size == 0:
            return (out if project is None else stack.project_samples(out, energy0)), steps
        sub = stack.take(active)
        t_a = t_now[active]
        min_step = 10.0 * np.abs(np.nextafter(t_a, direction * np.inf) - t_a)
        h_a = np.maximum(h_abs[active], min_step)
        t_new = t_a + direction * h_a
        t_new = np.where(direction * (t_new - t_end) > 0.0, t_end, t_new)
        h = t_new - t_a
        K, y_new = dop.step(sub.rhs, y[active], f[active], h)
        scale = atol + np.maximum(np.abs(y[active]), np.abs(y_new)) * rtol
        error = dop.error_norm(K, h, scale)
        ok = error < 1.0
        factor = _step_factor(error, ok, rejected[active])
        h_abs[active] = np.abs(h) * factor
        rejected[active] = ~ok
        if np.any(~ok & (np.abs(h) * factor < min_step)):
            i = int(active[np.argmax(~ok & (np.abs(h) * factor < min_step))])
            raise HydrosleighError(f"integration failed for system {i}: required step size is less than spacing "
                                   "between numbers")
        acc = np.flatnonzero(ok)
        if acc.size:
            rows, accepted = active[acc], sub.take(acc)
            _emit(accepted, rows, K[:, acc], y[rows], y_new[acc], t_a[acc], h[acc], targets, filled, out,
                  direction)
            y_acc = y_new[acc]
            if project is not None:
                y_acc = project(accepted, rows, y_acc)
                f[rows] = accepted.rhs(y_acc)
            else:
                f[rows] = K[dop.N_STAGES, acc]
            y[rows] = y_acc
            t_now[rows] = t_new[acc]
            steps[rows] += 1
        active = np.flatnonzero(filled < targets.size)
    raise HydrosleighError(f"integration did not finish within max_steps={max_steps}")


def _step_factor(error, ok, rejected):
    """The step-size factor of [2]_ (section II.4), no growth right after a rejection."""
    positive = np.where(error > 0.0, error, 1.0)
    factor = np.where(error == 0.0, dop.MAX_FACTOR,
                      np.minimum(dop.MAX_FACTOR, dop.SAFETY * positive ** dop.ERROR_EXPONENT))
    factor = np.where(ok & rejected, np.minimum(1.0, factor), factor)
    return np.where(ok, factor, np.maximum(dop.MIN_FACTOR, dop.SAFETY * positive ** dop.ERROR_EXPONENT))


def _emit(sub, rows, K, y_old, y_new, t_old, h, targets, filled, out, direction):
    """Write the samples that fall inside the accepted steps ``(t_old, t_old + h]`` (dense output; the
    samples are projected all at once at the end)."""
    t_new = t_old + h
    pending = filled[rows] < targets.size
    inside = pending & (direction * (targets[np.minimum(filled[rows], targets.size - 1)] - t_new) <= 0.0)
    pick = np.flatnonzero(inside)
    if pick.size == 0:
        return
    F = dop.dense_coefficients(sub.take(pick).rhs, K[:, pick], y_old[pick], y_new[pick], h[pick])
    r, y0, t0, hp, t1 = rows[pick], y_old[pick], t_old[pick], h[pick], t_new[pick]
    while r.size:
        values = dop.interpolate(F, y0, (targets[filled[r]] - t0) / hp)
        out[r, filled[r]] = values
        filled[r] += 1
        more = filled[r] < targets.size
        more[more] = direction * (targets[filled[r][more]] - t1[more]) <= 0.0
        keep = np.flatnonzero(more)
        if keep.size < r.size:
            F, r, y0, t0, hp, t1 = F[:, keep], r[keep], y0[keep], t0[keep], hp[keep], t1[keep]
