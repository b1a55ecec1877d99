"""Many EPS systems integrated at once: a DOP853 vectorised over the batch, with per-system steps.

The equations are those of :class:`hydrosleigh.eps.EPSSystem` (eq. E:Euler-Poincare-Suslov of the
reference paper) with the reconstruction ``g^-1 g' = hat(xi)`` (eqs. E:Reconstruction_Equations and
E:Reconstruction_Equations_2D), the multipliers from ``(N I^-1 N^T) lambda = -N I^-1 ad*_xi mu``.

Every system keeps its own time, step size and error control -- the same Dormand--Prince 8(5,3) step,
error norm, step-size rule and 7th-order dense output as SciPy's ``DOP853`` (whose coefficient table it
reuses) -- so the tolerance means per system what it means for :func:`hydrosleigh.simulate.integrate`;
only the arithmetic is shared, one NumPy call for all systems of the batch. With ``project=True`` (the
default) each accepted step and each output sample is projected as in ``integrate(project=True)``:
the momentum onto the constraint subspace and the initial energy level, the rotation onto SO(3).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.integrate._ivp import dop853_coefficients as _dop  # the DOP853 tableau SciPy itself uses

from ._types import Trajectory, make_trajectory
from ._validate import finite_float, time_grid
from .errors import ConstraintError, HydrosleighError
from .lie import se2, se3

_STAGES = _dop.N_STAGES
_A, _B, _C = _dop.A[:_STAGES, :_STAGES], _dop.B, _dop.C[:_STAGES]
_A_EXTRA, _C_EXTRA = _dop.A[_STAGES + 1:], _dop.C[_STAGES + 1:]
_E3, _E5, _D = _dop.E3, _dop.E5, _dop.D
SAFETY, MIN_FACTOR, MAX_FACTOR = 0.9, 0.2, 10.0  # as scipy.integrate's Runge--Kutta solvers
_EXPONENT = -1.0 / 8.0  # error estimator of order 7


_SKEW = se3.skew(np.eye(3)).transpose(1, 2, 0)  # _SKEW[l, j, m] = hat(e_m)[l, j]


def _quadratic_field(algebra, inverse, nu, gram_inverse) -> np.ndarray:
    """The EPS vector field as a quadratic form, ``mu'_i = Q_ilk mu_l mu_k`` per system ``(B, d, d, d)``.

    ``ad*_xi mu = C_ijk xi_j mu_k`` (structure constants from ``algebra.ad_star`` on the basis), with
    ``xi = I^-1 mu``; the multipliers make ``mu' = P ad*_xi mu`` with the projector
    ``P = 1 - N^T (N I^-1 N^T)^-1 N I^-1`` (eq. E:Euler-Poincare-Suslov).
    """
    dim = inverse.shape[1]
    basis = np.eye(dim)
    structure = np.stack([np.stack([algebra.ad_star(basis[j], basis[k]) for k in range(dim)], axis=1)
                          for j in range(dim)], axis=1)  # (i, j, k)
    projector = np.eye(dim) - np.einsum("bai,bac,bcd,bdj->bij", nu, gram_inverse, nu, inverse)
    return np.einsum("bim,mjk,bjl->bilk", projector, structure, inverse)


@dataclass(frozen=True, eq=False)
class BatchEPSResult:
    """Samples of ``B`` motions on a shared time grid; arrays carry the system index first.

    ``mu``, ``xi`` ``(B, m, dim)``; ``orientation`` ``(B, m)`` (se(2) angles) or ``(B, m, 3, 3)``;
    ``position`` ``(B, m, 2 | 3)``; ``energy`` ``(B, m)``; ``constraint_residual`` and ``multipliers``
    ``(B, m, n_constraints)``; ``steps`` ``(B,)`` accepted steps per system.
    """

    t: np.ndarray
    mu: np.ndarray
    xi: np.ndarray
    multipliers: np.ndarray
    orientation: np.ndarray
    position: np.ndarray
    energy: np.ndarray
    constraint_residual: np.ndarray
    steps: np.ndarray
    method: str = "DOP853-batch"

    def __len__(self) -> int:
        return self.mu.shape[0]

    def trajectory(self, i: int) -> Trajectory:
        """The ``i``-th motion as a :class:`hydrosleigh.Trajectory`."""
        return make_trajectory(t=self.t, xi=self.xi[i], mu=self.mu[i], multipliers=self.multipliers[i],
                          orientation=self.orientation[i], position=self.position[i], energy=self.energy[i],
                          constraint_residual=self.constraint_residual[i], method=self.method)


class _Stack:
    """The stacked operators of a batch of systems with one algebra and one number of constraints."""

    def __init__(self, systems):
        self.planar = systems[0].algebra.name == "se2"
        self.algebra = systems[0].algebra
        self.dim = systems[0].dim
        self.inertia = np.stack([s.inertia for s in systems])
        self.inverse = np.stack([s.inertia_inverse for s in systems])
        self.nu = np.stack([s.constraint_matrix for s in systems])  # (B, k, dim)
        self.gram_inverse = np.stack([s._gram_inverse for s in systems])  # (B, k, k)
        self.size = self.dim + (3 if self.planar else 12)
        self.field = _quadratic_field(self.algebra, self.inverse, self.nu, self.gram_inverse)

    def take(self, rows):
        view = object.__new__(_Stack)
        view.__dict__.update(self.__dict__)
        for name in ("inertia", "inverse", "nu", "gram_inverse", "field"):
            setattr(view, name, getattr(self, name)[rows])
        return view

    def velocity(self, mu):
        return np.einsum("bij,bj->bi", self.inverse, mu)

    def multipliers(self, mu):
        force = self.algebra.ad_star(self.velocity(mu), mu)
        projected = np.einsum("bj,bkj->bk", self.velocity(force), self.nu)  # N I^-1 f (I^-1 symmetric)
        return -np.einsum("bk,blk->bl", projected, self.gram_inverse)

    def rhs(self, y):
        """``(mu', g')`` for states ``y`` of shape ``(B, size)``: ``mu'`` from :func:`_quadratic_field`."""
        d = self.dim
        mu = y[:, :d]
        xi = self.velocity(mu)
        d_mu = np.einsum("bilk,bl,bk->bi", self.field, mu, mu)
        if self.planar:
            return np.concatenate([d_mu, se2.reconstruction_rhs(y[:, d:d + 3], xi)], axis=1)
        rotation = y[:, d:d + 9].reshape(-1, 3, 3)
        d_rotation = np.einsum("bil,ljm,bm->bij", rotation, _SKEW, xi[:, :3])  # R hat(omega)
        d_position = np.einsum("bij,bj->bi", rotation, xi[:, 3:])
        return np.concatenate([d_mu, d_rotation.reshape(-1, 9), d_position], axis=1)

    def energy(self, mu):
        return 0.5 * np.einsum("bi,bi->b", mu, self.velocity(mu))

    def project(self, y, energy0):
        """Constraint subspace (closest in the kinetic metric), energy level, and R onto SO(3)."""
        d = self.dim
        y = y.copy()
        mu = y[:, :d]
        xi = self.velocity(mu)
        if self.nu.shape[1]:
            residual = np.einsum("bd,bkd->bk", xi, self.nu)
            correction = np.einsum("bk,blk,bld->bd", residual, self.gram_inverse, self.nu)
            xi = xi - self.velocity(correction)
        mu = np.einsum("bij,bj->bi", self.inertia, xi)
        current = self.energy(mu)
        factor = np.where(current > 0.0, np.sqrt(energy0 / np.where(current > 0.0, current, 1.0)), 1.0)
        y[:, :d] = mu * factor[:, None]
        if not self.planar:
            y[:, d:d + 9] = _nearest_rotation(y[:, d:d + 9].reshape(-1, 3, 3)).reshape(-1, 9)
        return y


def _nearest_rotation(R: np.ndarray) -> np.ndarray:
    """The orthogonal polar factor of nearly orthogonal ``R`` (the SVD's ``U V^T``) by two Newton--Schulz
    steps ``R <- R (3 - R^T R) / 2``: quadratic convergence, exact to rounding from ``|R^T R - 1| < 1e-4``;
    farther off, the SVD."""
    defect = np.abs(np.einsum("bki,bkj->bij", R, R) - np.eye(3)).max(axis=(1, 2))
    if np.any(defect > 1e-4):
        u, _, vt = np.linalg.svd(R)
        return u @ vt
    for _ in range(2):
        R = 0.5 * R @ (3.0 * np.eye(3) - np.einsum("bki,bkj->bij", R, R))
    return R


def integrate_many(systems, xi0, t, *, orientation0=None, position0=None, rtol: float = 1e-10,
                   atol: float = 1e-12, project: bool = True, max_steps: int = 1_000_000) -> BatchEPSResult:
    """Integrate ``B`` EPS systems at once from their body velocities at ``t = 0``.

    Parameters
    ----------
    systems : sequence of EPSSystem
        Validated systems (their constructors check inertia and constraints); all on one algebra with
        the same number of constraints.
    xi0 : (B, dim) array
        Initial body velocities; each is checked against its constraints.
    t : (m,) array
        Strictly increasing output times shared by all systems (negative times integrate backwards).
    orientation0, position0 : optional, (B,) / (B, 3, 3) and (B, 2 | 3) arrays
        Initial configurations (identity and origin by default).
    rtol, atol : float
        Per-system tolerances, as for ``solve_ivp(method="DOP853")``.
    project : bool
        Project after each step and at each sample (constraint, energy, SO(3)).

    Returns
    -------
    BatchEPSResult
    """
    systems = list(systems)
    if not systems:
        raise HydrosleighError("systems must be a non-empty sequence of EPSSystem")
    kinds = {(s.algebra.name, len(s.constraints)) for s in systems}
    if len(kinds) != 1:
        raise HydrosleighError(f"systems must share one algebra and one number of constraints, got {sorted(kinds)}")
    rtol, atol = finite_float(rtol, "rtol", positive=True), finite_float(atol, "atol", positive=True)
    t = time_grid(t)
    stack = _Stack(systems)
    xi0 = np.asarray(xi0, dtype=np.float64)
    if xi0.shape != (len(systems), stack.dim):
        raise HydrosleighError(f"xi0 must have shape ({len(systems)}, {stack.dim}), got {xi0.shape}")
    for i, (system, xi) in enumerate(zip(systems, xi0, strict=True)):
        try:
            system.check_initial_velocity(xi)
        except HydrosleighError as exc:
            raise ConstraintError(f"xi0[{i}]: {exc}") from None
    y0 = _initial_states(stack, xi0, orientation0, position0)
    energy0 = stack.energy(y0[:, :stack.dim])
    options = dict(rtol=rtol, atol=atol, energy0=energy0 if project else None, max_steps=max_steps)
    forward, steps_f = _integrate_one_way(stack, y0, t[t > 0.0], **options)
    backward, steps_b = _integrate_one_way(stack, y0, t[t < 0.0][::-1], **options)
    at_zero = y0[:, None, :] if np.any(t == 0.0) else np.empty((len(systems), 0, stack.size))
    states = np.concatenate([backward[:, ::-1], at_zero, forward], axis=1)
    return _result(stack, t, states, steps_f + steps_b)


def _initial_states(stack: _Stack, xi0, orientation0, position0) -> np.ndarray:
    n = xi0.shape[0]
    mu0 = np.einsum("bij,bj->bi", stack.inertia, xi0)
    if stack.planar:
        orientation = np.zeros((n, 1)) if orientation0 is None else np.asarray(orientation0, float).reshape(n, 1)
        position = np.zeros((n, 2)) if position0 is None else np.asarray(position0, float).reshape(n, 2)
    else:
        rotation = np.broadcast_to(np.eye(3), (n, 3, 3)) if orientation0 is None else np.asarray(orientation0, float)
        orientation = np.asarray(rotation, float).reshape(n, 9)
        position = np.zeros((n, 3)) if position0 is None else np.asarray(position0, float).reshape(n, 3)
    y0 = np.concatenate([mu0, orientation, position], axis=1)
    if not np.all(np.isfinite(y0)):
        raise HydrosleighError("initial data must be finite")
    return y0


def _result(stack: _Stack, t, states, steps) -> BatchEPSResult:
    d = stack.dim
    n, m = states.shape[:2]
    flat = states.reshape(n * m, -1)
    rep = lambda a: np.repeat(a, m, axis=0)  # noqa: E731 - per-sample copies of the operators
    flat_stack = stack.take(np.repeat(np.arange(n), m))
    mu = flat[:, :d]
    xi = np.einsum("bij,bj->bi", rep(stack.inverse), mu)
    if stack.planar:
        orientation, position = states[:, :, d], states[:, :, d + 1:d + 3]
    else:
        orientation, position = states[:, :, d:d + 9].reshape(n, m, 3, 3), states[:, :, d + 9:d + 12]
    return BatchEPSResult(
        t=t, mu=mu.reshape(n, m, d), xi=xi.reshape(n, m, d),
        multipliers=flat_stack.multipliers(mu).reshape(n, m, -1), orientation=orientation, position=position,
        energy=flat_stack.energy(mu).reshape(n, m),
        constraint_residual=np.einsum("bd,bkd->bk", xi, rep(stack.nu)).reshape(n, m, -1),
        steps=steps,
    )


def _rms(x):
    return np.sqrt(np.mean(x * x, axis=1))


def _initial_step(stack, y0, f0, direction, interval, rtol, atol):
    """SciPy's ``select_initial_step`` (Hairer, Norsett & Wanner, II.4), per system."""
    scale = atol + np.abs(y0) * rtol
    d0, d1 = _rms(y0 / scale), _rms(f0 / scale)
    h0 = np.where((d0 < 1e-5) | (d1 < 1e-5), 1e-6, 0.01 * d0 / np.where(d1 > 0.0, d1, 1.0))
    h0 = np.minimum(h0, interval)
    f1 = stack.rhs(y0 + (h0 * direction)[:, None] * f0)
    d2 = _rms((f1 - f0) / scale) / h0
    big = np.maximum(d1, d2)
    h1 = np.where(big <= 1e-15, np.maximum(1e-6, h0 * 1e-3),
                  (0.01 / np.where(big > 1e-15, big, 1.0)) ** (1.0 / 8.0))
    return np.minimum(np.minimum(100.0 * h0, h1), interval)


def _stages(stack, y, f, h):
    """The 12 stages of DOP853 and the new state for steps ``h`` ``(b,)``: ``K`` is ``(13, b, size)``."""
    K = np.empty((_STAGES + 1,) + y.shape)
    K[0] = f
    hh = h[:, None]
    for s in range(1, _STAGES):
        K[s] = stack.rhs(y + hh * np.tensordot(_A[s, :s], K[:s], axes=1))
    y_new = y + hh * np.tensordot(_B, K[:_STAGES], axes=1)
    K[_STAGES] = stack.rhs(y_new)
    return K, y_new


def _error_norm(K, h, scale):
    err5 = np.tensordot(_E5, K, axes=1) / scale
    err3 = np.tensordot(_E3, K, axes=1) / scale
    e5, e3 = np.sum(err5 * err5, axis=1), np.sum(err3 * err3, axis=1)
    denominator = e5 + 0.01 * e3
    safe = np.where(denominator > 0.0, denominator, 1.0)
    return np.where(denominator > 0.0, np.abs(h) * e5 / np.sqrt(safe * scale.shape[1]), 0.0)


def _dense(stack, K, y_old, y_new, f_new, h):
    """DOP853's 7th-order interpolant: the coefficient rows ``F`` ``(7, b, size)``."""
    K_ext = np.concatenate([K, np.empty((3,) + y_old.shape)])
    hh = h[:, None]
    for j, (a, _c) in enumerate(zip(_A_EXTRA, _C_EXTRA, strict=True)):
        s = _STAGES + 1 + j
        K_ext[s] = stack.rhs(y_old + hh * np.tensordot(a[:s], K_ext[:s], axes=1))
    delta = y_new - y_old
    F = np.empty((7,) + y_old.shape)
    F[0] = delta
    F[1] = hh * K_ext[0] - delta
    F[2] = 2.0 * delta - hh * (f_new + K_ext[0])
    F[3:] = hh[None] * np.tensordot(_D, K_ext, axes=1)
    return F


def _interpolate(F, y_old, x):
    """Evaluate the interpolant at local times ``x`` ``(b,)`` in ``[0, 1]``."""
    y = np.zeros_like(y_old)
    xx = x[:, None]
    for i, f in enumerate(F[::-1]):
        y += f
        y *= xx if i % 2 == 0 else 1.0 - xx
    return y + y_old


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
    h_abs = _initial_step(stack, y, f, direction, abs(t_end), rtol, atol)
    filled = np.zeros(n, dtype=np.int64)
    rejected = np.zeros(n, dtype=bool)
    active = np.arange(n)
    for _ in range(max_steps):
        if active.size == 0:
            return out, steps
        sub = stack.take(active)
        t_a = t_now[active]
        min_step = 10.0 * np.abs(np.nextafter(t_a, direction * np.inf) - t_a)
        h_a = np.maximum(h_abs[active], min_step)
        t_new = t_a + direction * h_a
        t_new = np.where(direction * (t_new - t_end) > 0.0, t_end, t_new)
        h = t_new - t_a
        K, y_new = _stages(sub, y[active], f[active], h)
        scale = atol + np.maximum(np.abs(y[active]), np.abs(y_new)) * rtol
        error = _error_norm(K, h, scale)
        ok = error < 1.0
        factor = np.where(error == 0.0, MAX_FACTOR,
                          np.minimum(MAX_FACTOR, SAFETY * np.where(error > 0.0, error, 1.0) ** _EXPONENT))
        factor = np.where(ok & rejected[active], np.minimum(1.0, factor), factor)
        factor = np.where(ok, factor, np.maximum(MIN_FACTOR, SAFETY * error ** _EXPONENT))
        h_abs[active] = np.abs(h) * factor
        rejected[active] = ~ok
        if np.any(~ok & (np.abs(h) * factor < min_step)):
            i = int(active[np.argmax(~ok & (np.abs(h) * factor < min_step))])
            raise HydrosleighError(f"integration failed for system {i}: required step size is less than spacing "
                                   "between numbers")
        acc = np.flatnonzero(ok)
        if acc.size:
            rows = active[acc]
            _emit(stack, sub.take(acc), rows, K[:, acc], y[rows], y_new[acc], t_a[acc], h[acc], targets,
                  filled, out, direction, project)
            y_acc = y_new[acc]
            if project is not None:
                y_acc = project(sub.take(acc), rows, y_acc)
                f[rows] = sub.take(acc).rhs(y_acc)
            else:
                f[rows] = K[_STAGES, acc]
            y[rows] = y_acc
            t_now[rows] = t_new[acc]
            steps[rows] += 1
        active = np.flatnonzero(filled < targets.size)
    raise HydrosleighError(f"integration did not finish within max_steps={max_steps}")


def _emit(stack, sub, rows, K, y_old, y_new, t_old, h, targets, filled, out, direction, project):
    """Write the samples that fall inside the accepted steps ``(t_old, t_old + h]`` (dense output)."""
    t_new = t_old + h
    pending = filled[rows] < targets.size
    inside = pending & (direction * (targets[np.minimum(filled[rows], targets.size - 1)] - t_new) <= 0.0)
    pick = np.flatnonzero(inside)
    if pick.size == 0:
        return
    part = sub.take(pick)
    F = _dense(part, K[:, pick], y_old[pick], y_new[pick], K[_STAGES, pick], h[pick])
    r, y0, t0, hp, t1 = rows[pick], y_old[pick], t_old[pick], h[pick], t_new[pick]
    while r.size:
        values = _interpolate(F, y0, (targets[filled[r]] - t0) / hp)
        out[r, filled[r]] = project(part, r, values) if project is not None else values
        filled[r] += 1
        more = filled[r] < targets.size
        more[more] = direction * (targets[filled[r][more]] - t1[more]) <= 0.0
        keep = np.flatnonzero(more)
        if keep.size < r.size:
            part = part.take(keep)
            F, r, y0, t0, hp, t1 = F[:, keep], r[keep], y0[keep], t0[keep], hp[keep], t1[keep]
