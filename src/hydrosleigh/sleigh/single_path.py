"""The NumPy engine's path for one transition solution on an equally spaced grid, with the layout of the
compiled loop (:func:`hydrosleigh.kernels.samples.grid_states`): closed forms at every sample; the
panel-per-samples quadrature only on the run of samples with ``|T| <= T_CUT``; beyond it C is frozen (its
drift ``sech T`` is below 1e-17), so those samples cost the closed forms only. The same kernels, called on
arrays. (The compiled loop also takes the drift beyond ``|T| = T0`` of a few from the series of
:mod:`hydrosleigh.kernels.drift_series`; on arrays the panel quadrature is cheaper than the series' Horner
passes.)
"""

from __future__ import annotations

import math

import numpy as np

from .._types import PlanarTrajectory
from .._validate import ordinary_grid, plain_initial_data
from ..kernels import positions as kp
from ..kernels import reaction as kr
from ..kernels import sleigh as ks
from . import quadrature as q
from .drift_table import drift_table
from .engine import runs_compiled

__all__ = ["CHUNK", "ENERGY", "FIELD_BLOCK", "MOMENTA", "PHI", "POSITION", "RESIDUAL", "TABLE_SAMPLES", "TIMES",
           "XI", "applicable", "single_states", "trajectory", "trajectory_of_block", "uniform_fields"]

TABLE_SAMPLES = 2048  # grids up to this size take the drift from the tensor's table (drift_table), larger ones
# the Gauss panels of their own (whose evaluation at the samples is a matrix product, cheaper there)
CHUNK = 16384  # samples per pass of the closed forms (a dozen temporaries of 128 kB: the L2 cache)
_GRID_BLOCK = 8192  # samples per block of the grid check (64 kB: below malloc's mmap threshold)


#: the columns of a trajectory's column-major field block (each field a contiguous column): ``xi`` (omega, v1,
#: v2 = 0), the position, the momenta and the multiplier (k, p1, p2, lambda), phi; then, in the one-call paths'
#: ``(m, FIELD_BLOCK)`` block, t, the energy and the constraint residual. The rows of
#: :func:`hydrosleigh.kernels.samples.explicit_grid_fields` follow the same order.
XI, POSITION, MOMENTA, PHI, TIMES, ENERGY, RESIDUAL = slice(0, 3), slice(3, 5), slice(5, 9), 9, 10, 11, slice(12, 13)
FIELD_BLOCK = 13


def trajectory_of_block(block: np.ndarray) -> PlanarTrajectory:
    """The :class:`~hydrosleigh._types.PlanarTrajectory` whose fields are views of ``block`` (:data:`FIELD_BLOCK`
    columns, the layout of :func:`hydrosleigh.kernels.samples.explicit_grid_fields`)."""
    momenta = block[:, MOMENTA]
    return PlanarTrajectory._of_fields(t=block[:, TIMES], xi=block[:, XI], mu=momenta[:, :3],
                                       multipliers=momenta[:, 3:], orientation=block[:, PHI],
                                       position=block[:, POSITION], energy=block[:, ENERGY],
                                       constraint_residual=block[:, RESIDUAL], method="exact")


def trajectory(constants: tuple, omega0, v10, t, phi0, x0, y0, engine) -> PlanarTrajectory | None:
    """The NumPy engine's one-call trajectory: the exact :class:`~hydrosleigh._types.PlanarTrajectory` from
    ``(omega0, v10, phi0, x0, y0)`` at ``t = 0``, sampled at ``t``, of the sleigh whose tensor gave ``constants``
    (:func:`hydrosleigh.sleigh.compiled_path.kernel_constants`), when ``engine`` resolves to ``"numpy"``; else
    ``None``. Raises nothing of its own.

    It takes a float64 grid that passes :func:`hydrosleigh._validate.time_grid`'s checks (for a transition also
    equally spaced, of a tensor with ``Z != 0``: :func:`applicable`), plain numbers
    (:func:`~hydrosleigh._validate.plain_initial_data`) and data of finite energy, and computes what the general
    path computes (:func:`~hydrosleigh.sleigh.explicit.explicit_solution`, then :func:`single_states` or
    :func:`uniform_fields` into the arrays returned) without its wrappers. Everything else gets ``None`` and
    takes the general path, which names any error."""
    if not (type(t) is np.ndarray and t.dtype == np.float64 and t.ndim == 1 and t.size >= 2
            and (engine == "numpy" or (engine == "auto" and not runs_compiled(engine, t.size, "trajectory")))):
        return None
    values = plain_initial_data(omega0, v10, phi0, x0, y0)
    if values is None or not ordinary_grid(t):
        return None
    omega0, v10, phi0, x0, y0 = values
    J, L1, L2, M, Z, D, E, alpha, beta, c1, c2, energy_scale, physical = constants
    block = np.empty((t.size, FIELD_BLOCK), order="F")
    xi, position, momenta = block[:, XI], block[:, POSITION], block[:, MOMENTA]
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        H, A, sigma, tau0, code = ks.explicit_constants(J, L1, L2, M, Z, D, E, omega0, v10, energy_scale)
        H, A = float(H), float(A)
        if not (math.isfinite(H) and math.isfinite(A)):
            return None
        if code == ks.TRANSITION:
            if Z == 0.0 or not _equally_spaced(t):  # single_states' domain (applicable); uniform motions take any grid
                return None
            out = (xi[:, 0], xi[:, 1], block[:, PHI], position[:, 0], position[:, 1])
            single_states((A, float(tau0), float(sigma), alpha, beta, c1, c2, Z, L1, D, phi0, x0, y0), t, physical,
                          out, [momenta[:, k] for k in range(4)])
        else:
            block[:, PHI] = uniform_fields(omega0, v10, phi0, x0, y0, t, physical, xi, position, momenta)
    xi[:, 2] = 0.0
    block[:, TIMES] = t
    block[:, ENERGY] = H
    block[:, RESIDUAL] = 0.0
    return trajectory_of_block(block)


def uniform_fields(omega0: float, v10: float, phi0: float, x0: float, y0: float, t: np.ndarray, physical, xi,
                   position, momenta) -> np.ndarray:
    """The motion with constant velocities (an equilibrium, rest, or every motion when ``L1 = Z = 0``):
    ``omega, v1`` into the first two columns of ``xi``, ``x, y`` into ``position`` ``(m, 2)``
    (:func:`~hydrosleigh.kernels.sleigh.uniform_motion`), the momenta and the multiplier (0) into ``momenta``
    ``(m, 4)`` (:func:`~hydrosleigh.kernels.reaction.blade_fields` in the tensor of ``physical``); returns ``phi``."""
    phi, position[:, 0], position[:, 1] = ks.uniform_motion(omega0, v10, t, phi0, x0, y0)
    xi[:, 0], xi[:, 1] = omega0, v10
    momenta[:] = kr.blade_fields(*physical[:3], 1.0, 0.0, physical[3], omega0, v10, 0.0, 0.0)
    return phi


def applicable(Z: float, t: np.ndarray) -> bool:
    """Whether :func:`single_states` takes a solution with this (normalised) ``Z`` on the grid ``t``: ``Z != 0``
    and ``t`` equally spaced (near-classical solutions get their positions replaced afterwards)."""
    return Z != 0.0 and t.ndim == 1 and t.size >= 2 and _equally_spaced(t)


def _equally_spaced(t: np.ndarray) -> bool:
    """Whether ``t`` is ``first + k step`` to ``GRID_RTOL`` of its largest time (the compiled engine's
    :func:`~hydrosleigh.kernels.samples.equally_spaced`), in blocks: a temporary of the grid's size would be
    fresh memory at every call."""
    m = t.size
    first, last = float(t[0]), float(t[-1])
    step = (last - first) / (m - 1)
    tolerance = kp.GRID_RTOL * max(abs(first), abs(last))
    for start in range(0, m, _GRID_BLOCK):
        stop = min(start + _GRID_BLOCK, m)
        deviation = np.arange(start, stop, dtype=np.float64)
        deviation *= step
        deviation += first
        deviation -= t[start:stop]
        if not max(-float(deviation.min()), float(deviation.max())) <= tolerance:
            return False
    return True


def _composite(integrand, lo: float, hi: float, width: float) -> np.ndarray:
    """``int_lo^hi`` of both components (Gauss rules on equal panels no wider than ``width``), ``(2,)``."""
    if lo == hi:
        return np.zeros(2)
    panels = max(math.ceil(abs(hi - lo) / width), 1)
    part = 0.5 * (hi - lo) / panels
    nodes = (lo + part * (2.0 * np.arange(panels) + 1.0))[:, None] + part * q.NODES
    return part * (integrand(nodes[None]) @ q.WEIGHTS).sum(axis=-1)[:, 0]


def single_states(constants, t: np.ndarray, physical, out=None, reaction_out=None):
    """``(omega, v1, phi, x, y)`` ``(1, m)`` each and ``k, p1, p2, lambda`` (four ``(m,)``; ``physical = (J, L2,
    M, sqrt D)``, or ``None`` for none) of one solution on the equally spaced grid ``t``, written into ``out``
    (five ``(m,)`` arrays) and ``reaction_out`` (four) when given. ``constants``: the solution's fields of
    :class:`~hydrosleigh.sleigh.records.SolutionArrays` as floats, in order
    (:meth:`~hydrosleigh.sleigh.explicit.ExplicitSolution.constants`).

    The closed forms run over blocks of :data:`CHUNK` samples, whose temporaries stay in the cache (on a
    million samples each NumPy pass over fresh memory costs more than its arithmetic)."""
    A, tau0, sigma, alpha, beta, c1, c2, Z, L1, D, phi0, x0, y0 = constants
    sigma_c1, sigma_c2 = sigma * c1, sigma * c2
    offset_phi = ks.heading_offset(tau0, sigma_c1, alpha, phi0)
    m = t.size
    omega, v1, phi, x, y = [np.empty(m) for _ in range(5)] if out is None else out
    if physical is not None and reaction_out is None:
        reaction_out = [np.empty(m) for _ in range(4)]
    T = A * t + tau0
    for start in range(0, m, CHUNK):
        rows = slice(start, start + CHUNK)
        phi[rows], sech = ks.heading(T[rows], sigma_c1, alpha, offset_phi)
        tanh = np.tanh(T[rows])
        u_omega, u_v1 = ks.unit_velocities(alpha, beta, sigma_c1, sigma_c2, tanh, sech)
        np.multiply(A, u_omega, out=omega[rows])
        np.multiply(A, u_v1, out=v1[rows])
        if physical is not None:
            J, L2, M, root_D = physical
            fields = kr.blade_fields(J, L2, M, A, sigma, root_D, omega[rows], v1[rows], sech, tanh)
            for target, values in zip(reaction_out, fields, strict=True):
                target[rows] = values
    table = drift_table(c1, alpha) if m <= TABLE_SAMPLES else None
    if table is not None:
        drift = table.drift(T, tau0, sigma, offset_phi)
    else:
        drift = _drift(t, T, (A, tau0, alpha, beta, sigma_c1, sigma_c2, offset_phi))
    offset, scale = ks.point_c(sigma, Z, L1, D)
    cx0, cy0 = ks.body_point(x0, y0, phi0, offset)
    for start in range(0, m, CHUNK):
        rows = slice(start, start + CHUNK)
        x[rows], y[rows] = ks.body_point_cs(scale * drift[0, rows] + cx0, scale * drift[1, rows] + cy0,
                                            np.cos(phi[rows]), np.sin(phi[rows]), -offset)
    return [a[None, :] for a in (omega, v1, phi, x, y)], reaction_out


def _drift(t, T, constants):
    """``int_{tau0}^{T} sech s e^{i phi(s)} ds`` at the samples (frozen beyond ``|T| = T_CUT``), ``(2, m)``."""
    A, tau0, alpha, beta, sigma_c1, sigma_c2, offset_phi = constants
    window = kp.T_CUT
    integrand = q.Integrand(sigma_c1, alpha, offset_phi, False, beta, sigma_c2)
    width = float(integrand.widths[0])
    tau_c = min(max(tau0, -window), window)
    # T increases along the grid (A > 0): the samples with |T| <= window are one run, found by bisection
    before, after = int(T.searchsorted(-window)), int(T.searchsorted(window, side="right"))
    inside = after - before
    if inside >= 2:
        first, last = before, after - 1
        lo, hi = float(T[first]), float(T[last])
        intervals = last - first
        step_T = A * ((t[last] - t[first]) / intervals)  # not (hi - lo): A t may be below an ulp of tau0
        group, split = kp.grid_layout(step_T / width, float(intervals))
        anchor = tau_c if lo <= tau_c <= hi else lo
        run = q.running_integral_grid(integrand, T[None, first:last + 1], np.array([step_T]), np.array([anchor]),
                                      int(group), int(split))[:, 0]
        if anchor != tau_c:
            run -= _composite(integrand, lo, tau_c, width)[:, None]
        if inside == T.size:  # every sample inside the window: the quadrature's own array, not a copy of it
            return run
        drift = np.empty((2, T.size))
        drift[:, first:last + 1] = run
        start, start_value, end, end_value = lo, run[:, 0], hi, run[:, -1]
    else:
        drift = np.empty((2, T.size))
        if inside == 1:
            drift[:, before] = _composite(integrand, tau_c, float(T[before]), width)
        start, start_value, end, end_value = tau_c, np.zeros(2), tau_c, np.zeros(2)
    if before:
        drift[:, :before] = (start_value + _composite(integrand, start, -window, width))[:, None]
    if after < T.size:
        drift[:, after:] = (end_value + _composite(integrand, end, window, width))[:, None]
    return drift
