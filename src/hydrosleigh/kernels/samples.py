"""The compiled engine's one-pass loops over the samples of transition-regime trajectories on equally spaced
grids (the closed forms of :mod:`hydrosleigh.kernels.sleigh` and the quadrature of
:mod:`hydrosleigh.kernels.positions`, fused per solution): :func:`grid_states` for many solutions,
:func:`explicit_grid_fields` for one from its initial data (grid check and explicit solution included), both
through :func:`solution_states`.

Per solution, every sample gets ``omega, v1, phi`` (eqs. (20), (22) of [1]_) and, optionally, the momenta and
the blade reaction (:func:`~hydrosleigh.kernels.reaction.blade_fields`). Positions:

- the samples with ``|T| <= T0`` (the window of the series of :mod:`~hydrosleigh.kernels.drift_series`: 3 for
  ordinary constants, ``T_CUT`` where the series does not converge) form one contiguous, equally spaced run,
  integrated by the panel-per-samples loop of :mod:`~hydrosleigh.kernels.positions`;
- between ``T0`` and ``T_CUT`` the drift of the point C comes from the series, a few terms per sample;
- beyond ``T_CUT`` C is frozen (its drift ``sech T`` is below ``1e-17``), so those samples cost the closed
  forms only: ``P = C(+-T_CUT) + (L1/Z)(sin phi, -cos phi)``, or for ``Z = 0`` the limit straight line
  ``P(+-T_CUT) + (|T| - T_CUT) beta (cos phi, sin phi)``.

The integrals to the window's edges and to the anchor ``clamp(tau0)`` (where C is known from the initial data)
are composite Gauss rules of panels no wider than :func:`~hydrosleigh.kernels.positions.panel_width`.

References
----------
.. [1] Yu. N. Fedorov and L. C. Garcia-Naranjo, "The hydrodynamic Chaplygin sleigh",
   J. Phys. A: Math. Theor. 43 (2010) 434013, arXiv:1004.4484.
"""

from __future__ import annotations

import math

import numpy as np

from ._jit import jit
from .drift_series import TAIL_TERMS, tail_coefficients, tail_drift, tail_reach, terms_at
from .positions import T_CUT, _gauss, _running_on_grid, clamp, grid_layout, panel_width
from .reaction import blade_fields
from .sleigh import (
    TRANSITION,
    body_point,
    body_point_cs,
    explicit_constants,
    heading,
    heading_from,
    heading_offset,
    point_c,
    unit_velocities,
)
from .special import exp_parts, tanh_from

__all__ = ["GRID_RTOL", "equally_spaced", "ordinary_grid", "composite_gauss", "grid_states",
           "explicit_grid_fields", "solution_states"]

GRID_RTOL = 16.0 * 2.220446049250313e-16  # equally spaced to this relative rounding


@jit
def equally_spaced(t):
    """Whether the sorted 1-D grid ``t`` is equally spaced to rounding (one sample counts as spaced)."""
    m = t.size
    if m < 2:
        return m == 1
    step = (t[m - 1] - t[0]) / (m - 1)
    deviation = np.max(np.abs(t[0] + np.arange(m) * step - t))
    return deviation <= GRID_RTOL * max(abs(t[0]), abs(t[m - 1]))


@jit
def composite_gauss(lo, hi, width, nodes, weights, sigma_c1, alpha, offset, line, beta, sigma_c2):
    """``int_lo^hi`` of the integrand's two components by Gauss rules on equal panels no wider than ``width``."""
    if lo == hi:
        return 0.0, 0.0
    panels = max(int(math.ceil(abs(hi - lo) / width)), 1)
    step = (hi - lo) / panels
    sx, sy = 0.0, 0.0
    for p in range(panels):
        gx, gy = _gauss(lo + p * step, lo + (p + 1) * step, nodes, weights, sigma_c1, alpha, offset, line, beta,
                            sigma_c2)
        sx += gx
        sy += gy
    return sx, sy


@jit
def _sample_fields(i, A, tau0, sigma, alpha, beta, sigma_c1, sigma_c2, offset_phi, window, t, omega, v1, phi, x,
                   physical, reaction):
    """Closed forms at every sample of solution ``i``; returns the first and last index with ``|T| <= window``
    (``first > last`` when there is none). ``x`` gets ``exp(-|T|)`` at the samples past the window."""
    m = t.size
    first, last = m, -1
    with_reaction = physical.shape[0] > 0
    for k in range(m):
        T = A * t[k] + tau0
        a, e, e2 = exp_parts(T)
        phi[i, k], sech = heading_from(T, a, e, e2, sigma_c1, alpha, offset_phi)
        tanh = tanh_from(T, a, e2)
        u_omega, u_v1 = unit_velocities(alpha, beta, sigma_c1, sigma_c2, tanh, sech)
        omega_k, v1_k = A * u_omega, A * u_v1
        omega[i, k], v1[i, k] = omega_k, v1_k
        if a <= window:
            first, last = min(first, k), k
        else:
            x[i, k] = e  # kept for the drift past the window (x is written there last)
        if with_reaction:
            J, L2, M, root_D = physical[i, 0], physical[i, 1], physical[i, 2], physical[i, 3]
            reaction[i, 0, k], reaction[i, 1, k], reaction[i, 2, k], reaction[i, 3, k] = blade_fields(
                J, L2, M, A, sigma, root_D, omega_k, v1_k, sech, tanh)
    return first, last


@jit
def _drift_at_samples(A, tau0, width, window, lower, upper, t, first, last, nodes, weights, antiderivative_t,
                      sigma_c1, alpha, offset_phi, line, beta, sigma_c2, x, y):
    """The running integral from ``clamp(tau0)`` (to ``+-window``) into ``x, y`` at the samples ``first .. last``
    (inside ``[lower, upper]``), and its values at the edges ``lower`` and ``upper``."""
    tau_c = min(max(tau0, -window), window)
    m = t.size
    if last - first >= 1:
        lo = A * t[first] + tau0
        hi = A * t[last] + tau0
        intervals = last - first
        step_T = A * ((t[last] - t[first]) / intervals)  # not (hi - lo): A t may be below an ulp of tau0
        group, split = grid_layout(step_T / width, intervals)
        group_i, split_i = int(group), int(split)
        panels = -(-intervals * split_i // group_i)
        half = 0.5 * step_T * group_i / split_i
        starts_x, starts_y = np.empty(panels + 1), np.empty(panels + 1)
        _running_on_grid(lo, half, panels, group_i, split_i, intervals + 1, nodes, antiderivative_t, sigma_c1, alpha,
                         offset_phi, line, beta, sigma_c2, x[first:last + 1], y[first:last + 1], starts_x, starts_y)
        if lo <= tau_c <= hi:  # the anchor: its panel's left edge plus one Gauss rule
            index = min(max(int(math.floor((tau_c - lo) / (2.0 * half))), 0), panels - 1)
            edge = lo + 2.0 * half * index
            gx, gy = _gauss(edge, tau_c, nodes, weights, sigma_c1, alpha, offset_phi, line, beta, sigma_c2)
            anchor_x, anchor_y = starts_x[index] + gx, starts_y[index] + gy
        else:
            anchor_x, anchor_y = composite_gauss(lo, tau_c, width, nodes, weights, sigma_c1, alpha, offset_phi, line,
                                                 beta, sigma_c2)
        for k in range(first, last + 1):
            x[k] -= anchor_x
            y[k] -= anchor_y
        start_x, start_y, start, end_x, end_y, end = x[first], y[first], lo, x[last], y[last], hi
    else:
        if first == last:
            x[first], y[first] = composite_gauss(tau_c, A * t[first] + tau0, width, nodes, weights, sigma_c1, alpha,
                                                 offset_phi, line, beta, sigma_c2)
        start_x, start_y, start, end_x, end_y, end = 0.0, 0.0, tau_c, 0.0, 0.0, tau_c
    if A * t[0] + tau0 < lower:  # samples before the lower edge
        gx, gy = composite_gauss(start, lower, width, nodes, weights, sigma_c1, alpha, offset_phi, line, beta,
                                 sigma_c2)
        start_x, start_y = start_x + gx, start_y + gy
    if A * t[m - 1] + tau0 > upper:  # samples after the upper edge
        gx, gy = composite_gauss(end, upper, width, nodes, weights, sigma_c1, alpha, offset_phi, line, beta,
                                 sigma_c2)
        end_x, end_y = end_x + gx, end_y + gy
    return start_x, start_y, end_x, end_y


@jit
def _tails(alpha, sigma_c1, offset_phi, line, gamma):
    """``(window, terms)``: the series of :mod:`hydrosleigh.kernels.drift_series` for ``|T| > window``
    (coefficients in ``gamma``; both sides share them), or ``T_CUT`` and no terms."""
    if line:
        return T_CUT, 0
    window, terms = tail_coefficients(sigma_c1, alpha, gamma)
    if terms == 0 or window > T_CUT:
        return T_CUT, 0
    return window, terms


@jit
def _tail_at(gamma, terms, T, phi):
    """``int_T^inf`` (``T > 0``) or ``int_{-inf}^T`` (``T < 0``) of the C integrand."""
    return tail_drift(gamma, terms, math.exp(-abs(T)), 1.0 if T > 0.0 else -1.0, math.cos(phi), math.sin(phi))


@jit
def grid_states(A, tau0, sigma, alpha, beta, c1, c2, Z, L1, D, phi0, x0, y0, t, nodes, weights, antiderivative_t,
                omega, v1, phi, x, y, physical, reaction):
    """Fill the ``(n, m)`` outputs for ``n`` transition solutions on the equally spaced grid ``t`` (``(m,)``), one
    pass per solution (the fields of :class:`hydrosleigh.sleigh.records.SolutionArrays` first, in order).

    ``physical`` ``(n, 4)`` holds ``J, L2, M, sqrt(D)`` of the tensors the momenta are wanted in, and
    ``reaction`` ``(n, 4, m)`` receives ``k, p1, p2, lambda``; pass ``(0, 4)`` and ``(0, 4, m)`` arrays to skip
    them.
    """
    gamma = np.empty(TAIL_TERMS + 1, dtype=np.complex128)
    for i in range(omega.shape[0]):
        solution_states(i, A[i], tau0[i], sigma[i], alpha[i], beta[i], c1[i], c2[i], Z[i], L1[i], D[i], phi0[i],
                        x0[i], y0[i], t, nodes, weights, antiderivative_t, omega, v1, phi, x, y, physical, reaction,
                        gamma)


@jit
def ordinary_grid(t, largest, smallest):
    """Whether the 1-D grid ``t`` has ends of magnitude at most ``largest``, steps of at least ``smallest`` (a NaN
    step fails) and no nonzero time below ``smallest`` in magnitude, in one loop: the checks of
    :func:`hydrosleigh._validate.time_grid` (``largest = MAX_MAGNITUDE``, ``smallest`` the smallest normal
    number; a test holds the two to the same answers)."""
    m = t.size
    if m == 0 or not (abs(t[0]) <= largest and abs(t[m - 1]) <= largest):
        return False
    for k in range(m):
        if (k + 1 < m and not t[k + 1] - t[k] >= smallest) or (t[k] != 0.0 and abs(t[k]) < smallest):
            return False
    return True


@jit
def explicit_grid_fields(J, L1, L2, M, Z, D, E, alpha, beta, c1, c2, energy_scale, physical, omega0, v10, phi0,
                         x0, y0, t, largest, smallest, nodes, weights, antiderivative_t, fields):
    """One exact trajectory from its initial data, in one call; whether it was written.

    For a grid ``t`` (``(m,)``) that passes :func:`ordinary_grid` (with ``largest, smallest``) and is
    :func:`equally_spaced`, and a transition of finite energy
    (:func:`~hydrosleigh.kernels.sleigh.explicit_constants` of the normalised tensor ``J .. E``, its ``alpha ..
    c2`` and ``energy_scale``), the rows of ``fields`` ``(13, m)`` get ``omega, v1, v2 (= 0), x, y, k, p1, p2,
    lambda, phi`` (:func:`solution_states`, the momenta in the tensor of ``physical = (J, L2, M, sqrt D)``),
    then ``t``, the energy ``H`` of the tensor before normalising, and 0 (the constraint residual). Otherwise
    nothing is written and the caller takes the general path (which names what is wrong, if anything is)."""
    if not (ordinary_grid(t, largest, smallest) and equally_spaced(t)):
        return False
    H, A, sigma, tau0, code = explicit_constants(J, L1, L2, M, Z, D, E, omega0, v10, energy_scale)
    if code != TRANSITION or not (math.isfinite(H) and math.isfinite(A)):
        return False
    m = t.size
    tensor_row = np.empty((1, 4))  # physical as the (1, 4) rows solution_states takes
    tensor_row[0, 0], tensor_row[0, 1], tensor_row[0, 2], tensor_row[0, 3] = physical
    gamma = np.empty(TAIL_TERMS + 1, dtype=np.complex128)
    solution_states(0, A, tau0, sigma, alpha, beta, c1, c2, Z, L1, D, phi0, x0, y0, t, nodes, weights,
                    antiderivative_t, fields[0:1], fields[1:2], fields[9:10], fields[3:4], fields[4:5], tensor_row,
                    fields[5:9].reshape((1, 4, m)), gamma)
    for k in range(m):
        fields[2, k], fields[10, k], fields[11, k], fields[12, k] = 0.0, t[k], H, 0.0
    return True


@jit(inline="never")  # compiled once and called by both loops (inlined, it was compiled twice: 20 s)
def solution_states(i, A, tau0, sigma, alpha, beta, c1, c2, Z, L1, D, phi0, x0, y0, t, nodes, weights,
                    antiderivative_t, omega, v1, phi, x, y, physical, reaction, gamma):
    """Row ``i`` of the outputs of :func:`grid_states` for the solution of the constants given (floats);
    ``gamma``: a coefficient buffer (:func:`~hydrosleigh.kernels.drift_series.tail_coefficients`)."""
    m = t.size
    sigma_c1, sigma_c2 = sigma * c1, sigma * c2
    width = panel_width(alpha, sigma_c1)
    offset_phi = heading_offset(tau0, sigma_c1, alpha, phi0)
    offset, scale = point_c(sigma, Z, L1, D)
    line = Z == 0.0
    window, terms = _tails(alpha, sigma_c1, offset_phi, line, gamma)
    first, last = _sample_fields(i, A, tau0, sigma, alpha, beta, sigma_c1, sigma_c2, offset_phi, window, t, omega,
                                 v1, phi, x, physical, reaction)
    lower, upper = -window, window
    if terms > 0 and last > first and A * (t[m - 1] - t[0]) / (m - 1) <= width:
        # a fine grid: the run takes in the first samples past the window, whose drift the panels give for
        # nothing, and the series continues from them (no Gauss rules to +-window)
        first, last = max(first - 1, 0), min(last + 1, m - 1)
        lower, upper = min(A * t[first] + tau0, -window), max(A * t[last] + tau0, window)
    past_x, past_y, future_x, future_y = _drift_at_samples(
        A, tau0, width, window, lower, upper, t, first, last, nodes, weights, antiderivative_t, sigma_c1, alpha,
        offset_phi, line, beta, sigma_c2, x[i], y[i])
    anchor_x, anchor_y = 0.0, 0.0  # int_{tau0}^{clamp(tau0)}: the series beyond the window, else C frozen
    reach = 0.0
    if terms > 0:
        reach = tail_reach(gamma, window)
        at_ahead = _tail_at(gamma, terms, upper, heading(upper, sigma_c1, alpha, offset_phi)[0])
        at_behind = _tail_at(gamma, terms, lower, heading(lower, sigma_c1, alpha, offset_phi)[0])
        past_x, past_y = past_x - at_behind[0], past_y - at_behind[1]  # R(T) = R(lo) + I-(T) - I-(lo)
        future_x, future_y = future_x + at_ahead[0], future_y + at_ahead[1]  # R(T) = R(up) + I+(up) - I+(T)
        if abs(tau0) > window:  # int_{tau0}^{+-window} = I+(tau0) - I+(window), or I-(-window) - I-(tau0)
            side = 1.0 if tau0 > 0.0 else -1.0
            start = _tail_at(gamma, terms, tau0, phi0)
            edge = _tail_at(gamma, terms, side * window, heading(side * window, sigma_c1, alpha, offset_phi)[0])
            anchor_x, anchor_y = side * (start[0] - edge[0]), side * (start[1] - edge[1])
    cx0, cy0 = body_point(x0, y0, phi0, offset)
    cx0, cy0 = cx0 + scale * anchor_x, cy0 + scale * anchor_y
    behind_end, ahead_start = first, last + 1
    if first > last:  # no sample inside: those with T < 0 are behind
        behind_end = 0
        while behind_end < m and A * t[behind_end] + tau0 < 0.0:
            behind_end += 1
        ahead_start = behind_end
    tail = terms > 0
    frame = (scale, cx0, cy0, -offset)
    _place(i, 0, behind_end, 1.0, gamma, terms, reach, window, past_x, past_y, A, tau0, beta, t, phi, x, y, frame,
           line, tail)
    for k in range(behind_end, ahead_start):
        x[i, k], y[i, k] = body_point_cs(scale * x[i, k] + cx0, scale * y[i, k] + cy0, math.cos(phi[i, k]),
                                         math.sin(phi[i, k]), -offset)
    _place(i, ahead_start, m, -1.0, gamma, terms, reach, window, future_x, future_y, A, tau0, beta, t, phi, x, y,
           frame, line, tail)


@jit
def _place(i, start, stop, side, h, terms, reach, window, edge_x, edge_y, A, tau0, beta, t, phi, x, y, frame, line,
           tail):
    """Positions of the samples ``start .. stop - 1`` past one edge of the integrated run: the drift
    ``R(edge) + side (I(T) - I(edge))`` by the series (``side`` 1 behind, -1 ahead; ``edge_*`` hold
    ``R(edge) - side I(edge)``), or C frozen; for ``Z = 0`` (``line``) the limit straight lines."""
    scale, cx0, cy0, offset = frame
    for k in range(start, stop):
        cos_phi, sin_phi = math.cos(phi[i, k]), math.sin(phi[i, k])
        T = A * t[k] + tau0
        rx, ry = edge_x, edge_y
        if tail and abs(T) <= T_CUT:  # past T_CUT the drift left is below 1e-17 of the scale: C is frozen
            gx, gy = tail_drift(h, terms_at(terms, reach, abs(T) - window), x[i, k], -side, cos_phi, sin_phi)
            rx, ry = rx + side * gx, ry + side * gy
        px, py = body_point_cs(scale * rx + cx0, scale * ry + cy0, cos_phi, sin_phi, offset)
        if line:  # Z = 0 past the cut
            travel = (T - clamp(T)) * (beta * np.sign(T))
            px, py = px + travel * cos_phi, py + travel * sin_phi
        x[i, k], y[i, k] = px, py
