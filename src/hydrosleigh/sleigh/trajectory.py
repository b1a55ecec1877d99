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
The quadrature is composite Gauss--Legendre in ``T`` on panels no wider than one unit nor than one
oscillation of ``phi``.
"""

from __future__ import annotations

import numpy as np

from .explicit import TRANSITION, ExplicitSolution
from .special import sech

T_CUT = 40.0  # sech(40) = 8.5e-18
GAUSS_ORDER = 20
_NODES, _WEIGHTS = np.polynomial.legendre.leggauss(GAUSS_ORDER)


def _cumulative_integral(integrand, T_samples, T_start, panel_width):
    """``int_{T_start}^{T_k} integrand(s) ds`` for each sample, by composite Gauss--Legendre.

    ``integrand`` maps an array of ``s`` to an array of shape ``s.shape + (2,)``.
    """
    lo = min(float(np.min(T_samples)), T_start)
    hi = max(float(np.max(T_samples)), T_start)
    count = max(int(np.ceil((hi - lo) / panel_width)), 1)
    edges = np.unique(np.concatenate([np.linspace(lo, hi, count + 1), T_samples, [T_start]]))
    half = 0.5 * np.diff(edges)
    mid = 0.5 * (edges[1:] + edges[:-1])
    nodes = mid[:, None] + half[:, None] * _NODES[None, :]
    panel = np.einsum("pn,pnk->pk", half[:, None] * _WEIGHTS[None, :], integrand(nodes))
    cumulative = np.concatenate([np.zeros((1, 2)), np.cumsum(panel, axis=0)])
    at = lambda values: cumulative[np.searchsorted(edges, values)]  # noqa: E731 - exact edge lookup
    return at(T_samples) - at(np.array([T_start]))[0]


def _panel_width(sol: ExplicitSolution) -> float:
    # phi'(T) = sigma c1 sech T + alpha tanh T: one panel per unit of phase change
    return 1.0 / max(1.0, abs(sol.alpha) + abs(sol.c1))


def transition_positions(sol: ExplicitSolution, t, x0: float, y0: float):
    """``(phi, x, y)`` at the times ``t`` for a solution in the transition regime."""
    t = np.asarray(t, dtype=np.float64)
    T = sol.phase(t)
    phi = sol.phi(t)
    Z, L1, D = sol.inertia.Z, sol.inertia.L1, sol.inertia.D
    T_clamped = np.clip(T, -T_CUT, T_CUT)
    tau_clamped = float(np.clip(sol.tau0, -T_CUT, T_CUT))
    phase0 = sol.phase_angle(sol.tau0)

    def heading(s):
        angle = sol.phi0 + (sol.phase_angle(s) - phase0)
        return np.stack([np.cos(angle), np.sin(angle)], axis=-1)

    if Z != 0.0:
        offset = -L1 / Z  # body y-coordinate of C
        scale = sol.sigma * np.sqrt(D) / Z
        drift = scale * _cumulative_integral(
            lambda s: sech(s)[..., None] * heading(s), T_clamped, tau_clamped, _panel_width(sol)
        )
        c0 = np.array([x0 - offset * np.sin(sol.phi0), y0 + offset * np.cos(sol.phi0)])
        x = c0[0] + drift[:, 0] + offset * np.sin(phi)
        y = c0[1] + drift[:, 1] - offset * np.cos(phi)
        return phi, x, y

    # Z = 0: integrate P directly inside the window, then straight lines with the limit velocity
    A, beta, c2, sigma = sol.A, sol.beta, sol.c2, sol.sigma
    speed = lambda s: A * (beta * np.tanh(s) + sigma * c2 * sech(s))  # noqa: E731
    inside = _cumulative_integral(
        lambda s: (speed(s) / A)[..., None] * heading(s), T_clamped, tau_clamped, _panel_width(sol)
    )
    x = x0 + inside[:, 0]
    y = y0 + inside[:, 1]
    beyond = np.abs(T) > T_CUT
    if np.any(beyond):
        # dt = dT / A; past the cut phi and v1 are constant (tanh = +-1, sech < 1e-17)
        extra = (T - T_clamped)[beyond] / A
        v_limit = A * beta * np.sign(T[beyond])
        x[beyond] += v_limit * extra * np.cos(phi[beyond])
        y[beyond] += v_limit * extra * np.sin(phi[beyond])
    return phi, x, y


def uniform_positions(omega: float, v1: float, t, phi0: float, x0: float, y0: float):
    """Uniform circular (or straight) motion with constant ``omega`` and ``v1``.

    ``x = x0 + v1 t cos(phi0 + omega t/2) sinc(omega t/2)`` (and ``sin`` for ``y``): exact, and without
    the cancellation of ``(v1/omega)(sin phi - sin phi0)`` when ``omega t`` is small.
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
