"""The drift of the point C as one function of ``T`` per tensor, tabulated once and shared by every initial datum.

During a transition C moves with ``dC/dT = scale sech T e^{i phi(T)}`` (the proof of Proposition 4.1 of [1]_,
:func:`~hydrosleigh.kernels.sleigh.point_c`) and ``phi = c gd T + alpha log(2 cosh T) + offset`` (eq. (22) of
[1]_, ``c = sigma c1``). ``alpha`` and ``c1`` are constants of the tensor (eq. (21) of [1]_); only the sign
``sigma`` and the ``offset`` (through ``phi0`` and ``tau0``) depend on the initial data. So with

.. math:: F(T) = \\int_0^T \\operatorname{sech} s\\; e^{i(c_1 \\operatorname{gd} s + \\alpha \\log(2\\cosh s))}\\, ds

the drift from ``tau0`` is ``e^{i offset} sigma (F(sigma T) - F(sigma tau0))`` (``gd`` is odd and ``log cosh``
even, so the ``c = -c1`` function is ``-F(-T)``), with ``T`` and ``tau0`` clamped to ``[-T_CUT, T_CUT]``
(beyond, C is frozen to machine precision, as in :mod:`hydrosleigh.sleigh.trajectory`). One table of ``F``
per tensor replaces the Gauss nodes of every later trajectory of that sleigh by one polynomial evaluation per
sample: on the NumPy engine a trajectory of 11 samples no longer evaluates the integrand at some 700 nodes.

The table: equal panels of half-width ``h``, a power of two (so that a sample's panel and its local
coordinate ``(T - centre) / h`` are exact: no rounding of ``T`` against a far edge, which ``sqrt(D)/Z`` would
amplify), with edges at the multiples of ``2h`` and ``F(0) = 0`` at one of them. On each panel the integrand
is interpolated at :data:`NODES_PER_PANEL` Gauss-Legendre nodes and the interpolant's antiderivative is
written as a polynomial in the local coordinate, its Legendre coefficients below ``2^-56`` of ``max(1, max |F|)``
dropped (on panels this small they decay by a factor of 40 or more per degree: about nine are kept), then in
its monomial form for a Horner evaluation.
``h <= min(1/32, 1/(4 (|alpha| + |c1|)))``: the integrand's singularities (``T = +-i pi/2``) are then 50 half-widths
away and its phase turns by at most 1/4 radian per half-width, so the interpolation error is ~1e-20. The
values at the edges are the panels' integrals summed outward from ``F(0) = 0``, with the rounding of each
addition carried (a compensated prefix sum: with a plain one the example's table, 1280 panels, is 5.1e-15 off
mpmath at ``|T|`` of 20 to 40 instead of 2.5e-16).

Cost: about 1 ms to build for the example's tensor (15,000 integrand nodes), once per tensor (the last 8 are
kept); a later trajectory of up to 2048 samples then costs one Horner evaluation of degree ~8 per sample. The
build is deterministic: a trajectory has the same bits whether its table was built by this call or before.

References
----------
.. [1] Yu. N. Fedorov and L. C. Garcia-Naranjo, "The hydrodynamic Chaplygin sleigh",
   J. Phys. A: Math. Theor. 43 (2010) 434013, arXiv:1004.4484.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np

from ..kernels import positions as kp
from .quadrature import antiderivative_matrix

__all__ = ["MAX_HALF_WIDTH", "MAX_PANELS", "NODES_PER_PANEL", "DriftTable", "drift_table"]

NODES_PER_PANEL = 12
MAX_HALF_WIDTH = 1.0 / 32.0
PHASE_PER_HALF_WIDTH = 0.25  # radians of phi per half-width at most
MAX_PANELS = 1 << 14  # a table is at most ~3 MB; tensors that would need more take the Gauss panels per call
TRUNCATION = 2.0**-56  # Legendre coefficients below this fraction of max(1, max |F|) on every panel are dropped


@functools.cache
def _rules() -> tuple:
    """The nodes, node values -> Legendre coefficients of the antiderivative ``(K + 1, K)``, and the monomial
    coefficients of ``P_0 .. P_K`` as columns ``(K + 1, K + 1)``: built at the first table, not at import."""
    nodes, weights = np.polynomial.legendre.leggauss(NODES_PER_PANEL)
    size = NODES_PER_PANEL + 1
    to_monomial = np.stack([np.pad(np.polynomial.legendre.leg2poly(np.eye(size)[j]), (0, size))[:size]
                            for j in range(size)], axis=1)
    return nodes, antiderivative_matrix(nodes, weights), to_monomial


@dataclass(frozen=True)
class DriftTable:
    """``F`` of the module docstring for one tensor's ``c1, alpha``: ``coefficients[k, :, p]`` is the degree-``k``
    coefficient of ``(Re F, Im F)`` on panel ``p`` (centre ``(2 (p - edges) + 1) half``) in the local coordinate."""

    c1: float
    alpha: float
    half: float
    edges: int  # panels on each side of T = 0
    coefficients: np.ndarray  # (degree + 1, 2, 2 edges), read-only

    def __post_init__(self):
        if not (self.half > 0.0 and self.coefficients.shape[1:] == (2, 2 * self.edges)
                and np.all(np.isfinite(self.coefficients))):
            raise ValueError("DriftTable: inconsistent or non-finite table")

    def values(self, T: np.ndarray) -> np.ndarray:
        """``(Re F, Im F)`` at ``T`` (1-D, clamped to ``[-T_CUT, T_CUT]`` here), ``(2, m)``."""
        if not (T.size and -kp.T_CUT <= T.min() and T.max() <= kp.T_CUT):  # two reductions: cheaper than a copy
            T = kp.clamp(T)
        panel = np.floor(T * (0.5 / self.half))  # exact: half is a power of two; >= -edges since T >= -T_CUT
        np.minimum(panel, self.edges - 1, out=panel)  # T = T_CUT may be the right edge of the last panel
        local = (T - (2.0 * panel + 1.0) * self.half) * (1.0 / self.half)  # an exact difference (Sterbenz)
        panel += self.edges
        rows = self.coefficients.take(panel.astype(np.intp), axis=2)  # (degree + 1, 2, m)
        total = rows[-1].copy()
        for k in range(rows.shape[0] - 2, -1, -1):  # Horner: both components at once
            total *= local
            total += rows[k]
        return total

    def drift(self, T: np.ndarray, tau0: float, sigma: float, offset: float) -> np.ndarray:
        """``int_{tau0}^{T} sech s e^{i phi(s)} ds`` ``(2, m)`` for ``phi = sigma c1 gd s + alpha log(2 cosh s) +
        offset``, clamped to ``|T| <= T_CUT`` (module docstring)."""
        ends = self.values(np.concatenate([[sigma * tau0], sigma * T]))
        re, im = ends[0, 1:] - ends[0, 0], ends[1, 1:] - ends[1, 0]
        cos_offset, sin_offset = sigma * math.cos(offset), sigma * math.sin(offset)
        out = np.empty((2, T.size))
        np.multiply(cos_offset, re, out=out[0])
        out[0] -= sin_offset * im
        np.multiply(sin_offset, re, out=out[1])
        out[1] += cos_offset * im
        return out


@functools.lru_cache(maxsize=8)
def drift_table(c1: float, alpha: float) -> DriftTable | None:
    """The table of ``F`` for ``c1, alpha`` (floats), built once per pair; ``None`` when it would need more than
    :data:`MAX_PANELS` panels (``|alpha| + |c1|`` above about 100)."""
    rate = abs(alpha) + abs(c1)
    if not math.isfinite(rate):
        return None
    half = MAX_HALF_WIDTH
    if rate > 0.0:
        half = min(half, 2.0 ** math.floor(math.log2(PHASE_PER_HALF_WIDTH / rate)))
    edges = math.ceil(kp.T_CUT / (2.0 * half))
    if 2 * edges > MAX_PANELS:
        return None
    rule, antiderivative, to_monomial = _rules()
    centres = (2.0 * np.arange(-edges, edges) + 1.0) * half  # (P,): exact
    nodes = centres[:, None] + half * rule  # (P, K)
    fx, fy = kp.c_integrand(nodes, c1, alpha, 0.0)
    legendre = np.stack([fx, fy]) @ antiderivative.T  # (2, P, K + 1): int from the left edge, local units
    legendre *= half
    totals = legendre.sum(axis=-1)  # the antiderivatives at +1 (P_k(1) = 1): each panel's integral
    left = _left_edges(totals, edges)
    # truncated in the Legendre basis, whose coefficients are the polynomial's size on the panel (|P_k| <= 1):
    # the high monomial coefficients are the rounding noise of those (~1e-17) times the large monomial
    # coefficients of P_k, which cancel in the sum but not once cut
    size = np.max(np.abs(legendre), axis=(0, 1))  # (K + 1,)
    degree = int(np.flatnonzero(size > TRUNCATION * max(float(np.max(np.abs(left))), 1.0))[-1])
    monomial = legendre[..., :degree + 1] @ to_monomial[:degree + 1, :degree + 1].T  # (2, P, degree + 1)
    monomial[..., 0] += left
    coefficients = np.ascontiguousarray(monomial.transpose(2, 0, 1))
    coefficients.flags.writeable = False
    return DriftTable(float(c1), float(alpha), half, edges, coefficients)


def _left_edges(totals: np.ndarray, edges: int) -> np.ndarray:
    """``F`` at the left edge of each panel ``(2, 2 edges)`` from the panels' integrals, summed outward from
    ``F(0) = 0`` (the left edge of panel ``edges``) with compensation."""
    out = np.empty_like(totals)
    out[:, edges:] = _prefix(totals[:, edges:], exclusive=True)  # F(left edge) = sum of the panels before
    out[:, :edges] = -_prefix(totals[:, edges - 1::-1], exclusive=False)[:, ::-1]  # minus the panels after
    return out


def _prefix(values: np.ndarray, exclusive: bool) -> np.ndarray:
    """Running sums along the last axis (inclusive or exclusive of each element), each addition's rounding
    carried in a second running sum (the error-free TwoSum of the plain running sum's steps)."""
    plain = np.cumsum(values, axis=-1)
    before = np.concatenate([np.zeros(values.shape[:-1] + (1,)), plain[..., :-1]], axis=-1)
    # TwoSum(before, value) = plain + error, exactly
    virtual = plain - before
    error = (before - (plain - virtual)) + (values - virtual)
    total = plain + np.cumsum(error, axis=-1)
    if not exclusive:
        return total
    return np.concatenate([np.zeros(values.shape[:-1] + (1,)), total[..., :-1]], axis=-1)
