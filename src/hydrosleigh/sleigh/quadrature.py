"""The NumPy engine's quadrature of the point C (or P), vectorised over many solutions.

Composite Gauss--Legendre (:data:`~hydrosleigh.kernels.positions.GAUSS_ORDER` = 20 nodes) in ``T`` on equal
panels no wider than :func:`~hydrosleigh.kernels.positions.panel_width`. On each panel the integrand's
interpolating polynomial at the nodes is integrated exactly (its antiderivative in the Legendre basis), so
the running integral at any sample costs one polynomial evaluation, not a fresh quadrature: the integrand
(:func:`~hydrosleigh.kernels.positions.integrand`) is evaluated at ``panels x GAUSS_ORDER`` nodes however
many samples are asked for. On a uniform time grid spanning ``t = 0`` the panel edges fall on the samples,
so every sample has the same local coordinate and the evaluation is one small matrix product
(:func:`running_integral_grid`); other grids use clamped panels over the samples' span
(:func:`running_integral_general`).
"""

from __future__ import annotations

import functools
from typing import NamedTuple

import numpy as np

from .._threads import matmul
from ..kernels import positions as kp

__all__ = ["ANTIDERIVATIVE_T", "antiderivative_matrix", "Integrand", "Layout", "choose_layout", "general_panels",
           "grid_plan", "running_integral", "running_integral_general", "running_integral_grid"]

NODES, WEIGHTS = np.polynomial.legendre.leggauss(kp.GAUSS_ORDER)


def antiderivative_matrix(nodes: np.ndarray, weights: np.ndarray) -> np.ndarray:
    """Matrix ``Q`` (``(K+1) x K``): values at the ``K`` Gauss nodes on ``[-1, 1]`` -> Legendre
    coefficients of the antiderivative ``int_{-1}^x`` of their interpolating polynomial."""
    order = nodes.size
    vander = np.polynomial.legendre.legvander(nodes, order - 1)  # (K, K): P_k(x_j)
    to_coefficients = (np.arange(order) + 0.5)[:, None] * (vander * weights[:, None]).T  # discrete orthogonality
    integrate = np.stack(
        [np.polynomial.legendre.legint(np.eye(order)[k], lbnd=-1.0) for k in range(order)], axis=1
    )  # (K+1, K)
    return integrate @ to_coefficients


ANTIDERIVATIVE_T = np.ascontiguousarray(antiderivative_matrix(NODES, WEIGHTS).T)
# with a last column of row sums: the antiderivative at +1 (P_k(1) = 1)
_ANTIDERIVATIVE_TOTAL = np.concatenate([ANTIDERIVATIVE_T, ANTIDERIVATIVE_T.sum(axis=1, keepdims=True)], axis=1)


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
    basis = np.ascontiguousarray(_legendre_values(-1.0 + 2.0 * np.arange(group) / group, kp.GAUSS_ORDER).T)
    basis.flags.writeable = False
    return basis


class Integrand:
    """:func:`~hydrosleigh.kernels.positions.integrand` of ``n`` solutions, parameters ``(n,)`` or ``(n, 1)``
    (or floats for one), called on nodes ``(n, P, K)``; returns both components stacked, ``(2, n, P, K)``."""

    def __init__(self, sigma_c1, alpha, offset_phi, line, beta, sigma_c2):
        values = (sigma_c1, alpha, offset_phi, line, beta, sigma_c2)
        # one solution: floats broadcast as they are (tested one by one: a generator costs more than the test)
        if (isinstance(line, bool) and isinstance(sigma_c1, float) and isinstance(alpha, float)
                and isinstance(offset_phi, float) and isinstance(beta, float) and isinstance(sigma_c2, float)):
            self.args, self.any_line = values, bool(line)
            self.widths = np.full(1, kp.panel_width(alpha, sigma_c1))
            return
        k3 = lambda a: np.reshape(a, (-1, 1, 1))  # noqa: E731 - (n,) parameters against (n, P, K) nodes
        self.args = tuple(k3(a) for a in values)
        self.any_line = bool(np.any(line))
        self.widths = np.reshape(kp.panel_width(alpha, sigma_c1), -1)

    def __call__(self, s):
        return np.stack(self.components(s))

    def components(self, s):
        """The two components at the nodes ``s``, as two arrays of the shape of ``s`` (not stacked: no copy)."""
        if self.any_line:
            return kp.integrand(s, *self.args)
        return kp.c_integrand(s, *self.args[:3])


def _panel_nodes(lo, half, panels: int, extra=None, origin=None):
    """Gauss nodes ``(n, P [+ 1], K)`` of equal panels ``[lo + 2 p h, lo + 2 (p + 1) h]`` of each solution, or
    with ``origin = (at, first)`` (``(n,)`` each) of ``[at + 2 (p - first) h, at + 2 (p - first + 1) h]``: the
    panels counted from the left edge ``at`` of panel ``first``, so that those near it sit where ``at`` is to
    its own rounding, not to that of ``lo``. The optional ``extra`` nodes ``(n, K)`` are row ``P``. Returns the
    nodes and the panels' centres ``(n, P)``."""
    n, K = lo.shape[0], NODES.size
    if origin is None:
        centres = lo[:, None] + half[:, None] * (2.0 * np.arange(panels) + 1.0)  # (n, P)
    else:
        at, first = origin
        centres = at[:, None] + half[:, None] * (2.0 * (np.arange(panels)[None, :] - first[:, None]) + 1.0)
    nodes = np.empty((n, panels + (extra is not None), K))
    np.add(centres[:, :, None], half[:, None, None] * NODES, out=nodes[:, :panels])
    if extra is not None:
        nodes[:, panels] = extra
    return nodes, centres


def _panel_sums(values, half, weights):
    """``h`` times the products of the integrand's two components ``values`` (two ``(n, R, K)`` arrays, at each
    panel's nodes) with the columns of ``weights`` ``(K, w)``: ``(2, n, R, w)`` (a matrix product over every row
    of each component: no copy of them)."""
    (n, rows, K), w = values[0].shape, weights.shape[1]
    flat = np.empty((2, n * rows, w))
    matmul(values[0].reshape(-1, K), weights, out=flat[0])
    matmul(values[1].reshape(-1, K), weights, out=flat[1])
    flat = flat.reshape(2, n, rows, w)
    flat *= half[None, :, None, None]
    return flat


def _starts(totals):
    """The running integral at the panel edges ``(2, n, P + 1)`` from the panels' integrals ``(2, n, P)``."""
    starts = np.zeros(totals.shape[:2] + (totals.shape[2] + 1,))
    totals.cumsum(axis=2, out=starts[:, :, 1:])
    return starts


def _panel_coefficients(integrand, lo, half, panels: int):
    """Antiderivative coefficients on the equal panels of :func:`_panel_nodes`.

    Returns ``(coefficients, starts, centres)``: ``coefficients`` ``(2, n, P, K + 1)`` are the Legendre
    coefficients (in the panel's local coordinate, scaled by ``h``) of ``int_{left edge}^s`` of the two integrand
    components; ``starts`` ``(2, n, P + 1)`` the running integral from the first panel's left edge at the edges.
    """
    nodes, centres = _panel_nodes(lo, half, panels)
    # one product gives the antiderivative's coefficients and, in the last column, its value at +1
    flat = _panel_sums(integrand.components(nodes), half, _ANTIDERIVATIVE_TOTAL)  # (2, n, P, K + 2)
    return flat[..., :-1], _starts(flat[..., -1]), centres


def _evaluate_running(coefficients, starts, centres, half, points, panels):
    """The running integral at arbitrary ``points`` ``(n, r)`` inside the panels: ``(2, n, r)``."""
    n = points.shape[0]
    lo = centres[:, :1] - half[:, None]
    safe_half = np.where(half > 0.0, half, 1.0)[:, None]
    index = np.clip(np.floor((points - lo) / (2.0 * safe_half)), 0, panels - 1).astype(np.int64)
    local = np.clip((points - np.take_along_axis(centres, index, axis=1)) / safe_half, -1.0, 1.0)
    basis = _legendre_values(local, kp.GAUSS_ORDER)  # (n, r, K + 1)
    rows = np.arange(n)[:, None]
    picked = coefficients[:, rows, index]  # (2, n, r, K + 1)
    return starts[:, rows, index] + np.einsum("nrk,cnrk->cnr", basis, picked)


def general_panels(low, high, tau, widths) -> int:
    """The count of panels that :func:`running_integral_general` takes for every solution: the most any needs
    over its window from ``min(low, tau)`` to ``max(high, tau)`` (all ``(n,)``, clamped), at least one."""
    return int(np.max(np.maximum(np.ceil((np.maximum(high, tau) - np.minimum(low, tau)) / widths), 1.0)))


def running_integral_general(integrand, T, tau, panels: int | None = None):
    """``int_{tau_i}^{T_ik} integrand_i(s) ds`` (two components, ``(2, n, m)``) for any samples.

    ``T`` ``(n, m)`` and ``tau`` ``(n,)`` are already clamped to ``[-T_CUT, T_CUT]``; ``panels`` (default
    :func:`general_panels` of these solutions) may be that of a larger set they belong to.
    """
    lo = np.minimum(np.min(T, axis=1), tau)
    hi = np.maximum(np.max(T, axis=1), tau)
    if panels is None:
        panels = general_panels(lo, hi, tau, integrand.widths)
    half = (hi - lo) / (2.0 * panels)
    coefficients, starts, centres = _panel_coefficients(integrand, lo, half, panels)
    running = _evaluate_running(coefficients, starts, centres, half, np.concatenate([T, tau[:, None]], 1),
                                panels)
    return running[:, :, :-1] - running[:, :, -1:]


def grid_plan(A, tau0, t, widths):
    """``(group, split)`` of the panel-per-samples path when ``t`` is uniform and that path is not much
    dearer than the clamped general one for every solution; else ``None``. One layout serves all: the
    finest any solution needs."""
    if t.ndim != 1 or not kp.uniform(t):
        return None
    m = t.shape[-1]
    first, last = float(t[0]), float(t[-1])
    ratio = A * ((last - first) / (m - 1)) / widths
    group, split = kp.grid_layout(float(ratio.max()), float(m - 1))
    span = kp.window_span(A * first + tau0, A * last + tau0, tau0)
    general = float((span / widths).max())
    if not kp.grid_is_cheaper(m - 1.0, group, split, general, 1.0):
        return None
    return int(group), int(split)


def running_integral_grid(integrand, T, step_T, tau, group: int, split: int):
    """The running integral ``(2, n, m)`` from ``tau`` at the samples ``T`` ``(n, m)`` of a uniform grid of step
    ``step_T``.

    Panel edges fall on the samples (``group`` intervals per panel, or ``split`` panels per interval), so
    all samples share the same local coordinates and the evaluation is one small matrix product. The edges are
    counted from the sample at the left edge of ``tau``'s panel: near the transition the panels then sit where
    the samples are to the rounding of ``T`` there, not to that of the first sample (up to 1e-14 in ``T`` at
    ``|T| ~ 20``, and the drift of C with it, times ``sqrt(D)/Z``).
    """
    n, m = T.shape
    T0 = T[:, 0]
    panels = -(-(m - 1) * split // group)
    half = 0.5 * step_T * group / split
    # tau: the running integral at its panel's left edge plus one Gauss rule from that edge to tau,
    # whose nodes join the panels' in one evaluation of the integrand
    index = np.minimum(np.maximum(np.floor((tau - T0) / (2.0 * half)), 0.0), panels - 1).astype(np.int64)
    sample = np.minimum((index // split) * group, m - 1)  # at the left edge of tau's panel, or of its interval
    at = T[np.arange(n), sample]
    first = sample * split // group
    index = np.minimum(np.maximum(first + np.floor((tau - at) / (2.0 * half)), 0.0), panels - 1).astype(np.int64)
    edge = at + 2.0 * half * (index - first)
    part = 0.5 * (tau - edge)
    extra = (edge + part)[:, None] + part[:, None] * NODES  # (n, K)
    nodes, _ = _panel_nodes(T0, half, panels, extra, (at, first))
    values = integrand.components(nodes)  # (n, P + 1, K) each: row P at the extra nodes
    at_extra = np.empty((2, n))
    np.matmul(values[0][:, panels], WEIGHTS, out=at_extra[0])
    np.matmul(values[1][:, panels], WEIGHTS, out=at_extra[1])
    flat = _panel_sums(values, half, _ANTIDERIVATIVE_TOTAL)  # (2, n, P + 1, K + 2): row P unused
    starts = _starts(flat[:, :, :panels, -1])
    at_tau = starts[:, np.arange(n), index] + part * at_extra
    if group == 1:
        return starts[:, :, ::split][:, :, :m] - at_tau[:, :, None]
    grid = np.empty((2, n, panels + 1, group))  # sample p * group + j at [p, j]; the last at [panels, 0]
    matmul(flat[:, :, :panels, :-1], _group_basis_T(group), out=grid[:, :, :panels])
    grid[:, :, :panels] += starts[:, :, :-1, None]
    grid[:, :, panels, 0] = starts[:, :, -1]
    at_samples = grid.reshape(2, n, -1)[:, :, :m]
    at_samples -= at_tau[:, :, None]  # in the grid, which is this call's own: no second (2, n, m) array
    return at_samples


class Layout(NamedTuple):
    """The panels of a set of solutions: ``plan`` ``(group, split)`` of the panel-per-samples path
    (:func:`grid_plan`), or ``None`` and the count of clamped ``panels`` of the general one."""

    plan: tuple[int, int] | None
    panels: int

    def nodes_per_row(self, m: int) -> int:
        """The largest temporaries of :func:`running_integral` per solution on ``m`` samples, in floats: the
        integrand's nodes, and on the general path its Legendre values and coefficients at each sample."""
        K = NODES.size
        if self.plan is not None:
            group, split = self.plan
            return (-(-(m - 1) * split // group) + 1) * K
        return self.panels * K + 3 * (m + 1) * (K + 1)


def choose_layout(A, tau0, widths, t) -> Layout:
    """The :class:`Layout` of :func:`running_integral` for all the solutions ``(n,)`` of panel ``widths`` on the
    times ``t`` (``(m,)`` or ``(n, m)``): the grid path's where it applies, else the general path's panels over
    the widest clamped window (``T = A t + tau0`` is monotone in ``t``: its ends are those of ``t``). Rows of
    the solutions run on it give, each, their values in one call on all of them."""
    plan = grid_plan(A, tau0, t, widths)
    if plan is not None:
        return Layout(plan, 0)
    low, high = (t.min(axis=-1), t.max(axis=-1)) if t.ndim == 2 else (t.min(), t.max())
    return Layout(None, general_panels(kp.clamp(A * low + tau0), kp.clamp(A * high + tau0), kp.clamp(tau0), widths))


def running_integral(integrand, A, tau0, T, t, layout: Layout):
    """The running integral ``int_{tau0}^{T}`` of the integrand, ``(2, n, m)``, on the ``layout``, and whether it
    was clamped to ``|T| <= T_CUT`` (the general path)."""
    if layout.plan is not None:
        step_T = A * ((t[-1] - t[0]) / (t.shape[-1] - 1))
        return running_integral_grid(integrand, T, step_T, tau0, *layout.plan), False
    return running_integral_general(integrand, kp.clamp(T), kp.clamp(tau0), layout.panels), True
