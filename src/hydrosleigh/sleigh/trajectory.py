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

The quadrature is composite Gauss--Legendre in ``T`` on equal panels no wider than one unit nor than one
radian of change of ``phi``. On each panel the integrand's interpolating polynomial at the Gauss nodes
is integrated exactly (its antiderivative in the Legendre basis), so the running integral at any sample
costs one polynomial evaluation, not a fresh quadrature: the integrand is evaluated at
``panels x GAUSS_ORDER`` nodes however many samples are asked for. The kernel
:func:`transition_configuration_arrays` is vectorised over many solutions at once (it serves
:mod:`hydrosleigh.batch`); a single trajectory is the batch of one.
"""

from __future__ import annotations

import functools

import numpy as np

from .explicit import TRANSITION, ExplicitSolution
from .special import LOG2, gudermannian, log_cosh

T_CUT = 40.0  # sech(40) = 8.5e-18
GAUSS_ORDER = 20
PHASE_PER_PANEL = 3.0  # radians of phi per panel at most (20 nodes resolve it to ~1e-15)
_NODES, _WEIGHTS = np.polynomial.legendre.leggauss(GAUSS_ORDER)
_HALF_PI = 0.5 * np.pi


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


def _legendre_values(x: np.ndarray, degree: int) -> np.ndarray:
    """``P_0(x) .. P_degree(x)`` stacked on a new last axis (three-term recurrence)."""
    out = np.empty(x.shape + (degree + 1,))
    out[..., 0] = 1.0
    out[..., 1] = x
    for k in range(1, degree):
        out[..., k + 1] = ((2 * k + 1) * x * out[..., k] - k * out[..., k - 1]) / (k + 1)
    return out


@functools.lru_cache(maxsize=64)
def _group_basis(group: int) -> np.ndarray:
    """``P_k`` at the local coordinates ``-1 + 2 j / group`` of the samples inside a panel."""
    basis = _legendre_values(-1.0 + 2.0 * np.arange(group) / group, GAUSS_ORDER)
    basis.flags.writeable = False
    return basis


def _fast_heading_terms(s, sigma_c1, alpha):
    """``Phi(s) = sigma c1 gd(s) + alpha log cosh s`` and ``sech s``, ``tanh s`` from one exponential.

    Absolute accuracy ~1e-16 (enough for an integrand); uses ``gd(s) = sign(s)(pi/2 - 2 arctan e^{-|s|})``.
    """
    a = np.abs(s)
    e = np.exp(-a)
    e2 = e * e
    sign = np.sign(s)
    gd = sign * (_HALF_PI - 2.0 * np.arctan(e))
    lc = a + np.log1p(e2) - LOG2
    sech = 2.0 * e / (1.0 + e2)
    tanh = sign * (1.0 - e2) / (1.0 + e2)
    return sigma_c1 * gd + alpha * lc, sech, tanh


def panel_widths(alpha, c1):
    """Largest panel width in ``T``: one unit (the poles of ``sech`` at ``+-i pi/2`` limit the
    convergence of Gauss--Legendre), and at most ``PHASE_PER_PANEL`` radians of ``phi``
    (``|phi'(T)| = |sigma c1 sech T + alpha tanh T| <= |alpha| + |c1|``)."""
    return 1.0 / np.maximum(1.0, (np.abs(alpha) + np.abs(c1)) / PHASE_PER_PANEL)


def _panel_coefficients(integrand, lo, half, panels: int):
    """Antiderivative coefficients on equal panels ``[lo + 2 p h, lo + 2 (p + 1) h]`` of each solution.

    Returns ``(coefficients, starts)``: ``coefficients`` ``(2, n, P, K + 1)`` are the Legendre
    coefficients (in the panel's local coordinate, scaled by ``h``) of ``int_{left edge}^s`` of the two
    integrand components; ``starts`` ``(2, n, P + 1)`` the running integral from ``lo`` at the edges.
    """
    n = lo.shape[0]
    centres = lo[:, None] + half[:, None] * (2.0 * np.arange(panels) + 1.0)  # (n, P)
    nodes = centres[:, :, None] + half[:, None, None] * _NODES  # (n, P, K)
    values = np.stack(integrand(nodes))  # (2, n, P, K)
    coefficients = half[None, :, None, None] * (values @ _ANTIDERIVATIVE.T)  # (2, n, P, K + 1)
    totals = coefficients.sum(axis=3)  # the antiderivative at +1: P_k(1) = 1
    starts = np.concatenate([np.zeros((2, n, 1)), np.cumsum(totals, axis=2)], axis=2)
    return coefficients, starts, centres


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
    shape ``(n, P, K)`` to a pair of arrays of that shape and carries the attribute ``widths`` (``(n,)``
    largest panel widths).
    """
    lo = np.minimum(np.min(T, axis=1), tau)
    hi = np.maximum(np.max(T, axis=1), tau)
    panels = int(np.max(np.maximum(np.ceil((hi - lo) / integrand.widths), 1.0)))
    half = (hi - lo) / (2.0 * panels)
    coefficients, starts, centres = _panel_coefficients(integrand, lo, half, panels)
    running = _evaluate_running(coefficients, starts, centres, half, np.concatenate([T, tau[:, None]], 1),
                                panels)
    return running[:, :, :-1] - running[:, :, -1:]


def uniform_grid(t) -> bool:
    """Whether ``t`` (sorted) is an equally spaced grid to rounding, containing ``t = 0`` in its span."""
    t = np.asarray(t, dtype=np.float64)
    if t.ndim != 1 or t.size < 2 or not t[0] <= 0.0 <= t[-1]:
        return False
    ideal = t[0] + np.arange(t.size) * ((t[-1] - t[0]) / (t.size - 1))
    return bool(np.max(np.abs(t - ideal)) <= 16.0 * np.finfo(np.float64).eps * max(-t[0], t[-1]))


def _grid_layout(step_T, widths, intervals: int):
    """Shared panels of a uniform grid: ``group`` sample intervals per panel, or ``split`` panels per
    interval, the finest any solution needs; ``None`` when the grid is too coarse (many empty panels)."""
    ratio = step_T / widths
    split = int(np.max(np.ceil(ratio))) if np.any(ratio > 1.0) else 1
    group = 1 if split > 1 else int(min(np.min(np.floor(1.0 / np.maximum(ratio, 1e-300))), intervals))
    return max(group, 1), split


def _running_integral_grid(integrand, T0, step_T, tau, m: int, group: int, split: int):
    """The running integral ``(2, n, m)`` from ``tau`` at the samples ``T0 + k step_T`` of a uniform grid.

    Panel edges fall on the samples (``group`` intervals per panel, or ``split`` panels per interval), so
    all samples share the same local coordinates and the evaluation is one small matrix product.
    """
    n = T0.shape[0]
    panels = -(-(m - 1) * split // group)
    half = 0.5 * step_T * group / split
    coefficients, starts, centres = _panel_coefficients(integrand, T0, half, panels)
    if group == 1:
        at_samples = starts[:, :, ::split][:, :, :m]
    else:
        inner = np.concatenate([starts[:, :, :-1, None] + coefficients @ _group_basis(group).T,
                                starts[:, :, -1:, None].repeat(group, axis=3)], axis=2)
        at_samples = inner.reshape(2, n, -1)[:, :, :m]
    # tau: the running integral at its panel's left edge plus one Gauss rule from that edge to tau
    index = np.clip(np.floor((tau - T0) / (2.0 * half)), 0, panels - 1).astype(np.int64)
    edge = T0 + 2.0 * half * index
    part = 0.5 * (tau - edge)
    nodes = (edge + part)[:, None] + part[:, None] * _NODES  # (n, K)
    pieces = np.stack(integrand(nodes[:, None, :]))[:, :, 0, :] @ _WEIGHTS  # (2, n)
    at_tau = starts[:, np.arange(n), index] + part * pieces
    return at_samples - at_tau[:, :, None]


def transition_configuration_arrays(A, tau0, sigma, alpha, beta, c1, c2, Z, L1, D, phi0, x0, y0, t):
    """``(phi, x, y)`` of many transition-regime solutions at once, each ``(n, m)``.

    Every argument but ``t`` is an ``(n,)`` array (the constants of :class:`ExplicitSolution`, the
    inertia's ``Z, L1, D`` and the initial configuration); ``t`` is ``(m,)`` (shared) or ``(n, m)``.
    ``Z = 0`` and ``Z != 0`` solutions may be mixed. A uniform grid spanning ``t = 0`` takes the panel-per-samples path
    (:func:`_running_integral_grid`), any other grid the clamped general one.
    """
    A, tau0, sigma, alpha, beta, c1, c2, Z, L1, D, phi0, x0, y0 = (
        np.asarray(v, dtype=np.float64)[:, None]
        for v in (A, tau0, sigma, alpha, beta, c1, c2, Z, L1, D, phi0, x0, y0)
    )
    t = np.asarray(t, dtype=np.float64)
    T = A * t + tau0  # (n, m)
    sigma_c1 = sigma * c1
    phase0 = sigma_c1 * gudermannian(tau0) + alpha * log_cosh(tau0)
    phi = phi0 + ((sigma_c1 * gudermannian(T) + alpha * log_cosh(T)) - phase0)  # as ExplicitSolution.phi
    line = Z == 0.0
    integrand = _Integrand(sigma_c1, alpha, phase0, phi0, line, beta, sigma * c2)
    drift = _drift(integrand, A[:, 0], tau0[:, 0], T, t)
    safe_Z = np.where(line, 1.0, Z)
    offset = np.where(line, 0.0, -L1 / safe_Z)  # body y-coordinate of C
    scale = np.where(line, 1.0, sigma * np.sqrt(D) / safe_Z)
    sin_phi, cos_phi = np.sin(phi), np.cos(phi)
    x = (x0 - offset * np.sin(phi0)) + scale * drift[0] + offset * sin_phi
    y = (y0 + offset * np.cos(phi0)) + scale * drift[1] - offset * cos_phi
    if drift.clamped:  # Z = 0 past the cut: straight lines with the limit speed A beta sign(T)
        beyond = line & (np.abs(T) > T_CUT)
        if np.any(beyond):
            safe_A = np.where(A > 0.0, A, 1.0)
            travel = np.where(beyond, (T - np.clip(T, -T_CUT, T_CUT)) / safe_A * (A * beta * np.sign(T)), 0.0)
            x = x + travel * cos_phi
            y = y + travel * sin_phi
    return phi, x, y


class _Integrand:
    """``w(s) (cos phi(s), sin phi(s))`` with ``w = sech s`` (the point C, ``Z != 0``) or
    ``w = beta tanh s + sigma c2 sech s`` (the point P itself, ``Z = 0``); parameters are ``(n, 1)``."""

    def __init__(self, sigma_c1, alpha, phase0, phi0, line, beta, sigma_c2):
        k3 = lambda a: a[:, :, None]  # noqa: E731 - (n, 1) parameters against (n, P, K) nodes
        self.sigma_c1, self.alpha, self.phase0, self.phi0 = k3(sigma_c1), k3(alpha), k3(phase0), k3(phi0)
        self.line, self.beta, self.sigma_c2 = k3(line), k3(beta), k3(sigma_c2)
        self.any_line = bool(np.any(line))
        self.widths = panel_widths(alpha[:, 0], sigma_c1[:, 0])

    def __call__(self, s):
        angle, sech, tanh = _fast_heading_terms(s, self.sigma_c1, self.alpha)
        angle = self.phi0 + (angle - self.phase0)
        weight = np.where(self.line, self.beta * tanh + self.sigma_c2 * sech, sech) if self.any_line else sech
        return weight * np.cos(angle), weight * np.sin(angle)


class _Drift(np.ndarray):
    clamped = False


def _drift(integrand, A, tau0, T, t):
    """The running integral ``int_{tau0}^{T}`` of the integrand, ``(2, n, m)``, by the cheaper path."""
    m = t.shape[-1]
    clamped_T = np.clip(T, -T_CUT, T_CUT)
    tau_c = np.clip(tau0, -T_CUT, T_CUT)
    if uniform_grid(t):
        step_T = A * ((t[-1] - t[0]) / (m - 1))
        group, split = _grid_layout(step_T, integrand.widths, m - 1)
        span = np.maximum(np.max(clamped_T, axis=1), tau_c) - np.minimum(np.min(clamped_T, axis=1), tau_c)
        general_panels = np.max(np.ceil(span / integrand.widths)) + 1.0
        if (m - 1) * split / group <= 2.0 * general_panels + 8.0:
            drift = _running_integral_grid(integrand, T[:, 0], step_T, tau0, m, group, split)
            return drift.view(_Drift)
    drift = _running_integral_general(integrand, clamped_T, tau_c).view(_Drift)
    drift.clamped = True
    return drift


def transition_positions(sol: ExplicitSolution, t, x0: float, y0: float):
    """``(phi, x, y)`` at the times ``t`` for a solution in the transition regime."""
    t = np.asarray(t, dtype=np.float64)
    inertia = sol.inertia
    phi, x, y = transition_configuration_arrays(
        *([v] for v in (sol.A, sol.tau0, sol.sigma, sol.alpha, sol.beta, sol.c1, sol.c2, inertia.Z,
                        inertia.L1, inertia.D, sol.phi0, x0, y0)),
        t.reshape(-1),
    )
    return phi[0].reshape(t.shape), x[0].reshape(t.shape), y[0].reshape(t.shape)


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


def exact_configuration(sol: ExplicitSolution, t, x0: float = 0.0, y0: float = 0.0):
    """``(phi, x, y)`` at the times ``t`` for any regime of the explicit solution."""
    if sol.regime == TRANSITION:
        return transition_positions(sol, t, x0, y0)
    return uniform_positions(sol.omega0, sol.v10, t, sol.phi0, x0, y0)
