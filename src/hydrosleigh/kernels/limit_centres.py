"""The limit centres of a transition (Proposition 4.1 of [1]_) in closed form: the drift of the point C by the
series of :mod:`hydrosleigh.kernels.drift_series`, without quadrature.

The limit centres are ``C(0) + scale I(tau0, +-inf)`` with ``I(a, b) = int_a^b sech s e^{i phi(s)} ds``
(:func:`~.sleigh.point_c`). With ``G`` of :mod:`~.drift_series` and ``z_tau`` the ``z`` of ``|tau0|``:
``I(tau0, +inf) = e^{i phi_0} G(z_tau)`` for ``tau0 >= 0`` and ``I(tau0, -inf) = e^{i phi_0} G(-z_tau)`` for
``tau0 < 0``; the other side adds or removes the whole line
``W = I(-inf, inf) = 2 e^{i phi(0)} sum_{k odd} gamma_k (sqrt 2 - 1)^k``, whose modulus times ``scale`` is
Theorem 4.2 of [1]_ (a check in the tests). The phase at ``tau0`` is ``phi0`` itself, so no cancellation of
``alpha log(2 cosh tau0)`` enters ``I(tau0, .)``.

The series is tried for ``|alpha| + |c| <=`` :data:`SERIES_LIMIT` (its terms stay within ~1e5 of the sum);
rows where it did not converge or a term exceeded
:data:`~hydrosleigh.kernels.drift_series.LARGEST_TERM` are reported (those take the quadrature,
:mod:`hydrosleigh.sleigh.centres`).

References
----------
.. [1] Yu. N. Fedorov and L. C. Garcia-Naranjo, "The hydrodynamic Chaplygin sleigh",
   J. Phys. A: Math. Theor. 43 (2010) 434013, arXiv:1004.4484.
"""

from __future__ import annotations

import numpy as np

from ._jit import jit, where
from .drift_series import limit_sums, z_of
from .sleigh import body_point, heading, heading_offset, point_c

__all__ = ["SERIES_LIMIT", "limit_drifts", "limit_centre_points", "limit_centre_rows"]

SERIES_LIMIT = 8.0  # |alpha| + |c| up to which the terms stay within ~1e5 of the sum (module docstring)


@jit
def limit_drifts(tau0, sigma_c1, alpha, phi0, spare=0):
    """The drifts ``I(tau0, -inf)`` and ``I(tau0, +inf)`` of C in units of ``scale`` (complex, module
    docstring) and whether the series converged (``spare``: :func:`~.drift_series.limit_sums`)."""
    sign = where(tau0 < 0.0, -1.0, 1.0)
    odd, at_z, converged = limit_sums(sigma_c1, alpha, sign * z_of(np.exp(-np.abs(tau0))), spare)
    # the heading at T = 0 from the scalar 0.0: the same values as from an array of zeros (gd(+-0) = +-0 adds
    # nothing), without a pass over the data for each of its dozen operations
    phi_zero = heading(0.0, sigma_c1, alpha, heading_offset(tau0, sigma_c1, alpha, phi0))[0]
    whole = 2.0 * np.exp(1j * phi_zero) * odd  # I(-inf, inf)
    part = np.exp(1j * phi0) * at_z  # I(tau0, inf) for tau0 >= 0, I(tau0, -inf) for tau0 < 0
    nothing = 0.0 * whole
    before = tau0 < 0.0
    future = part + where(before, whole, nothing)
    past = part - where(before, nothing, whole)
    return past, future, converged


@jit
def limit_centre_points(A, tau0, sigma, alpha, beta, c1, c2, Z, L1, D, phi0, x0, y0, spare=0):
    """``past_x, past_y, future_x, future_y`` of C (the fields of
    :class:`hydrosleigh.sleigh.records.SolutionArrays`, transition and ``Z != 0``) and ``converged``
    (``spare``: :func:`~.drift_series.limit_sums`)."""
    offset, scale = point_c(sigma, Z, L1, D)
    cx0, cy0 = body_point(x0, y0, phi0, offset)
    past, future, converged = limit_drifts(tau0, sigma * c1, alpha, phi0, spare)
    return (cx0 + scale * past.real, cy0 + scale * past.imag, cx0 + scale * future.real,
            cy0 + scale * future.imag, converged)


@jit
def limit_centre_rows(A, tau0, sigma, alpha, beta, c1, c2, Z, L1, D, phi0, x0, y0, out, converged):
    """:func:`limit_centre_points` of ``n`` solutions into the rows of ``out`` ``(4, n)`` and ``converged``
    ``(n,)`` (the compiled engine's loop)."""
    for i in range(A.size):
        out[0, i], out[1, i], out[2, i], out[3, i], converged[i] = limit_centre_points(
            A[i], tau0[i], sigma[i], alpha[i], beta[i], c1[i], c2[i], Z[i], L1[i], D[i], phi0[i], x0[i], y0[i])
