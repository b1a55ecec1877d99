"""Positions of the sleigh in the plane: the quadrature of the point C (or of P for ``Z = 0``), as kernels.

During a transition the point C of Proposition 4.1 of [1]_ moves with
``dC/dT = scale sech T (cos phi, sin phi)`` (:func:`~hydrosleigh.kernels.sleigh.point_c`), and for ``Z = 0``
the contact point P with ``dP/dT = (v1 / A) (cos phi, sin phi)``, eqs. (17), (20), (22) of [1]_. Both
integrands are :func:`integrand`; beyond ``|T| = T_CUT`` C is frozen to machine precision.

The quadrature is composite Gauss--Legendre (``GAUSS_ORDER`` nodes) on equal panels no wider than
:func:`panel_width`. The small decisions (:func:`panel_width`, :func:`grid_layout`,
:func:`grid_is_cheaper`, :func:`uniform`) are shared by both engines; :func:`limit_centres` and
:func:`hydrosleigh.kernels.samples.grid_states` are the compiled engine's one-pass loops over solutions
(the NumPy engine runs the same quadrature vectorised in :mod:`hydrosleigh.sleigh.quadrature`). The loops
take the fields of :class:`hydrosleigh.sleigh.records.SolutionArrays` in its declaration order.

References
----------
.. [1] Yu. N. Fedorov and L. C. Garcia-Naranjo, "The hydrodynamic Chaplygin sleigh",
   J. Phys. A: Math. Theor. 43 (2010) 434013, arXiv:1004.4484.
"""

from __future__ import annotations

import math

import numpy as np

from ._jit import jit, where
from .sleigh import body_point, heading, heading_offset, point_c, unit_velocities

__all__ = ["T_CUT", "GAUSS_ORDER", "MAX_PANEL_WIDTH", "PHASE_PER_PANEL", "GRID_RTOL", "clamp", "panel_width",
           "along_heading", "c_integrand", "integrand", "uniform", "grid_layout", "grid_is_cheaper", "window_span",
           "limit_centres"]

T_CUT = 40.0  # sech(40) = 8.5e-18
GAUSS_ORDER = 20
MAX_PANEL_WIDTH = 1.0  # in T: half-width 0.5 against the poles of sech at +-i pi/2 (interpolation error ~6.4^-20)
PHASE_PER_PANEL = 3.0  # radians of phi per panel at most (20 nodes resolve it to ~1e-15)
GRID_RTOL = 16.0 * 2.220446049250313e-16  # a uniform grid to this relative rounding


@jit
def clamp(x):
    """``x`` clamped to ``[-T_CUT, T_CUT]``."""
    return np.minimum(np.maximum(x, -T_CUT), T_CUT)


@jit
def panel_width(alpha, sigma_c1):
    """Largest panel width in ``T``: ``MAX_PANEL_WIDTH`` (the poles of ``sech`` at ``+-i pi/2``), and at most
    ``PHASE_PER_PANEL`` radians of ``phi`` (``|phi'(T)| <= |alpha| + |c1|``).

    The running integral between a panel's edges is the antiderivative of the 20-node interpolant, whose error
    goes like ``rho^-20`` for the Bernstein ellipse ``rho`` that the poles allow (the Gauss sum over the whole
    panel goes like ``rho^-40``). At half-width 0.75 that is ``4.4^-20 ~ 1e-13``: the drift of a slowly turning
    sleigh was 2.8e-14 off between the edges near ``T = 0``. At half-width 0.5, ``6.4^-20 ~ 6e-17``."""
    return MAX_PANEL_WIDTH / np.maximum(1.0, MAX_PANEL_WIDTH * (np.abs(alpha) + np.abs(sigma_c1)) / PHASE_PER_PANEL)


@jit
def along_heading(weight, phi):
    """``weight (cos phi, sin phi)``."""
    return weight * np.cos(phi), weight * np.sin(phi)


@jit
def c_integrand(s, sigma_c1, alpha, offset):
    """``dC/dT / scale = sech s (cos phi(s), sin phi(s))`` (:func:`~hydrosleigh.kernels.sleigh.point_c`)."""
    phi, sech = heading(s, sigma_c1, alpha, offset)
    return along_heading(sech, phi)


@jit
def integrand(s, sigma_c1, alpha, offset, line, beta, sigma_c2):
    """:func:`c_integrand`, or where ``line`` (``Z = 0``) ``dP/dT = (v1 / A) (cos phi, sin phi)``, the
    contact point P itself."""
    phi, sech = heading(s, sigma_c1, alpha, offset)
    weight = where(line, unit_velocities(alpha, beta, sigma_c1, sigma_c2, np.tanh(s), sech)[1], sech)
    return along_heading(weight, phi)


@jit
def _either(s, sigma_c1, alpha, offset, line, beta, sigma_c2):
    """:func:`integrand` at one node, without the ``tanh`` that only ``Z = 0`` needs (scalar ``line``)."""
    if line:
        return integrand(s, sigma_c1, alpha, offset, line, beta, sigma_c2)
    return c_integrand(s, sigma_c1, alpha, offset)


@jit
def uniform(t):
    """Whether the sorted 1-D grid ``t`` is equally spaced to rounding and contains ``t = 0`` in its span."""
    m = t.size
    if m < 2 or not (t[0] <= 0.0 <= t[m - 1]):
        return False
    step = (t[m - 1] - t[0]) / (m - 1)
    deviation = np.max(np.abs(t[0] + np.arange(m) * step - t))
    return deviation <= GRID_RTOL * max(-t[0], t[m - 1])


@jit
def grid_layout(ratio, intervals):
    """``(group, split)`` of panels whose edges fall on a uniform grid: ``group`` sample intervals per panel,
    or ``split`` panels per interval, for ``ratio`` = sample step in ``T`` / panel width. Both are floats
    (``numpy.floor``/``ceil``, never integer conversions that overflow): a ``split`` beyond the integers is
    reported as it is, and refused by :func:`grid_is_cheaper`."""
    if ratio > 1.0:
        return 1.0, np.ceil(ratio)
    return max(min(np.floor(1.0 / max(ratio, 1e-300)), intervals), 1.0), 1.0


@jit
def grid_is_cheaper(intervals, group, split, span, width):
    """Whether the panel-per-samples layout needs at most about twice the panels of the clamped general one
    over ``span`` (in ``T``); false for a coarse grid over a long span."""
    return intervals * split / group <= 2.0 * (np.ceil(span / width) + 1.0) + 8.0


@jit
def window_span(first, last, tau0):
    """Length of the clamped window in ``T`` spanning ``first, last`` and ``tau0``."""
    tau_c = clamp(tau0)
    return np.maximum(clamp(last), tau_c) - np.minimum(clamp(first), tau_c)


@jit
def _legendre_at(group, degree):
    """``P_k(-1 + 2 j / group)`` at ``[j, k]``, ``(group, degree + 1)`` (one sample's values contiguous)."""
    out = np.empty((group, degree + 1))
    for j in range(group):
        x = -1.0 + 2.0 * j / group
        out[j, 0] = 1.0
        if degree > 0:
            out[j, 1] = x
        for k in range(1, degree):
            out[j, k + 1] = ((2 * k + 1) * x * out[j, k] - k * out[j, k - 1]) / (k + 1)
    return out


@jit
def _panel(lo, half, p, nodes, antiderivative_t, sigma_c1, alpha, offset, line, beta, sigma_c2, cx, cy):
    """Antiderivative coefficients (scaled by ``half``) of both components on panel ``p``."""
    K = nodes.size
    centre = lo + half * (2.0 * p + 1.0)
    cx[:] = 0.0
    cy[:] = 0.0
    for j in range(K):
        fx, fy = _either(centre + half * nodes[j], sigma_c1, alpha, offset, line, beta, sigma_c2)
        for k in range(K + 1):
            cx[k] += antiderivative_t[j, k] * fx
            cy[k] += antiderivative_t[j, k] * fy
    cx *= half
    cy *= half


@jit
def _gauss(lo, hi, nodes, weights, sigma_c1, alpha, offset, line, beta, sigma_c2):
    """``int_lo^hi`` of both components by one Gauss rule."""
    part = 0.5 * (hi - lo)
    sx, sy = 0.0, 0.0
    for j in range(nodes.size):
        fx, fy = _either(lo + part + part * nodes[j], sigma_c1, alpha, offset, line, beta, sigma_c2)
        sx += weights[j] * fx
        sy += weights[j] * fy
    return part * sx, part * sy


@jit
def _running_on_grid(lo, half, panels, group, split, m, nodes, antiderivative_t, sigma_c1, alpha, offset, line,
                     beta, sigma_c2, x, y, starts_x, starts_y):
    """The running integral from ``lo`` at the samples ``lo + k 2 half group / split`` into ``x, y`` ``(m,)``,
    and at the panel edges into ``starts_x, starts_y``."""
    K = nodes.size
    cx, cy = np.empty(K + 1), np.empty(K + 1)
    basis = _legendre_at(group, K)
    run_x = run_y = 0.0
    for p in range(panels):
        starts_x[p], starts_y[p] = run_x, run_y
        _panel(lo, half, p, nodes, antiderivative_t, sigma_c1, alpha, offset, line, beta, sigma_c2, cx, cy)
        if group == 1:
            if p % split == 0:
                x[p // split], y[p // split] = run_x, run_y
        else:
            for j in range(group):
                k = p * group + j
                if k < m:
                    sx, sy = run_x, run_y
                    for q in range(K + 1):
                        sx += cx[q] * basis[j, q]
                        sy += cy[q] * basis[j, q]
                    x[k], y[k] = sx, sy
        for q in range(K + 1):
            run_x += cx[q]
            run_y += cy[q]
    starts_x[panels], starts_y[panels] = run_x, run_y
    if (panels * group) // split == m - 1:
        x[m - 1], y[m - 1] = run_x, run_y


@jit
def limit_centres(A, tau0, sigma, alpha, beta, c1, c2, Z, L1, D, phi0, x0, y0, nodes, weights, out):
    """The point C as ``T -> -inf`` and ``+inf`` for transition solutions with ``Z != 0``: ``out`` ``(n, 4)``
    gets ``past_x, past_y, future_x, future_y`` (C frozen beyond ``T_CUT``; Proposition 4.1 of [1]_)."""
    for i in range(A.size):
        sigma_c1 = sigma[i] * c1[i]
        width = panel_width(alpha[i], sigma_c1)
        offset_phi = heading_offset(tau0[i], sigma_c1, alpha[i], phi0[i])
        offset, scale = point_c(sigma[i], Z[i], L1[i], D[i])
        cx0, cy0 = body_point(x0[i], y0[i], phi0[i], offset)
        start = clamp(tau0[i])
        for side in range(2):
            end = -T_CUT if side == 0 else T_CUT
            panels = max(int(math.ceil(abs(end - start) / width)), 1)
            step = (end - start) / panels
            sx, sy = 0.0, 0.0
            for p in range(panels):
                gx, gy = _gauss(start + p * step, start + (p + 1) * step, nodes, weights, sigma_c1, alpha[i],
                                offset_phi, False, beta[i], sigma[i] * c2[i])
                sx += gx
                sy += gy
            out[i, 2 * side] = cx0 + scale * sx
            out[i, 2 * side + 1] = cy0 + scale * sy
