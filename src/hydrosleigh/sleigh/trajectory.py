"""Exact planar trajectories: closed-form omega, v1, phi and high-order quadrature for x, y.

During a transition the material point C with body coordinates ``(0, beta/alpha) = (0, -L1/Z)`` moves
with speed ``A sigma (sqrt(D)/Z) sech T`` along the heading (the proof of Proposition 4.1 of [1]_), so

.. math:: C(t) = C(0) + \\frac{\\sigma\\sqrt D}{Z}\\int_{\\tau_0}^{T}
          \\operatorname{sech} s\\,(\\cos\\phi, \\sin\\phi)\\,ds, \\qquad
          P = C + \\frac{L_1}{Z}(\\sin\\phi, -\\cos\\phi).

The integrand decays like ``e^{-|T|}``: beyond ``|T| = T_CUT`` C is frozen to machine precision, which
keeps the evaluation finite and exact for ``|A t|`` up to 1e8 and beyond. For ``Z = 0`` (the classical
sleigh, C at infinity) P itself is integrated and continued along the limit straight lines. The closed
forms are the kernels of :mod:`hydrosleigh.kernels.sleigh` and :mod:`hydrosleigh.kernels.positions`; the
NumPy engine integrates with :mod:`hydrosleigh.sleigh.quadrature` (one solution on an equally spaced grid:
:mod:`hydrosleigh.sleigh.single_path`, only the samples inside ``|T| <= T_CUT``), the numba engine with the
compiled :func:`hydrosleigh.kernels.samples.grid_states` on equally spaced grids, which integrates only
``|T| <= T0`` (3 for ordinary constants) and takes the drift of C beyond from the series of
:mod:`hydrosleigh.kernels.drift_series`. :func:`exact_fields` adds the momenta and the multiplier of the blade in
closed form (:mod:`hydrosleigh.kernels.reaction`). Position errors are ~1e-14 of the limit radius across
the transition against an mpmath reference (``benchmarks/bench_trajectory.py``), 3e-13 at ``|t| = 1000``
(where an ulp of ``phi`` is that much).

References
----------
.. [1] Yu. N. Fedorov and L. C. Garcia-Naranjo, "The hydrodynamic Chaplygin sleigh",
   J. Phys. A: Math. Theor. 43 (2010) 434013, arXiv:1004.4484.
"""

from __future__ import annotations

import math

import numpy as np

from ..kernels import positions as kp
from ..kernels import reaction as kr
from ..kernels import samples as ksm
from ..kernels import sleigh as ks
from ..kernels import special
from ..kernels._jit import compiled
from . import quadrature as q
from . import single_path
from .engine import select_engine
from .records import Regime, SolutionArrays

__all__ = ["NODE_BUDGET", "T_CUT", "exact_configuration", "exact_fields", "exact_state", "near_classical",
           "physical_constants", "transition_states"]

T_CUT = kp.T_CUT
NODE_BUDGET = 1 << 20  # integrand nodes evaluated at once (bounded memory for batches of any mix)
BLOCK_SAMPLES = 1 << 16  # (solutions x samples) per pass of the NumPy engine: its temporaries stay in the caches
BLOCK_NODES = 1 << 16  # integrand nodes per pass, likewise


def transition_states(sol: SolutionArrays, t, engine: str = "numpy", out=None, rows=None):
    """``(omega, v1, phi, x, y)`` of many transition-regime solutions at once, each ``(n, m)`` (into the five
    arrays ``out`` when given, at their ``rows``, an index array of ``n`` (default the first ``n``): the
    engines write there directly).

    ``t`` is ``(m,)`` (shared) or ``(n, m)``; ``Z = 0`` and ``Z != 0`` solutions may be mixed. ``omega, v1``
    are eq. (20) of [1]_, ``phi`` eq. (22); a uniform grid spanning ``t = 0`` takes the panel-per-samples
    path of the quadrature, any other grid the clamped general one. ``engine`` is ``"numpy"`` or
    ``"numba"`` (see :mod:`hydrosleigh.sleigh.engine`). Near-classical solutions (:func:`near_classical`)
    get their positions by :func:`_near_classical_positions`, free of the cancellation of the point-C form.
    """
    t = np.asarray(t, dtype=np.float64)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        fast = _numba_states(sol, t, out=out if rows is None else None) if engine == "numba" else None
        if fast is None:
            state = _states(sol, t, "numpy", out, rows)
            _near_classical_fix(sol, t, state, rows)
            return state
        state = fast[0]
        _near_classical_fix(sol, t, state)
    if out is not None and rows is not None:
        return _put(out, rows, state)
    return state


def _put(out, rows, state):
    """``state`` (five arrays) written into ``out`` at ``rows`` (``None``: the first rows) and ``out`` returned;
    ``state`` itself when ``out`` is ``None``."""
    if out is None:
        return state
    where = slice(0, len(state[0])) if rows is None else rows
    for target, values in zip(out, state, strict=True):
        target[where] = values
    return out


def _near_classical_fix(sol: SolutionArrays, t: np.ndarray, state, rows=None) -> None:
    """Positions of the near-classical solutions replaced in place in ``state``, at their ``rows`` of it
    (default the first ones)."""
    if len(sol) == 1:  # in floats: NumPy calls on one-element arrays cost more than the test
        which = [0] if near_classical(*(float(a[0]) for a in (sol.beta, sol.c2, sol.Z, sol.L1))) else []
    else:
        which = np.flatnonzero(near_classical(sol.beta, sol.c2, sol.Z, sol.L1))
    if len(which):
        x, y = _near_classical_positions(sol.take(which), t if t.ndim == 1 else t[which])
        target = which if rows is None else rows[which]
        state[3][target] = x
        state[4][target] = y


def near_classical(beta, c2, Z, L1):
    """Whether ``Z != 0`` and the point C lies much farther from P than the path of the transition goes.

    There ``P = C + (L1/Z)(sin phi, -cos phi)`` subtracts two numbers of the size of the limit radius
    ``|L1/Z|`` to get a position of the size of the path (at most ``2 T_CUT |beta| + pi |c2|`` inside the
    window): it loses ``log10 |L1/Z| / path`` digits. Those rows integrate P itself instead.
    """
    return (Z != 0.0) & (abs(L1) > abs(Z) * (2.0 * T_CUT * abs(beta) + math.pi * abs(c2)))


def _heading_constants(sol: SolutionArrays):
    sigma_c1 = sol.sigma * sol.c1
    return sigma_c1, sol.sigma * sol.c2, ks.heading_offset(sol.tau0, sigma_c1, sol.alpha, sol.phi0)


def _near_classical_positions(sol: SolutionArrays, t: np.ndarray):
    """``x, y`` integrating ``v1 (cos phi, sin phi)`` inside ``|T| <= T_CUT`` and continuing past it along
    the limit circle by its exact chord ``2 (-L1/Z) sin(dphi/2)`` in the direction ``phi_cut + dphi/2``."""
    sigma_c1, sigma_c2, offset_phi = (a[:, None] for a in _heading_constants(sol))
    alpha = sol.alpha[:, None]
    integrand = q.Integrand(sigma_c1[:, 0], sol.alpha, offset_phi[:, 0], np.ones(len(sol), dtype=bool), sol.beta,
                            sigma_c2[:, 0])
    T = sol.A[:, None] * t + sol.tau0[:, None]
    T_cut = kp.clamp(T)
    drift = q.running_integral_general(integrand, T_cut, kp.clamp(sol.tau0))
    phi_cut = ks.heading(T_cut, sigma_c1, alpha, offset_phi)[0]
    d_phi = ks.heading(T, sigma_c1, alpha, offset_phi)[0] - phi_cut
    chord = (-sol.L1 / sol.Z)[:, None] * 2.0 * np.sin(0.5 * d_phi)
    x, y = kp.along_heading(chord, phi_cut + 0.5 * d_phi)
    return sol.x0[:, None] + drift[0] + x, sol.y0[:, None] + drift[1] + y


def _states(sol: SolutionArrays, t: np.ndarray, engine: str, out=None, rows=None):
    """The point-C form of :func:`transition_states` (P integrated directly for ``Z = 0``) on the NumPy engine
    (``engine`` is passed on to the groups), into ``out`` at ``rows`` when given (:func:`_put`)."""
    groups = _memory_groups(sol, t)
    if groups is not None:  # solutions of very different panel needs: bounded memory, group by group
        if out is None:
            out, rows = [np.empty((len(sol), t.shape[-1])) for _ in range(5)], None
        for group in groups:
            _states(sol.take(group), t if t.ndim == 1 else t[group], "numpy", out,
                    group if rows is None else rows[group])
        return out
    if len(sol) == 1 and single_path.applicable(float(sol.Z[0]), t):  # the closed forms past T_CUT
        return _put(out, rows, single_path.single_states(tuple(float(a[0]) for a in sol.arrays()), t, None)[0])
    return _numpy_states(sol, t, out, rows)


def _numpy_states(sol: SolutionArrays, t: np.ndarray, out=None, rows=None):
    """The NumPy engine's states of the solutions (into ``out`` at ``rows`` when given, :func:`_put`), in
    blocks of rows that share the quadrature's layout (:func:`hydrosleigh.sleigh.quadrature.choose_layout`,
    decided once for all of them: each row's values are those of one call on the whole set) and whose
    temporaries stay in the caches (:data:`BLOCK_SAMPLES`, :data:`BLOCK_NODES`)."""
    n, m = len(sol), t.shape[-1]
    columns = _columns(sol)
    layout = q.choose_layout(sol.A, sol.tau0, kp.panel_width(sol.alpha, sol.sigma * sol.c1), t)
    step = n if n == 1 else max(1, min(BLOCK_SAMPLES // m, BLOCK_NODES // layout.nodes_per_row(m)))
    if step >= n:
        return _put(out, rows, _numpy_block(columns, sol.A, sol.tau0, t, layout))
    if out is None:
        out, rows = [np.empty((n, m)) for _ in range(5)], None
    for start in range(0, n, step):
        block = slice(start, start + step)
        part = _numpy_block([a[block] for a in columns], sol.A[block], sol.tau0[block],
                            t if t.ndim == 1 else t[block], layout)
        _put(out, block if rows is None else rows[block], part)
    return out


def _columns(sol: SolutionArrays) -> list:
    """``A, alpha, beta, sigma c1, sigma c2``, the constant of the heading, the body coordinate and the scale of
    the point C, its position at ``t = 0``, ``tau0`` and whether ``Z = 0``: per-solution columns against
    ``(n, m)`` samples, or floats for one solution (cheaper than NumPy calls on one-element arrays)."""
    col = (lambda a: float(a[0])) if len(sol) == 1 else (lambda a: a[:, None])  # noqa: E731
    A, tau0, sigma, alpha, beta, c1, c2, Z, L1, D, phi0, x0, y0 = (col(a) for a in sol.arrays())
    sigma_c1, sigma_c2 = sigma * c1, sigma * c2
    offset_phi = ks.heading_offset(tau0, sigma_c1, alpha, phi0)
    offset, scale = ks.point_c(sigma, Z, L1, D)
    cx0, cy0 = ks.body_point(x0, y0, phi0, offset)
    return [A, alpha, beta, sigma_c1, sigma_c2, offset_phi, offset, scale, cx0, cy0, tau0, sol.Z == 0.0]


def _numpy_block(columns, A_rows, tau0_rows, t: np.ndarray, layout):
    """``(omega, v1, phi, x, y)`` of the solutions of ``columns`` (:func:`_columns`) in one pass."""
    A, alpha, beta, sigma_c1, sigma_c2, offset_phi, offset, scale, cx0, cy0, tau0, line = columns
    T = A * (t if t.ndim == 2 else t[None, :]) + tau0  # (n, m)
    phi, sech = ks.heading(T, sigma_c1, alpha, offset_phi)
    u_omega, u_v1 = ks.unit_velocities(alpha, beta, sigma_c1, sigma_c2, np.tanh(T), sech)
    integrand = q.Integrand(sigma_c1, alpha, offset_phi, line, beta, sigma_c2)
    drift, clamped = q.running_integral(integrand, A_rows, tau0_rows, T, t, layout)
    x, y = ks.body_point(drift[0] * scale + cx0, drift[1] * scale + cy0, phi, -offset)
    if clamped and np.any(line):  # Z = 0 past the cut: straight lines with the limit speed A beta sign(T)
        beyond = line[:, None] & (np.abs(T) > T_CUT)
        if np.any(beyond):
            travel = np.where(beyond, (T - kp.clamp(T)) * (beta * np.sign(T)), 0.0)
            dx, dy = kp.along_heading(travel, phi)
            x, y = x + dx, y + dy
    return [A * u_omega, A * u_v1, phi, x, y]


def _memory_groups(sol: SolutionArrays, t: np.ndarray):
    """Row groups, sorted by panel need, whose node arrays stay within ``NODE_BUDGET`` elements; ``None``
    when all solutions fit together. A solution's need is its count of clamped panels."""
    n = len(sol)
    if n == 1:
        return None
    low, high = (t.min(axis=-1), t.max(axis=-1)) if t.ndim == 2 else (t.min(), t.max())
    span = kp.window_span(sol.A * low + sol.tau0, sol.A * high + sol.tau0, sol.tau0)
    need = (np.ceil(span / kp.panel_width(sol.alpha, sol.sigma * sol.c1)) + 2.0) * 2.0  # grid path: <= 2x + 8
    if n * float(need.max()) * q.NODES.size <= NODE_BUDGET:
        return None
    order = np.argsort(need, kind="stable")
    groups, start = [], 0
    for stop in range(1, n + 1):
        if stop == n or (stop + 1 - start) * need[order[stop]] * q.NODES.size > NODE_BUDGET:
            groups.append(order[start:stop])
            start = stop
    return groups


def _numba_states(sol: SolutionArrays, t: np.ndarray, physical=None, out=None):
    """The compiled equally-spaced-grid path (:func:`hydrosleigh.kernels.samples.grid_states`): ``(state,
    reaction)``, or ``None`` when ``t`` is not one shared equally spaced grid. ``physical`` ``(n, 4)``
    (``J, L2, M, sqrt D``) asks for the momenta and the reaction, ``(n, 4, m)``; ``out``: five ``(n, m)``
    arrays to write the state into."""
    if t.ndim != 1 or not compiled(ksm.equally_spaced)(t):
        return None
    n, m = len(sol), t.size
    out = [np.empty((n, m)) for _ in range(5)] if out is None else out
    if physical is None:
        physical, reaction = _NO_PHYSICAL, np.empty((0, 4, m))
    else:
        reaction = np.empty((n, 4, m))
    compiled(ksm.grid_states)(*sol.arrays(), t, q.NODES, q.WEIGHTS, q.ANTIDERIVATIVE_T, *out, physical, reaction)
    return out, reaction


_NO_PHYSICAL = np.empty((0, 4))


def limit_centres(sol: SolutionArrays, engine: str = "numpy") -> np.ndarray:
    """Positions of C as ``T -> -inf`` and ``T -> +inf`` (the centres of the past and future limit circles,
    Proposition 4.1 of [1]_) for transition solutions with ``Z != 0``: ``(n, 4)`` columns
    ``past_x, past_y, future_x, future_y``.

    C is frozen to machine precision beyond ``|T| = T_CUT``: the NumPy engine samples the trajectory at
    ``T = +-(T_CUT + 1)``, the numba engine integrates the drift of C to ``+-T_CUT``
    (:func:`hydrosleigh.kernels.positions.limit_centres`).
    """
    if engine == "numba":
        out = np.empty((len(sol), 4))
        compiled(kp.limit_centres)(*sol.arrays(), q.NODES, q.WEIGHTS, out)
        return out
    T_ends = np.array([-(T_CUT + 1.0), T_CUT + 1.0])
    t = (T_ends[None, :] - sol.tau0[:, None]) / sol.A[:, None]  # (n, 2), per case
    _omega, _v1, phi, x, y = transition_states(sol, t)
    cx, cy = ks.body_point(x, y, phi, (-sol.L1 / sol.Z)[:, None])
    return np.stack([cx[:, 0], cy[:, 0], cx[:, 1], cy[:, 1]], axis=1)


def exact_state(sol, t, x0: float = 0.0, y0: float = 0.0, engine: str = "auto"):
    """``(omega, v1, phi, x, y)`` at the times ``t`` for any regime of an
    :class:`~hydrosleigh.sleigh.explicit.ExplicitSolution`, sharing the work between them.

    Equal to ``sol.omega(t), sol.v1(t), sol.phi(t)`` and :func:`exact_configuration` to rounding.
    ``engine``: ``"numpy"``, ``"numba"`` or ``"auto"`` (:func:`hydrosleigh.sleigh.engine.select_engine`).
    """
    t = np.asarray(t, dtype=np.float64)
    engine = select_engine(engine, t.size, "trajectory")
    if sol.regime != Regime.TRANSITION:
        phi, x, y = ks.uniform_motion(sol.omega0, sol.v10, t, sol.phi0, x0, y0)
        return np.full(t.shape, sol.omega0), np.full(t.shape, sol.v10), phi, x, y
    constants = sol.constants(x0, y0)
    if engine == "numpy" and t.ndim == 1 and single_path.applicable(constants[7], t) and not near_classical(
            sol.beta, sol.c2, constants[7], constants[8]):  # one solution in floats, straight to its path
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            return tuple(a[0] for a in single_path.single_states(constants, t, None)[0])
    state = transition_states(sol.arrays(x0, y0), t.reshape(-1), engine)
    return tuple(a[0].reshape(t.shape) for a in state)


def exact_fields(sol, t, x0: float = 0.0, y0: float = 0.0, engine: str = "auto"):
    """:func:`exact_state` with the momenta and the blade reaction, in the layout of
    :class:`~hydrosleigh._types.PlanarTrajectory`: ``xi`` ``(m, 3)`` (``v2 = 0``), ``mu`` ``(m, 3)``, the
    multiplier ``(m, 1)``, ``phi`` ``(m,)`` and ``position`` ``(m, 2)`` at the ``m`` times ``t`` (1-D), the
    momenta in the tensor of ``sol.inertia`` (:mod:`hydrosleigh.kernels.reaction`: closed forms, no EPS solve).
    The compiled engine writes into these arrays directly."""
    t = np.asarray(t, dtype=np.float64)
    engine = select_engine(engine, t.size, "trajectory")
    physical = physical_constants(sol.inertia)
    xi, position, momenta, column = _field_block(t.size)
    if sol.regime != Regime.TRANSITION:
        phi = single_path.uniform_fields(sol.omega0, sol.v10, sol.phi0, x0, y0, t, physical, xi, position, momenta)
        return xi, momenta[:, :3], momenta[:, 3:], phi, position
    constants = sol.constants(x0, y0)
    classical = near_classical(sol.beta, sol.c2, constants[7], constants[8])
    spaced = engine != "numba" or compiled(ksm.equally_spaced)(t)  # the NumPy engine's grid check is its own
    if engine == "numba" and spaced:  # straight into the arrays returned
        phi = column
        state = [xi[:, 0][None], xi[:, 1][None], phi[None], position[:, 0][None], position[:, 1][None]]
        compiled(ksm.grid_states)(*np.array(constants)[:, None], t, q.NODES, q.WEIGHTS, q.ANTIDERIVATIVE_T, *state,
                                  np.array([physical]), momenta.T[None])
        if classical:  # the compiled loop needs no errstate, the NumPy fix does
            with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
                _near_classical_fix(sol.arrays(x0, y0), t, state)
        return xi, momenta[:, :3], momenta[:, 3:], phi, position
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        if spaced and single_path.applicable(constants[7], t):  # straight into the arrays returned
            phi = column
            out = (xi[:, 0], xi[:, 1], phi, position[:, 0], position[:, 1])
            state, _ = single_path.single_states(constants, t, physical, out, [momenta[:, k] for k in range(4)])
            if classical:
                _near_classical_fix(sol.arrays(x0, y0), t, state)
            return xi, momenta[:, :3], momenta[:, 3:], phi, position
        record = sol.arrays(x0, y0)
        state, reaction = _states(record, t, "numpy"), _numpy_reaction(record, t, physical)
        if classical:
            _near_classical_fix(record, t, state)
    xi[:, 0], xi[:, 1], phi = state[0][0], state[1][0], state[2][0]
    position[:, 0], position[:, 1] = state[3][0], state[4][0]
    for k in range(4):
        momenta[:, k] = reaction[k]
    return xi, momenta[:, :3], momenta[:, 3:], phi, position


def physical_constants(inertia) -> tuple:
    """``J, L2, M, sqrt D`` of the tensor: the momenta and the reaction (:mod:`hydrosleigh.kernels.reaction`)
    are wanted in it, not in the normalised one."""
    return inertia.J, inertia.L2, inertia.M, math.sqrt(inertia.normalised_constants[0]) * inertia.normalised.scale


def _field_block(m: int):
    """``xi`` ``(m, 3)`` (``v2 = 0``), ``position`` ``(m, 2)``, momenta and multiplier ``(m, 4)``, ``phi`` ``(m,)``:
    views of one block."""
    # column-major: each field is a contiguous column, so that the compiled loop writes into C-contiguous views
    # and the single case uses the batch path's compiled signature (a strided one would be compiled again);
    # one block for all: one fresh mapping (huge pages from 4 MB), not four, so far fewer page faults at 1e5
    # samples and more (the fields keep the block alive together, as the trajectory does)
    block = np.empty((m, single_path.PHI + 1), order="F")  # the one-call paths' columns, up to phi
    xi = block[:, single_path.XI]
    xi[:, 2] = 0.0
    return xi, block[:, single_path.POSITION], block[:, single_path.MOMENTA], block[:, single_path.PHI]


def _numpy_reaction(sol: SolutionArrays, t: np.ndarray, physical):
    """``k, p1, p2, lambda`` ``(4, m)`` of one solution (:mod:`hydrosleigh.kernels.reaction` on arrays)."""
    A, tau0, sigma, alpha, beta, c1, c2 = (float(a[0]) for a in sol.arrays()[:7])
    J, L2, M, root_D = physical
    T = A * t + tau0
    tanh, sech = np.tanh(T), special.sech(T)
    u_omega, u_v1 = ks.unit_velocities(alpha, beta, sigma * c1, sigma * c2, tanh, sech)
    return kr.blade_fields(J, L2, M, A, sigma, root_D, A * u_omega, A * u_v1, sech, tanh)


def exact_configuration(sol, t, x0: float = 0.0, y0: float = 0.0):
    """``(phi, x, y)`` at the times ``t`` for any regime of the explicit solution."""
    return exact_state(sol, t, x0, y0)[2:]
