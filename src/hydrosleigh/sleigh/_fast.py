"""The optional compiled kernel of the exact trajectories on uniform grids (extra ``[fast]``: numba).

The same computation as the NumPy path of :mod:`hydrosleigh.sleigh.trajectory` -- eq. (sol) for
``omega, v1``, eq. (phi's) for ``phi`` and the composite Gauss--Legendre quadrature of the point C with
per-panel antiderivatives, panel edges on the samples -- in one pass per solution, without temporaries.
Imported only when asked for (``engine="numba"``) or, in :mod:`hydrosleigh.batch`, for large batches.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from .trajectory import T_CUT

HALF_PI = 0.5 * math.pi
LOG2 = math.log(2.0)


@numba.njit(cache=True, nogil=True, inline="always")
def _terms(s, sigma_c1, alpha, offset):
    """``phi(s)``, ``sech s``, ``tanh s`` from one exponential (as ``trajectory._heading_terms``)."""
    a = abs(s)
    e = math.exp(-a)
    e2 = e * e
    one_plus = 1.0 + e2
    sign = 1.0 if s > 0.0 else (-1.0 if s < 0.0 else 0.0)
    angle = (sign * (HALF_PI - 2.0 * math.atan(e))) * sigma_c1 + (a + math.log1p(e2)) * alpha + offset
    return angle, 2.0 * e / one_plus, sign * (1.0 - e2) / one_plus


@numba.njit(cache=True, nogil=True)
def _panel(lo, half, p, nodes, antiderivative_t, sigma_c1, alpha, offset, line, beta, sigma_c2, cx, cy):
    """Antiderivative coefficients (scaled by ``half``) of both components on panel ``p``."""
    K = nodes.size
    centre = lo + half * (2.0 * p + 1.0)
    for k in range(K + 1):
        cx[k] = 0.0
        cy[k] = 0.0
    for j in range(K):
        angle, sech, tanh = _terms(centre + half * nodes[j], sigma_c1, alpha, offset)
        weight = beta * tanh + sigma_c2 * sech if line else sech
        fx, fy = weight * math.cos(angle), weight * math.sin(angle)
        for k in range(K + 1):
            cx[k] += antiderivative_t[j, k] * fx
            cy[k] += antiderivative_t[j, k] * fy
    for k in range(K + 1):
        cx[k] *= half
        cy[k] *= half


@numba.njit(cache=True, nogil=True)
def uniform(t):
    """As ``trajectory.uniform_grid``: equally spaced to rounding and spanning ``t = 0``."""
    m = t.size
    if m < 2 or not (t[0] <= 0.0 <= t[m - 1]):
        return False
    step = (t[m - 1] - t[0]) / (m - 1)
    limit = 16.0 * 2.220446049250313e-16 * max(-t[0], t[m - 1])
    for k in range(m):
        if abs(t[k] - (t[0] + k * step)) > limit:
            return False
    return True


@numba.njit(cache=True, nogil=True)
def _layout(step_T, width, intervals, first, last, tau):
    """``(group, split)`` as ``trajectory._grid_layout``, or ``(0, 0)`` when the general path is cheaper."""
    ratio = step_T / width
    if ratio > 1.0:
        group, split = 1, int(math.ceil(ratio))
    else:
        group, split = max(min(int(math.floor(1.0 / max(ratio, 1e-300))), intervals), 1), 1
    first, last, tau = (min(max(first, -T_CUT), T_CUT), min(max(last, -T_CUT), T_CUT),
                        min(max(tau, -T_CUT), T_CUT))
    span = max(last, tau) - min(first, tau)
    if intervals * split / group > 2.0 * (math.ceil(span / width) + 1.0) + 8.0:
        return 0, 0
    return group, split


@numba.njit(cache=True, nogil=True)
def _basis(group, degree):
    """``P_k(-1 + 2 j / group)``, ``(degree + 1, group)``."""
    out = np.empty((degree + 1, group))
    for j in range(group):
        x = -1.0 + 2.0 * j / group
        out[0, j] = 1.0
        if degree > 0:
            out[1, j] = x
        for k in range(1, degree):
            out[k + 1, j] = ((2 * k + 1) * x * out[k, j] - k * out[k - 1, j]) / (k + 1)
    return out


@numba.njit(cache=True, nogil=True)
def grid_states(params, t, max_width, phase_per_panel, nodes, weights, antiderivative_t, omega, v1, phi, x, y, skipped):
    """Fill the ``(n, m)`` outputs for the solutions ``params`` ``(n, 13)`` on the uniform grid ``t``.

    Columns of ``params``: ``A, tau0, sigma, alpha, beta, c1, c2, Z, L1, D, phi0, x0, y0`` (transition
    regime). ``skipped[i]`` is set where the grid is too coarse for this path (the caller runs those rows
    on the general one).
    """
    n, m = omega.shape
    K = nodes.size
    cx = np.empty(K + 1)
    cy = np.empty(K + 1)
    for i in range(n):
        A, tau0, sigma, alpha, beta, c1, c2 = (params[i, 0], params[i, 1], params[i, 2], params[i, 3],
                                              params[i, 4], params[i, 5], params[i, 6])
        Z, L1, D, phi0, x0, y0 = params[i, 7], params[i, 8], params[i, 9], params[i, 10], params[i, 11], params[i, 12]
        sigma_c1, sigma_c2 = sigma * c1, sigma * c2
        width = max_width / max(1.0, max_width * (abs(alpha) + abs(sigma_c1)) / phase_per_panel)
        lo = A * t[0] + tau0
        step_T = A * ((t[m - 1] - t[0]) / (m - 1))
        group, split = _layout(step_T, width, m - 1, lo, A * t[m - 1] + tau0, tau0)
        skipped[i] = group == 0
        if group == 0:
            continue
        gd0 = 2.0 * math.atan(math.tanh(0.5 * tau0))  # special.gudermannian, special.log_cosh
        log_cosh0 = abs(tau0) + math.log1p(math.exp(-2.0 * abs(tau0))) - LOG2
        offset_phi = phi0 - (sigma_c1 * gd0 + alpha * log_cosh0) - LOG2 * alpha
        line = Z == 0.0
        offset = 0.0 if line else -L1 / Z
        scale = 1.0 if line else sigma * math.sqrt(D) / Z
        for k in range(m):
            angle, sech, tanh = _terms(A * t[k] + tau0, sigma_c1, alpha, offset_phi)
            phi[i, k] = angle
            omega[i, k] = A * (alpha * tanh + sigma_c1 * sech)
            v1[i, k] = A * (beta * tanh + sigma_c2 * sech)
        panels = -(-(m - 1) * split // group)
        half = 0.5 * step_T * group / split
        basis_t = _basis(group, K)
        starts_x = np.empty(panels + 1)
        starts_y = np.empty(panels + 1)
        run_x = run_y = 0.0
        for p in range(panels):
            starts_x[p], starts_y[p] = run_x, run_y
            _panel(lo, half, p, nodes, antiderivative_t, sigma_c1, alpha, offset_phi, line, beta, sigma_c2, cx, cy)
            if group == 1:
                if p % split == 0:
                    x[i, p // split], y[i, p // split] = run_x, run_y
            else:
                for j in range(group):
                    k = p * group + j
                    if k < m:
                        sx, sy = run_x, run_y
                        for q in range(K + 1):
                            sx += cx[q] * basis_t[q, j]
                            sy += cy[q] * basis_t[q, j]
                        x[i, k], y[i, k] = sx, sy
            for q in range(K + 1):
                run_x += cx[q]
                run_y += cy[q]
        starts_x[panels], starts_y[panels] = run_x, run_y
        if (panels * group) // split == m - 1:
            x[i, m - 1], y[i, m - 1] = run_x, run_y
        # the running integral at tau0: its panel's left edge plus one Gauss rule to tau0
        index = min(max(int(math.floor((tau0 - lo) / (2.0 * half))), 0), panels - 1)
        edge = lo + 2.0 * half * index
        part = 0.5 * (tau0 - edge)
        tau_x, tau_y = 0.0, 0.0
        for j in range(K):
            angle, sech, tanh = _terms(edge + part + part * nodes[j], sigma_c1, alpha, offset_phi)
            weight = beta * tanh + sigma_c2 * sech if line else sech
            tau_x += weights[j] * weight * math.cos(angle)
            tau_y += weights[j] * weight * math.sin(angle)
        tau_x = starts_x[index] + part * tau_x
        tau_y = starts_y[index] + part * tau_y
        x_const, y_const = x0 - offset * math.sin(phi0), y0 + offset * math.cos(phi0)
        for k in range(m):
            s, c = math.sin(phi[i, k]), math.cos(phi[i, k])
            x[i, k] = scale * (x[i, k] - tau_x) + offset * s + x_const
            y[i, k] = scale * (y[i, k] - tau_y) - offset * c + y_const


@numba.njit(cache=True, nogil=True)
def limit_centres(params, max_width, phase_per_panel, nodes, weights, out):
    """The point C as ``T -> -inf`` and ``+inf`` for transition solutions with ``Z != 0``: ``out`` ``(n, 4)``
    gets ``past_x, past_y, future_x, future_y``. ``params`` as for :func:`grid_states`.

    ``C(+-inf) = C(0) + (sigma sqrt(D) / Z) int_{tau0}^{+-T_CUT} sech s (cos phi, sin phi) ds`` (C is frozen to
    machine precision beyond ``T_CUT``), composite Gauss--Legendre on equal panels as in the NumPy path.
    """
    K = nodes.size
    for i in range(params.shape[0]):
        tau0, sigma, alpha, c1 = params[i, 1], params[i, 2], params[i, 3], params[i, 5]
        Z, L1, D, phi0, x0, y0 = params[i, 7], params[i, 8], params[i, 9], params[i, 10], params[i, 11], params[i, 12]
        sigma_c1 = sigma * c1
        width = max_width / max(1.0, max_width * (abs(alpha) + abs(sigma_c1)) / phase_per_panel)
        gd0 = 2.0 * math.atan(math.tanh(0.5 * tau0))
        log_cosh0 = abs(tau0) + math.log1p(math.exp(-2.0 * abs(tau0))) - LOG2
        offset_phi = phi0 - (sigma_c1 * gd0 + alpha * log_cosh0) - LOG2 * alpha
        offset = -L1 / Z
        scale = sigma * math.sqrt(D) / Z
        start = min(max(tau0, -T_CUT), T_CUT)
        for side in range(2):
            end = -T_CUT if side == 0 else T_CUT
            panels = max(int(math.ceil(abs(end - start) / width)), 1)
            half = 0.5 * (end - start) / panels
            sx, sy = 0.0, 0.0
            for p in range(panels):
                centre = start + half * (2.0 * p + 1.0)
                for j in range(K):
                    angle, sech, tanh = _terms(centre + half * nodes[j], sigma_c1, alpha, offset_phi)
                    sx += weights[j] * sech * math.cos(angle)
                    sy += weights[j] * sech * math.sin(angle)
            out[i, 2 * side] = x0 - offset * math.sin(phi0) + scale * half * sx
            out[i, 2 * side + 1] = y0 + offset * math.cos(phi0) + scale * half * sy
