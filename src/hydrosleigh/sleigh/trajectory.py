"""Exact planar trajectories: closed-form omega, v1, phi and high-order quadrature for x, y.

During a transition the material point C with body coordinates ``(0, beta/alpha) = (0, -L1/Z)`` moves
with speed ``A sigma (sqrt(D)/Z) sech T`` along the heading (the proof of the Proposition before
Theorem 4.2 of the reference paper), so

.. math:: C(t) = C(0) + \\frac{\\sigma\\sqrt D}{Z}\\int_{\\tau_0}^{T}
          \\operatorname{sech} s\\,(\\cos\\phi, \\sin\\phi)\\,ds, \\qquad
          P = C + \\frac{L_1}{Z}(\\sin\\phi, -\\cos\\phi).

The integrand decays like ``e^{-|T|}``: beyond ``|T| = T_CUT`` C is frozen to machine precision, which
keeps the evaluation finite and exact for ``|A t|`` up to 1e8 and beyond. For ``Z = 0`` (the classical
sleigh, C at infinity) P itself is integrated and continued along the limit straight lines.

The quadrature is composite Gauss--Legendre (``GAUSS_ORDER`` = 20 nodes) in ``T`` on equal panels no
wider than ``MAX_PANEL_WIDTH`` = 1.5 (the poles of ``sech`` at ``+-i pi/2``) nor than
``PHASE_PER_PANEL`` = 3 radians of change of ``phi``. On each panel the integrand's interpolating
polynomial at the nodes is integrated exactly (its antiderivative in the Legendre basis), so the running
integral at any sample costs one polynomial evaluation, not a fresh quadrature: the integrand is evaluated
at ``panels x GAUSS_ORDER`` nodes however many samples are asked for. On a uniform time grid spanning
``t = 0`` the panel edges fall on the samples (a few sample intervals per panel, or a few panels per
interval), so every sample has the same local coordinate and the evaluation is one small matrix product
(:func:`_running_integral_grid`); other grids use clamped panels over the samples' span
(:func:`_running_integral_general`). Position errors are ~1e-12 of the limit radius against DOP853 at
``rtol=1e-13`` (``benchmarks/bench_exact.py``, ``tests/test_batch.py``).

The kernel :func:`transition_state_arrays` is vectorised over many solutions at once (it serves
:mod:`hydrosleigh.batch`); a single trajectory is the batch of one. :func:`exact_state` returns
``omega, v1, phi, x, y`` together, ``tanh``, ``sech``, ``gd`` and ``log cosh`` sharing one exponential. The
optional extra ``[fast]`` (numba) compiles the uniform-grid path (:mod:`hydrosleigh.sleigh._fast`);
the NumPy code is the reference and the fallback.
"""

from __future__ import annotations

import functools
import math

import numpy as np

from ..errors import HydrosleighError, OptionalDependencyError
from .explicit import TRANSITION, ExplicitSolution
from .special import LOG2, gudermannian, log_cosh

T_CUT = 40.0  # sech(40) = 8.5e-18
GAUSS_ORDER = 20
MAX_PANEL_WIDTH = 1.5  # in T: half-width 0.75 against the poles of sech at +-i pi/2 (error ~4.4^-20)
PHASE_PER_PANEL = 3.0  # radians of phi per panel at most (20 nodes resolve it to ~1e-15)
NODE_BUDGET = 1 << 20  # integrand nodes evaluated at once (bounded memory for batches of any mix)
_NODES, _WEIGHTS = np.polynomial.legendre.leggauss(GAUSS_ORDER)
GAUSS_NODES, GAUSS_WEIGHTS = _NODES, _WEIGHTS
_HALF_PI = 0.5 * np.pi
_EPS = float(np.finfo(np.float64).eps)


def _antiderivative_matrix(nodes: np.ndarray, weights: np.ndarray) -> np.ndarray:
    """Matrix ``Q`` (``(K+1) x K``): values at the ``K`` Gauss nodes on ``[-1, 1]`` -> Legendre
    coefficients of the antiderivative ``int_{-1}^x`` of their interpolating polynomial."""
    order = nodes.size
    vander = np.polynomial.legendre.legvander(nodes, order - 1)  # (K, K): P_k(x_j)
    to_coefficients = (np.arange(order) + 0.5)[:, None] * (vander * weights[:, None]).T  # discrete orthogonality
    integrate = np.stack(
        [np.polynomial.legendre.legint(np.eye(order)[k], lbnd=-1.0) for k in range(order)], axis=1
    )  # (K+1, K)
    return integrate @ to_coefficients


_ANTIDERIVATIVE = _antiderivative_matrix(_NODES, _WEIGHTS)
_ANTIDERIVATIVE_T = np.ascontiguousarray(_ANTIDERIVATIVE.T)
# with a last column of row sums: the antiderivative at +1 (P_k(1) = 1)
_ANTIDERIVATIVE_TOTAL = np.concatenate([_ANTIDERIVATIVE_T, _ANTIDERIVATIVE_T.sum(axis=1, keepdims=True)], axis=1)


def _legendre_values(x: np.ndarray, degree: int) -> np.ndarray:
    """``P_0(x) .. P_degree(x)`` stacked on a new last axis (three-term recurrence)."""
    out = np.empty(x.shape + (degree + 1,))
    out[..., 0] = 1.0
    out[..., 1] = x
    for k in range(1, degree):
        out[..., k + 1] = ((2 * k + 1) * x * out[..., k] - k * out[..., k - 1]) / (k + 1)
    return out


@functools.lru_cache(maxsize=64)
def _group_basis_T(group: int) -> np.ndarray:
    """``P_k`` at the local coordinates ``-1 + 2 j / group`` of the samples inside a panel, ``(K + 1, g)``."""
    basis = np.ascontiguousarray(_legendre_values(-1.0 + 2.0 * np.arange(group) / group, GAUSS_ORDER).T)
    basis.flags.writeable = False
    return basis


def _heading_terms(s, sigma_c1, alpha, offset, with_tanh: bool):
    """``phi(s) = sigma c1 gd(s) + alpha log cosh s + offset``, ``sech s`` and (if asked) ``tanh s``, from
    one exponential.

    Absolute accuracy ~1e-16 (enough for an integrand); uses ``gd(s) = sign(s)(pi/2 - 2 arctan e^{-|s|})``
    and ``log cosh s = |s| + log1p(e^{-2|s|}) - log 2``.
    """
    a = np.abs(s)
    e = np.exp(-a)
    e2 = e * e
    one_plus = 1.0 + e2
    angle = np.copysign(_HALF_PI - 2.0 * np.arctan(e), s)  # gd(s); copysign(0, s) = +-0 at s = 0
    angle *= sigma_c1
    a += np.log1p(e2)
    a *= alpha
    angle += a
    angle += offset
    sech = 2.0 * e / one_plus
    tanh = np.copysign((1.0 - e2) / one_plus, s) if with_tanh else None
    return angle, sech, tanh


def panel_widths(alpha, c1):
    """Largest panel width in ``T``: ``MAX_PANEL_WIDTH`` (the poles of ``sech`` at ``+-i pi/2`` limit the
    convergence of Gauss--Legendre), and at most ``PHASE_PER_PANEL`` radians of ``phi``
    (``|phi'(T)| = |sigma c1 sech T + alpha tanh T| <= |alpha| + |c1|``)."""
    return MAX_PANEL_WIDTH / np.maximum(1.0, MAX_PANEL_WIDTH * (np.abs(alpha) + np.abs(c1)) / PHASE_PER_PANEL)


def _panel_coefficients(integrand, lo, half, panels: int, extra=None):
    """Antiderivative coefficients on equal panels ``[lo + 2 p h, lo + 2 (p + 1) h]`` of each solution.

    Returns ``(coefficients, starts, centres, extra_values)``: ``coefficients`` ``(2, n, P, K + 1)`` are the
    Legendre coefficients (in the panel's local coordinate, scaled by ``h``) of ``int_{left edge}^s`` of
    the two integrand components; ``starts`` ``(2, n, P + 1)`` the running integral from ``lo`` at the
    edges; ``extra_values`` ``(2, n, K)`` the integrand at the optional ``extra`` nodes ``(n, K)``,
    evaluated in the same call.
    """
    n, K = lo.shape[0], _NODES.size
    centres = lo[:, None] + half[:, None] * (2.0 * np.arange(panels) + 1.0)  # (n, P)
    nodes = np.empty((n, panels + (extra is not None), K))
    np.add(centres[:, :, None], half[:, None, None] * _NODES, out=nodes[:, :panels])
    if extra is not None:
        nodes[:, panels] = extra
    values = integrand(nodes)  # (2, n, P [+ 1], K)
    extra_values = values[:, :, panels, :] if extra is not None else None
    # one product gives the antiderivative's coefficients and, in the last column, its value at +1
    flat = values[:, :, :panels, :].reshape(-1, K) @ _ANTIDERIVATIVE_TOTAL  # (2 n P, K + 2)
    flat = flat.reshape(2, n, panels, K + 2)
    flat *= half[None, :, None, None]
    coefficients = flat[..., :K + 1]
    starts = np.zeros((2, n, panels + 1))
    flat[..., K + 1].cumsum(axis=2, out=starts[:, :, 1:])
    return coefficients, starts, centres, extra_values


def _evaluate_running(coefficients, starts, centres, half, points, panels):
    """The running integral at arbitrary ``points`` ``(n, r)`` inside the panels: ``(2, n, r)``."""
    n = points.shape[0]
    lo = centres[:, :1] - half[:, None]
    safe_half = np.where(half > 0.0, half, 1.0)[:, None]
    index = np.clip(np.floor((points - lo) / (2.0 * safe_half)), 0, panels - 1).astype(np.int64)
    local = np.clip((points - np.take_along_axis(centres, index, axis=1)) / safe_half, -1.0, 1.0)
    basis = _legendre_values(local, GAUSS_ORDER)  # (n, r, K + 1)
    rows = np.arange(n)[:, None]
    picked = coefficients[:, rows, index]  # (2, n, r, K + 1)
    return starts[:, rows, index] + np.einsum("nrk,cnrk->cnr", basis, picked)


def _running_integral_general(integrand, T, tau):
    """``int_{tau_i}^{T_ik} integrand_i(s) ds`` (two components, ``(2, n, m)``) for any samples.

    ``T`` ``(n, m)`` and ``tau`` ``(n,)`` are clamped to ``[-T_CUT, T_CUT]``; ``integrand`` maps nodes of
    shape ``(n, P, K)`` to an array ``(2, n, P, K)`` of both components and carries ``widths`` (``(n,)``
    largest panel widths).
    """
    lo = np.minimum(np.min(T, axis=1), tau)
    hi = np.maximum(np.max(T, axis=1), tau)
    panels = int(np.max(np.maximum(np.ceil((hi - lo) / integrand.widths), 1.0)))
    half = (hi - lo) / (2.0 * panels)
    coefficients, starts, centres, _ = _panel_coefficients(integrand, lo, half, panels)
    running = _evaluate_running(coefficients, starts, centres, half, np.concatenate([T, tau[:, None]], 1),
                                panels)
    return running[:, :, :-1] - running[:, :, -1:]


def uniform_grid(t) -> bool:
    """Whether ``t`` (sorted) is an equally spaced grid to rounding, containing ``t = 0`` in its span."""
    t = np.asarray(t, dtype=np.float64)
    if t.ndim != 1 or t.size < 2:
        return False
    first, last = float(t[0]), float(t[-1])
    if not first <= 0.0 <= last:
        return False
    deviation = np.arange(t.size) * ((last - first) / (t.size - 1))
    deviation += first - t
    return float(np.abs(deviation, out=deviation).max()) <= 16.0 * _EPS * max(-first, last)


def _clamp(x):
    return np.minimum(np.maximum(x, -T_CUT), T_CUT)  # np.clip is several times slower on small arrays


def _grid_layout(step_T, widths, intervals: int):
    """Shared panels of a uniform grid: ``group`` sample intervals per panel, or ``split`` panels per
    interval, the finest any solution needs."""
    ratio = step_T / widths
    largest = float(ratio.max())
    if largest > 1.0:
        return 1, math.ceil(largest)
    return max(min(math.floor(1.0 / max(largest, 1e-300)), intervals), 1), 1


def _running_integral_grid(integrand, T0, step_T, tau, m: int, group: int, split: int):
    """The running integral ``(2, n, m)`` from ``tau`` at the samples ``T0 + k step_T`` of a uniform grid.

    Panel edges fall on the samples (``group`` intervals per panel, or ``split`` panels per interval), so
    all samples share the same local coordinates and the evaluation is one small matrix product.
    """
    n = T0.shape[0]
    panels = -(-(m - 1) * split // group)
    half = 0.5 * step_T * group / split
    # tau: the running integral at its panel's left edge plus one Gauss rule from that edge to tau,
    # whose nodes join the panels' in one evaluation of the integrand
    index = np.minimum(np.maximum(np.floor((tau - T0) / (2.0 * half)), 0.0), panels - 1).astype(np.int64)
    edge = T0 + 2.0 * half * index
    part = 0.5 * (tau - edge)
    extra = (edge + part)[:, None] + part[:, None] * _NODES  # (n, K)
    coefficients, starts, centres, extra_values = _panel_coefficients(integrand, T0, half, panels, extra)
    if group == 1:
        at_samples = starts[:, :, ::split][:, :, :m]
    else:
        grid = np.empty((2, n, panels + 1, group))  # sample p * group + j at [p, j]; the last at [panels, 0]
        np.matmul(coefficients, _group_basis_T(group), out=grid[:, :, :panels])
        grid[:, :, :panels] += starts[:, :, :-1, None]
        grid[:, :, panels, 0] = starts[:, :, -1]
        at_samples = grid.reshape(2, n, -1)[:, :, :m]
    at_tau = starts[:, np.arange(n), index] + part * (extra_values @ _WEIGHTS)
    return at_samples - at_tau[:, :, None]


def transition_state_arrays(A, tau0, sigma, alpha, beta, c1, c2, Z, L1, D, phi0, x0, y0, t, engine="numpy"):
    """``(omega, v1, phi, x, y)`` of many transition-regime solutions at once, each ``(n, m)``.

    Every argument but ``t`` is an ``(n,)`` array (the constants of :class:`ExplicitSolution`, the
    inertia's ``Z, L1, D`` and the initial configuration); ``t`` is ``(m,)`` (shared) or ``(n, m)``.
    ``Z = 0`` and ``Z != 0`` solutions may be mixed. ``omega, v1`` are eq. (sol), ``phi`` eq. (phi's)
    (``tanh``, ``sech``, ``gd`` and ``log cosh`` from one exponential, see :func:`_heading_terms`);
    a uniform grid spanning ``t = 0`` takes the panel-per-samples path of the quadrature
    (:func:`_running_integral_grid`), any other grid the clamped general one. ``engine="numba"`` runs the
    grid path compiled (:mod:`hydrosleigh.sleigh._fast`, the optional extra ``[fast]``).
    """
    columns = np.array([A, tau0, sigma, alpha, beta, c1, c2, Z, L1, D, phi0, x0, y0], dtype=np.float64)
    return _state_from_columns(columns.reshape(13, -1), np.asarray(t, dtype=np.float64), engine)


def _state_from_columns(columns: np.ndarray, t: np.ndarray, engine: str):
    """:func:`transition_state_arrays` for the constants stacked as rows of ``columns`` ``(13, n)``.

    Near-classical solutions (see :func:`near_classical`) get their positions again by
    :func:`_near_classical_positions`, free of the cancellation of the point-C form."""
    state = _state_from_columns_c(columns, t, engine)
    if columns.shape[1] == 1:  # one solution: the test in floats (NumPy calls on 1-element arrays cost more)
        rows = np.zeros(1 if near_classical(*(float(columns[k, 0]) for k in (4, 6, 7, 8))) else 0, dtype=np.intp)
    else:
        rows = np.flatnonzero(near_classical(columns[4], columns[6], columns[7], columns[8]))
    if rows.size:
        x, y = _near_classical_positions(columns[:, rows], t if t.ndim == 1 else t[rows])
        state[3][rows] = x
        state[4][rows] = y
    return state


def near_classical(beta, c2, Z, L1):
    """Whether ``Z != 0`` and the point C lies much farther from P than the path of the transition goes
    (floats or arrays).

    There ``P = C + (L1/Z)(sin phi, -cos phi)`` subtracts two numbers of the size of the limit radius
    ``|L1/Z|`` to get a position of the size of the path (at most ``2 T_CUT |beta| + pi |c2|`` inside the
    window): it loses ``log10 |L1/Z| / path`` digits. Those rows integrate P itself instead.
    """
    return (Z != 0.0) & (abs(L1) > abs(Z) * (2.0 * T_CUT * abs(beta) + math.pi * abs(c2)))


def _near_classical_positions(columns: np.ndarray, t: np.ndarray):
    """``x, y`` integrating ``v1 (cos phi, sin phi)`` inside ``|T| <= T_CUT`` and continuing past it along
    the limit circle by its exact chord ``2 (-L1/Z) sin(dphi/2)`` in the direction ``phi_cut + dphi/2``, with
    ``dphi = phi(T) - phi(T_cut)`` from its closed form (``alpha (-L1/Z) = beta``: no large factors)."""
    A, tau0, sigma, alpha, beta, c1, c2, Z, L1, D, phi0, x0, y0 = columns[:, :, None]
    sigma_c1, sigma_c2, offset_phi, offset = _derived_constants(columns)[:4, :, None]
    integrand = _Integrand(sigma_c1, alpha, offset_phi, np.ones_like(sigma_c1, dtype=bool), beta, sigma_c2)
    T = A * t + tau0
    T_cut = _clamp(T)
    drift = _running_integral_general(integrand, T_cut, _clamp(tau0[:, 0]))
    x, y = x0 + drift[0], y0 + drift[1]
    phi_cut = _heading_terms(T_cut, sigma_c1, alpha, offset_phi, False)[0]
    beyond, inside = np.abs(T), np.abs(T_cut)
    d_log_cosh = (beyond - inside) + (np.log1p(np.exp(-2.0 * beyond)) - np.log1p(np.exp(-2.0 * inside)))
    d_phi = alpha * d_log_cosh + sigma_c1 * (gudermannian(T) - gudermannian(T_cut))
    chord = offset * 2.0 * np.sin(0.5 * d_phi)
    middle = phi_cut + 0.5 * d_phi
    return x + chord * np.cos(middle), y + chord * np.sin(middle)


def _state_from_columns_c(columns: np.ndarray, t: np.ndarray, engine: str):
    """The point-C form of :func:`_state_from_columns` (P integrated directly for ``Z = 0``)."""
    if engine == "numba":
        fast = _numba_states(np.ascontiguousarray(columns.T), t)
        if fast is not None:
            state, skipped = fast
            if np.any(skipped):
                rows = np.flatnonzero(skipped)
                rest = _state_from_columns_c(columns[:, rows], t, "numpy")
                for full, part in zip(state, rest, strict=True):
                    full[rows] = part
            return tuple(state)
    elif engine != "numpy":
        raise HydrosleighError(f"engine must be 'numpy' or 'numba', got {engine!r}")
    groups = _memory_groups(columns, t)
    if groups is not None:  # solutions of very different panel needs: bounded memory, group by group
        state = [np.empty((columns.shape[1], t.shape[-1])) for _ in range(5)]
        for rows in groups:
            part = _state_from_columns_c(columns[:, rows], t if t.ndim == 1 else t[rows], "numpy")
            for full, values in zip(state, part, strict=True):
                full[rows] = values
        return tuple(state)
    A, tau0, sigma, alpha, beta, c1, c2, Z, L1, D, phi0, x0, y0 = columns[:, :, None]
    sigma_c1, sigma_c2, offset_phi, offset, scale, x_const, y_const = _derived_constants(columns)[:, :, None]
    line = Z == 0.0
    T = A * t + tau0  # (n, m)
    phi, sech, tanh = _heading_terms(T, sigma_c1, alpha, offset_phi, True)
    omega = A * (alpha * tanh + sigma_c1 * sech)
    v1 = A * (beta * tanh + sigma_c2 * sech)
    integrand = _Integrand(sigma_c1, alpha, offset_phi, line, beta, sigma_c2)
    drift = _drift(integrand, A[:, 0], tau0[:, 0], T, t)
    sin_phi, cos_phi = np.sin(phi), np.cos(phi)
    x = drift[0] * scale
    x += offset * sin_phi
    x += x_const
    y = drift[1] * scale
    y -= offset * cos_phi
    y += y_const
    if drift.clamped:  # Z = 0 past the cut: straight lines with the limit speed A beta sign(T)
        beyond = line & (np.abs(T) > T_CUT)
        if np.any(beyond):
            safe_A = np.where(A > 0.0, A, 1.0)
            travel = np.where(beyond, (T - np.clip(T, -T_CUT, T_CUT)) / safe_A * (A * beta * np.sign(T)), 0.0)
            x = x + travel * cos_phi
            y = y + travel * sin_phi
    return omega, v1, phi, x, y


def transition_configuration_arrays(A, tau0, sigma, alpha, beta, c1, c2, Z, L1, D, phi0, x0, y0, t):
    """``(phi, x, y)`` of :func:`transition_state_arrays`."""
    return transition_state_arrays(A, tau0, sigma, alpha, beta, c1, c2, Z, L1, D, phi0, x0, y0, t)[2:]


class _Integrand:
    """``w(s) (cos phi(s), sin phi(s))`` with ``w = sech s`` (the point C, ``Z != 0``) or
    ``w = beta tanh s + sigma c2 sech s`` (the point P itself, ``Z = 0``); parameters are ``(n, 1)``."""

    def __init__(self, sigma_c1, alpha, offset_phi, line, beta, sigma_c2):
        k3 = lambda a: a[:, :, None]  # noqa: E731 - (n, 1) parameters against (n, P, K) nodes
        self.sigma_c1, self.alpha = k3(sigma_c1), k3(alpha)
        self.offset = k3(offset_phi)  # the constant part of phi(s)
        self.line, self.beta, self.sigma_c2 = k3(line), k3(beta), k3(sigma_c2)
        self.any_line = bool(line.any())
        self.widths = panel_widths(alpha[:, 0], sigma_c1[:, 0])

    def __call__(self, s):
        """The two components, stacked: ``(2,) + s.shape``."""
        angle, sech, tanh = _heading_terms(s, self.sigma_c1, self.alpha, self.offset, self.any_line)
        weight = np.where(self.line, self.beta * tanh + self.sigma_c2 * sech, sech) if self.any_line else sech
        values = np.empty((2,) + s.shape)
        np.cos(angle, out=values[0])
        np.sin(angle, out=values[1])
        values *= weight
        return values


class _Drift(np.ndarray):
    clamped = False


def _derived_constants(columns: np.ndarray) -> np.ndarray:
    """``sigma c1, sigma c2``, the constant of ``phi`` (``phi = Phi(T) + offset_phi``, eq. phi's), the body
    coordinate ``offset = -L1/Z`` of C and ``scale = sigma sqrt(D) / Z`` (0 and 1 for ``Z = 0``: P is
    integrated), and ``x_const, y_const`` (``P = x_const + scale drift + offset (sin phi, -cos phi)``),
    stacked ``(7, n)``. One solution is done in floats: a dozen NumPy calls on 1-element arrays would cost
    more than its whole quadrature's bookkeeping."""
    if columns.shape[1] == 1:
        return np.array(_derived_scalars(*columns[:, 0].tolist()), dtype=np.float64).reshape(7, 1)
    _A, tau0, sigma, alpha, _beta, c1, c2, Z, L1, D, phi0, x0, y0 = columns
    sigma_c1 = sigma * c1
    offset_phi = phi0 - (sigma_c1 * gudermannian(tau0) + alpha * log_cosh(tau0)) - LOG2 * alpha
    line = Z == 0.0
    safe_Z = np.where(line, 1.0, Z)
    offset = np.where(line, 0.0, -L1 / safe_Z)
    scale = np.where(line, 1.0, sigma * np.sqrt(D) / safe_Z)
    return np.stack([sigma_c1, sigma * c2, offset_phi, offset, scale, x0 - offset * np.sin(phi0),
                     y0 + offset * np.cos(phi0)])


def _derived_scalars(_A, tau0, sigma, alpha, _beta, c1, c2, Z, L1, D, phi0, x0, y0):
    """:func:`_derived_constants` of one solution, in floats (the same formulas)."""
    sigma_c1 = sigma * c1
    gd0 = 2.0 * math.atan(math.tanh(0.5 * tau0))  # special.gudermannian, special.log_cosh
    log_cosh0 = abs(tau0) + math.log1p(math.exp(-2.0 * abs(tau0))) - LOG2
    offset_phi = phi0 - (sigma_c1 * gd0 + alpha * log_cosh0) - LOG2 * alpha
    offset, scale = (0.0, 1.0) if Z == 0.0 else (-L1 / Z, sigma * math.sqrt(D) / Z)
    return (sigma_c1, sigma * c2, offset_phi, offset, scale, x0 - offset * math.sin(phi0),
            y0 + offset * math.cos(phi0))


def _memory_groups(columns: np.ndarray, t: np.ndarray):
    """Row groups, sorted by panel need, whose node arrays stay within ``NODE_BUDGET`` elements; ``None``
    when all solutions fit together. A solution's need is its count of clamped panels."""
    n = columns.shape[1]
    if n == 1:
        return None
    A, tau0, sigma, alpha, c1 = columns[0], columns[1], columns[2], columns[3], columns[5]
    low, high = (t.min(axis=-1), t.max(axis=-1)) if t.ndim == 2 else (t.min(), t.max())
    tau_c = _clamp(tau0)
    span = np.maximum(_clamp(A * high + tau0), tau_c) - np.minimum(_clamp(A * low + tau0), tau_c)
    need = (np.ceil(span / panel_widths(alpha, sigma * c1)) + 2.0) * 2.0  # the grid path takes <= 2x + 8
    if n * float(need.max()) * _NODES.size <= NODE_BUDGET:
        return None
    order = np.argsort(need, kind="stable")
    groups, start = [], 0
    for stop in range(1, n + 1):
        if stop == n or (stop + 1 - start) * need[order[stop]] * _NODES.size > NODE_BUDGET:
            groups.append(order[start:stop])
            start = stop
    return groups


def _grid_plan(A, tau0, t, widths):
    """``(group, split)`` of the panel-per-samples path when ``t`` is uniform and that path is not much
    dearer than the clamped general one (a coarse grid over a long span); else ``None``."""
    if not uniform_grid(t):
        return None
    m = t.shape[-1]
    first, last = float(t[0]), float(t[-1])
    group, split = _grid_layout(A * ((last - first) / (m - 1)), widths, m - 1)
    tau_c = _clamp(tau0)
    span = np.maximum(_clamp(A * last + tau0), tau_c) - np.minimum(_clamp(A * first + tau0), tau_c)
    general_panels = math.ceil(float((span / widths).max())) + 1.0
    return (group, split) if (m - 1) * split / group <= 2.0 * general_panels + 8.0 else None


def _drift(integrand, A, tau0, T, t):
    """The running integral ``int_{tau0}^{T}`` of the integrand, ``(2, n, m)``, by the cheaper path."""
    plan = _grid_plan(A, tau0, t, integrand.widths)
    if plan is not None:
        step_T = A * ((t[-1] - t[0]) / (t.shape[-1] - 1))
        return _running_integral_grid(integrand, T[:, 0], step_T, tau0, t.shape[-1], *plan).view(_Drift)
    drift = _running_integral_general(integrand, _clamp(T), _clamp(tau0))
    drift = drift.view(_Drift)
    drift.clamped = True
    return drift


def _numba_states(columns, t):
    """The compiled uniform-grid path (:mod:`hydrosleigh.sleigh._fast`) for the ``(n, 13)`` constants
    ``columns`` (as :func:`transition_state_arrays` takes them): ``(state, skipped)``, or ``None`` when
    ``t`` is not a uniform grid; rows in ``skipped`` need the general path."""
    try:
        from . import _fast
    except ImportError as exc:
        raise OptionalDependencyError("engine='numba' needs numba: pip install \"hydrosleigh[fast]\"") from exc
    if t.ndim != 1 or not _fast.uniform(t):
        return None
    n, m = columns.shape[0], t.size
    out = [np.empty((n, m)) for _ in range(5)]
    skipped = np.zeros(n, dtype=np.bool_)
    _fast.grid_states(columns, t, MAX_PANEL_WIDTH, PHASE_PER_PANEL, _NODES, _WEIGHTS, _ANTIDERIVATIVE_T, *out, skipped)
    return out, skipped


def _solution_columns(sol: ExplicitSolution, x0: float, y0: float) -> np.ndarray:
    inertia = sol.inertia
    return np.array([[sol.A], [sol.tau0], [sol.sigma], [sol.alpha], [sol.beta], [sol.c1], [sol.c2], [inertia.Z],
                     [inertia.L1], [inertia.D], [sol.phi0], [x0], [y0]], dtype=np.float64)


def transition_positions(sol: ExplicitSolution, t, x0: float, y0: float):
    """``(phi, x, y)`` at the times ``t`` for a solution in the transition regime."""
    return exact_state(sol, t, x0, y0)[2:]


def uniform_positions(omega, v1, t, phi0, x0, y0):
    """Uniform circular (or straight) motion with constant ``omega`` and ``v1``.

    ``x = x0 + v1 t cos(phi0 + omega t/2) sinc(omega t/2)`` (and ``sin`` for ``y``): exact, and without
    the cancellation of ``(v1/omega)(sin phi - sin phi0)`` when ``omega t`` is small. Broadcasts.
    """
    t = np.asarray(t, dtype=np.float64)
    half = 0.5 * omega * t
    factor = v1 * t * np.sinc(half / np.pi)
    mid = phi0 + half
    return phi0 + omega * t, x0 + factor * np.cos(mid), y0 + factor * np.sin(mid)


@functools.lru_cache(maxsize=1)
def numba_available() -> bool:
    """Whether the optional extra ``[fast]`` (numba) is installed and its kernel module imports."""
    try:
        from . import _fast  # noqa: F401
    except ImportError:
        return False
    return True


def exact_configuration(sol: ExplicitSolution, t, x0: float = 0.0, y0: float = 0.0):
    """``(phi, x, y)`` at the times ``t`` for any regime of the explicit solution."""
    if sol.regime == TRANSITION:
        return transition_positions(sol, t, x0, y0)
    return uniform_positions(sol.omega0, sol.v10, t, sol.phi0, x0, y0)


def exact_state(sol: ExplicitSolution, t, x0: float = 0.0, y0: float = 0.0, engine: str = "auto"):
    """``(omega, v1, phi, x, y)`` at the times ``t`` for any regime, sharing the work between them.

    Equal to ``sol.omega(t), sol.v1(t), sol.phi(t)`` and :func:`exact_configuration` to rounding.
    ``engine``: ``"numpy"``; ``"numba"``, the compiled uniform-grid path (the optional extra ``[fast]``;
    compiled once, then cached on disk); ``"auto"``, numba when it is installed.
    """
    if engine == "auto":
        engine = "numba" if numba_available() else "numpy"
    t = np.asarray(t, dtype=np.float64)
    if sol.regime != TRANSITION:
        phi, x, y = uniform_positions(sol.omega0, sol.v10, t, sol.phi0, x0, y0)
        return np.full(t.shape, sol.omega0), np.full(t.shape, sol.v10), phi, x, y
    state = _state_from_columns(_solution_columns(sol, x0, y0), t.reshape(-1), engine)
    return tuple(a[0].reshape(t.shape) for a in state)
