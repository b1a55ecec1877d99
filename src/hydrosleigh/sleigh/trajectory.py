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

import numpy as np

from .explicit import TRANSITION, ExplicitSolution
from .special import gudermannian, log_cosh

T_CUT = 40.0  # sech(40) = 8.5e-18
GAUSS_ORDER = 20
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


def _fast_heading_terms(s, sigma_c1, alpha):
    """``Phi(s) = sigma c1 gd(s) + alpha log cosh s`` and ``sech s``, ``tanh s`` from one exponential.

    Absolute accuracy ~1e-16 (enough for an integrand); uses ``gd(s) = sign(s)(pi/2 - 2 arctan e^{-|s|})``.
    """
    a = np.abs(s)
    e = np.exp(-a)
    e2 = e * e
    sign = np.sign(s)
    gd = sign * (_HALF_PI - 2.0 * np.arctan(e))
    lc = a + np.log1p(e2) - np.log(2.0)
    sech = 2.0 * e / (1.0 + e2)
    tanh = sign * (1.0 - e2) / (1.0 + e2)
    return sigma_c1 * gd + alpha * lc, sech, tanh


def _panel_widths(alpha, c1):
    """Panel width in ``T``: one unit, or one radian of ``phi`` (``|phi'(T)| <= |alpha| + |c1|``)."""
    return 1.0 / np.maximum(1.0, np.abs(alpha) + np.abs(c1))


def panel_counts(T_clamped, tau_clamped, alpha, c1):
    """Number of equal panels each solution needs over the span of its samples and ``tau0``."""
    lo = np.minimum(np.min(T_clamped, axis=-1), tau_clamped)
    hi = np.maximum(np.max(T_clamped, axis=-1), tau_clamped)
    return np.maximum(np.ceil((hi - lo) / _panel_widths(alpha, c1)), 1.0).astype(np.int64)


def _running_integral(integrand, T, tau, panels: int):
    """``int_{tau_i}^{T_ik} integrand_i(s) ds`` (two components) for solutions ``i`` and samples ``k``.

    Parameters
    ----------
    integrand : callable
        Maps nodes ``s`` of shape ``(n, P, K)`` to a pair of arrays of that shape.
    T : (n, m) array, clamped to ``[-T_CUT, T_CUT]``.
    tau : (n,) array, clamped likewise.
    panels : int
        ``P``, at least the largest of :func:`panel_counts`.
    """
    n = T.shape[0]
    lo = np.minimum(np.min(T, axis=1), tau)
    hi = np.maximum(np.max(T, axis=1), tau)
    half = (hi - lo) / (2.0 * panels)  # (n,)
    centres = lo[:, None] + half[:, None] * (2.0 * np.arange(panels) + 1.0)  # (n, P)
    nodes = centres[:, :, None] + half[:, None, None] * _NODES  # (n, P, K)
    rows = np.arange(n)[:, None]
    points = np.concatenate([T, tau[:, None]], axis=1)  # (n, m + 1)
    safe_half = np.where(half > 0.0, half, 1.0)[:, None]
    index = np.clip(np.floor((points - lo[:, None]) / (2.0 * safe_half)), 0, panels - 1).astype(np.int64)
    local = np.clip((points - np.take_along_axis(centres, index, axis=1)) / safe_half, -1.0, 1.0)
    basis = _legendre_values(local, GAUSS_ORDER)  # (n, m + 1, K + 1)
    result = []
    for values in integrand(nodes):
        coefficients = half[:, None, None] * (values @ _ANTIDERIVATIVE.T)  # (n, P, K + 1)
        totals = coefficients.sum(axis=2)  # antiderivative at +1: P_k(1) = 1
        starts = np.concatenate([np.zeros((n, 1)), np.cumsum(totals[:, :-1], axis=1)], axis=1)
        running = starts[rows, index] + np.einsum("nmk,nmk->nm", basis, coefficients[rows, index])
        result.append(running[:, :-1] - running[:, -1:])
    return result


def transition_configuration_arrays(A, tau0, sigma, alpha, beta, c1, c2, Z, L1, D, phi0, x0, y0, t,
                                    panels: int | None = None):
    """``(phi, x, y)`` of many transition-regime solutions at once; every argument but ``t`` is ``(n,)``.

    ``t`` is ``(m,)`` (shared) or ``(n, m)``; results are ``(n, m)``. Mixed ``Z = 0`` and ``Z != 0``
    solutions are allowed. ``panels`` defaults to the largest of :func:`panel_counts`.
    """
    A, tau0, sigma, alpha, beta, c1, c2, Z, L1, D, phi0, x0, y0 = (
        np.asarray(v, dtype=np.float64)[:, None]
        for v in (A, tau0, sigma, alpha, beta, c1, c2, Z, L1, D, phi0, x0, y0)
    )
    T = A * np.asarray(t, dtype=np.float64) + tau0  # (n, m)
    sigma_c1 = sigma * c1
    phase0 = sigma_c1 * gudermannian(tau0) + alpha * log_cosh(tau0)
    phi = phi0 + ((sigma_c1 * gudermannian(T) + alpha * log_cosh(T)) - phase0)  # as ExplicitSolution.phi
    T_clamped = np.clip(T, -T_CUT, T_CUT)
    tau_clamped = np.clip(tau0[:, 0], -T_CUT, T_CUT)
    if panels is None:
        panels = int(np.max(panel_counts(T_clamped, tau_clamped, alpha[:, 0], c1[:, 0])))
    line = Z == 0.0
    k3 = lambda a: a[:, :, None]  # noqa: E731 - (n, 1) parameters against (n, P, K) nodes

    def integrand(s):
        angle, sech, tanh = _fast_heading_terms(s, k3(sigma_c1), k3(alpha))
        angle = k3(phi0) + (angle - k3(phase0))
        weight = np.where(k3(line), k3(beta) * tanh + k3(sigma * c2) * sech, sech)
        return weight * np.cos(angle), weight * np.sin(angle)

    drift_x, drift_y = _running_integral(integrand, T_clamped, tau_clamped, panels)
    safe_Z = np.where(line, 1.0, Z)
    offset = np.where(line, 0.0, -L1 / safe_Z)  # body y-coordinate of C
    scale = np.where(line, 1.0, sigma * np.sqrt(D) / safe_Z)
    sin_phi, cos_phi = np.sin(phi), np.cos(phi)
    x = (x0 - offset * np.sin(phi0)) + scale * drift_x + offset * sin_phi
    y = (y0 + offset * np.cos(phi0)) + scale * drift_y - offset * cos_phi
    # Z = 0 past the cut: straight lines with the limit velocity A beta sign(T) (phi, v1 constant there)
    beyond = line & (np.abs(T) > T_CUT)
    if np.any(beyond):
        travel = np.where(beyond, (T - T_clamped) / np.where(A > 0.0, A, 1.0) * (A * beta * np.sign(T)), 0.0)
        x = x + travel * cos_phi
        y = y + travel * sin_phi
    return phi, x, y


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
