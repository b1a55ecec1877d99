"""The closed forms of the planar hydrodynamic Chaplygin sleigh (sections 3 and 4 of [1]_), each written once.

Every function is a kernel (:func:`~hydrosleigh.kernels._jit.jit`): plain arithmetic and NumPy ufuncs, so
that it broadcasts over arrays (the batch API), runs on scalars (the single-case API) and compiles under
numba (the compiled engine). Undefined values are NaN; nothing here validates input. Tensors are in the
layout of section 3 of [1]_, ``[[J, -L2, L1], [-L2, M, Z], [L1, Z, N]]`` in the order (omega, v1, v2).

The NumPy engine calls these functions under ``numpy.errstate(divide="ignore", invalid="ignore")``: the
branches a :func:`~hydrosleigh.kernels._jit.where` discards may divide by zero.

References
----------
.. [1] Yu. N. Fedorov and L. C. Garcia-Naranjo, "The hydrodynamic Chaplygin sleigh",
   J. Phys. A: Math. Theor. 43 (2010) 434013, arXiv:1004.4484.
"""

from __future__ import annotations

import math

import numpy as np

from ._jit import jit, where
from .special import cosh_minus_cos_over_sinh, exp_parts, gd_from, log2cosh_from, sech_from

__all__ = ["ON_LINE_TOLERANCE", "PI", "reduced_determinant", "line_energy", "solution_constants", "kinetic_energy",
           "amplitude", "power_of_two_scale", "explicit_constants", "unit_velocities", "heading", "heading_from",
           "heading_offset", "c_coordinate", "point_c", "body_point", "body_point_cs", "limit_radius",
           "center_distance", "turning_angle", "stability_rate", "limit_rotation", "has_invariant_measure",
           "uniform_motion", "asymptotic_fields", "asymptotic_rows"]

# Regime codes, in the order of hydrosleigh.sleigh.records.Regime.
TRANSITION, EQUILIBRIUM, ALL_EQUILIBRIA, REST = 0, 1, 2, 3
# sech(tau0) below this (|tau0| > 36) is rounding noise of data meant to lie on the line of equilibria
ON_LINE_TOLERANCE = 8.0 * 2.220446049250313e-16
PI = math.pi


@jit
def reduced_determinant(J, L2, M):
    """``D = M J - L2^2 = det(I) (I^-1)_33 > 0``, defined after eq. (16) of [1]_."""
    return M * J - L2 * L2


@jit
def line_energy(J, L1, L2, M, Z):
    """``E = J Z^2 + 2 L1 L2 Z + M L1^2 = (Z, -L1, 0) I (Z, -L1, 0)^T``, eq. (19) of [1]_; zero iff
    ``L1 = Z = 0``."""
    return J * (Z * Z) + 2.0 * L1 * L2 * Z + M * (L1 * L1)


@jit
def solution_constants(J, L1, L2, M, Z):
    """``D, E`` and the constants of eq. (21) of [1]_ (NaN where ``E = 0``):

    .. math::
        \\alpha = -\\frac{DZ}{E},\\quad \\beta = \\frac{DL_1}{E},\\quad
        c_1 = \\sqrt D\\,\\frac{ZL_2 + ML_1}{E},\\quad c_2 = \\sqrt D\\,\\frac{L_1L_2 + ZJ}{E}.
    """
    D = reduced_determinant(J, L2, M)
    E = line_energy(J, L1, L2, M, Z)
    safe_E = where(E == 0.0, np.nan, E)
    root_d = np.sqrt(D)
    return (D, E, -D * Z / safe_E, D * L1 / safe_E, root_d * (Z * L2 + M * L1) / safe_E,
            root_d * (L1 * L2 + Z * J) / safe_E)


@jit
def kinetic_energy(J, L2, M, omega, v1):
    """The reduced energy ``H = (J omega^2 + M v1^2 - 2 L2 omega v1) / 2`` (section 3 of [1]_)."""
    return 0.5 * (J * omega * omega + M * v1 * v1 - 2.0 * L2 * omega * v1)


@jit
def amplitude(H, D, E):
    """``A >= 0`` from ``H = D^2 A^2 / (2E)`` (section 4 of [1]_); 0 at rest or when ``E = 0``."""
    return where((H > 0.0) & (E != 0.0), np.sqrt(np.abs(2.0 * H * E)) / D, 0.0)


@jit
def explicit_constants(J, L1, L2, M, Z, D, E, omega0, v10, energy_scale):
    """``H, A, sigma, tau0`` and the regime code of the explicit solution through ``(omega0, v10)`` at
    ``t = 0`` (eq. (20) of [1]_ with ``T = A t + tau0``), for a tensor normalised by ``energy_scale`` (a power of
    two; ``H`` is the energy of the tensor before normalising, ``energy_scale`` times that of the normalised one).

    ``A`` comes from velocities scaled by a power of two (:func:`power_of_two_scale`: no underflow of ``H``) and
    ``tau0`` without cancellation from
    ``sigma sech tau0 = (L1 omega0 + Z v10) / (A sqrt D)`` and
    ``tanh tau0 = ((Z L2 + M L1) v10 - (L1 L2 + Z J) omega0) / (A D)`` as
    ``tau0 = arcsinh(tanh / |sech|)``. The regime is :data:`TRANSITION`, :data:`EQUILIBRIUM` (data on the
    line ``L1 omega + Z v1 = 0``), :data:`REST` (``H = 0``) or :data:`ALL_EQUILIBRIA` (``L1 = Z = 0``);
    ``sigma`` and ``tau0`` are 0 outside the transition.
    """
    # H and A are homogeneous in the velocities: from power-of-two scaled ones, so that no intermediate energy
    # underflows (|omega0| ~ 1e-160 gives H ~ 1e-320, subnormal, and A off by 1e-6)
    scale = power_of_two_scale(np.maximum(np.abs(omega0), np.abs(v10)))
    H_scaled = kinetic_energy(J, L2, M, omega0 / scale, v10 / scale)
    H = H_scaled * (energy_scale * scale * scale)
    A = amplitude(H_scaled, D, E) * scale
    safe_A = where(A > 0.0, A, 1.0)
    signed_sech = (L1 * omega0 + Z * v10) / (safe_A * np.sqrt(D))
    tanh0 = ((Z * L2 + M * L1) * v10 - (L1 * L2 + Z * J) * omega0) / (safe_A * D)
    regime = where(E == 0.0, ALL_EQUILIBRIA,
                   where(A == 0.0, REST, where(np.abs(signed_sech) <= ON_LINE_TOLERANCE, EQUILIBRIUM, TRANSITION)))
    moving = regime == TRANSITION
    sigma = where(moving, where(signed_sech > 0.0, 1.0, -1.0), 0.0)
    tau0 = where(moving, np.arcsinh(tanh0 / np.abs(signed_sech)), 0.0)
    return H, A, sigma, tau0, regime


@jit
def unit_velocities(alpha, beta, sigma_c1, sigma_c2, tanh, sech):
    """``(omega, v1) / A = (alpha tanh T + sigma c1 sech T, beta tanh T + sigma c2 sech T)``, eq. (20) of [1]_."""
    return alpha * tanh + sigma_c1 * sech, beta * tanh + sigma_c2 * sech


@jit
def heading(s, sigma_c1, alpha, offset):
    """``phi = sigma c1 gd(s) + alpha log(2 cosh s) + offset`` and ``sech s`` from one exponential.

    Eq. (22) of [1]_: ``phi_1 = 2 sigma c1 (arctan e^T - pi/4) = sigma c1 gd T`` and
    ``phi_2 = alpha log cosh T + const``; ``offset`` (:func:`heading_offset`) holds the constant.
    """
    a, e, e2 = exp_parts(s)
    return heading_from(s, a, e, e2, sigma_c1, alpha, offset)


@jit
def heading_from(s, a, e, e2, sigma_c1, alpha, offset):
    """:func:`heading` from the parts ``|s|, e = exp(-|s|), e^2`` of
    :func:`~hydrosleigh.kernels.special.exp_parts` (for loops that use ``e`` for more)."""
    return sigma_c1 * gd_from(s, e) + alpha * log2cosh_from(a, e2) + offset, sech_from(e, e2)


@jit
def heading_offset(tau0, sigma_c1, alpha, phi0):
    """The constant of :func:`heading` for which ``phi(tau0) = phi0``."""
    a, e, e2 = exp_parts(tau0)
    return phi0 - (sigma_c1 * gd_from(tau0, e) + alpha * log2cosh_from(a, e2))


@jit
def c_coordinate(L1, Z):
    """The body coordinate ``beta/alpha = -L1/Z`` on ``E2`` of the point C of Proposition 4.1 of [1]_
    (0 for ``Z = 0``)."""
    return -L1 / where(Z == 0.0, -np.inf, Z)


@jit
def point_c(sigma, Z, L1, D):
    """The point C of Proposition 4.1 of [1]_: its body coordinate ``offset`` (:func:`c_coordinate`) and
    ``scale = sigma sqrt(D) / Z``, with ``dC/dT = scale sech T (cos phi, sin phi)`` (the proof of
    Proposition 4.1). For ``Z = 0`` (C at infinity) ``0`` and ``1``: the contact point P itself is
    integrated."""
    return c_coordinate(L1, Z), where(Z == 0.0, 1.0, sigma * np.sqrt(D) / where(Z == 0.0, 1.0, Z))


@jit
def body_point(x, y, phi, offset):
    """The plane position of the body point ``(0, offset)`` of the frame at P = ``(x, y)``, heading ``phi``."""
    return body_point_cs(x, y, np.cos(phi), np.sin(phi), offset)


@jit
def body_point_cs(x, y, cos_phi, sin_phi, offset):
    """:func:`body_point` from ``cos phi`` and ``sin phi`` (for loops that need them for more)."""
    return x - offset * sin_phi, y + offset * cos_phi


@jit
def limit_radius(L1, Z):
    """Radius ``r = |L1 / Z|`` of both limit circles, eq. (18) of [1]_; NaN for ``Z = 0``."""
    return where(Z == 0.0, np.nan, np.abs(c_coordinate(L1, Z)))


@jit
def center_distance(D, Z, alpha, c1):
    """Distance between the centres of the limit circles, eq. (25) of [1]_ (Theorem 4.2); NaN for ``Z = 0``.

    .. math::
        d^2 = \\frac{2\\pi D}{Z^2}\\,\\frac{\\alpha}{c_1^2+\\alpha^2}\\,
              \\frac{\\cosh(\\alpha\\pi) - \\cos(c_1\\pi)}{\\sinh(\\alpha\\pi)}

    The last factor is :func:`~hydrosleigh.kernels.special.cosh_minus_cos_over_sinh` (no overflow for
    large ``|alpha|``); ``|Z|`` divides after the square root, since ``Z^2`` underflows for
    ``|Z| < 1e-154`` while ``d ~ 1/|Z|`` does not.
    """
    ratio = cosh_minus_cos_over_sinh(PI * alpha, PI * c1)  # the sign of alpha
    return where(Z == 0.0, np.nan, np.sqrt(2.0 * PI * D * (alpha * ratio) / (c1 * c1 + alpha * alpha)) / np.abs(Z))


@jit
def turning_angle(c1, Z, L1):
    """The total turning ``|c1| pi`` of the classical-like sleigh ``Z = 0, L1 != 0`` (the limits of
    eq. (23) of [1]_) and its count of whole loops; NaN otherwise."""
    defined = (Z == 0.0) & (L1 != 0.0)
    angle = where(defined, np.abs(c1) * PI, np.nan)
    return angle, np.floor(angle / (2.0 * PI))


@jit
def stability_rate(E, D):
    """``E / D``: on the line of equilibria ``s (-Z, L1)`` the nonzero eigenvalue is ``-s E / D``
    (Proposition 3.2 of [1]_ prints ``-s E``, dropping the ``1/D`` of eq. (16)); NaN for ``E = 0``."""
    return where(E == 0.0, np.nan, E / D)


@jit
def limit_rotation(Z):
    """Sense of rotation on the future limit circle, ``-sign Z`` (``lim omega = A alpha``, ``alpha = -DZ/E``):
    ``+1`` counterclockwise, ``-1`` clockwise, ``0`` straight lines; the past circle has the opposite."""
    return -np.sign(Z)


@jit
def has_invariant_measure(L1, Z):
    """Smooth invariant measure of eq. (16) of [1]_ iff ``L1 = Z = 0`` (the Proposition of section 3)."""
    return (L1 == 0.0) & (Z == 0.0)


@jit
def uniform_motion(omega, v1, t, phi0, x0, y0):
    """Uniform circular (or straight) motion with constant ``omega, v1`` integrated from eq. (17) of [1]_:

    ``phi = phi0 + omega t``, ``x = x0 + v1 t cos(phi0 + omega t/2) sinc(omega t/2)`` (``sin`` for ``y``),
    exact and without the cancellation of ``(v1/omega)(sin phi - sin phi0)`` for small ``omega t``.
    """
    half = 0.5 * omega * t
    factor = v1 * t * np.sinc(half / PI)
    mid = phi0 + half
    return phi0 + omega * t, x0 + factor * np.cos(mid), y0 + factor * np.sin(mid)


@jit
def asymptotic_fields(J, L1, L2, M, Z):
    """Every initial-data-free asymptotic quantity of a tensor, as a tuple:

    ``D, E, alpha, beta, c1, c2`` (:func:`solution_constants`), the radius (:func:`limit_radius`), the body
    coordinate ``-L1/Z`` of the point C (:func:`point_c`; NaN for ``Z = 0``), the distance of the limit
    centres (:func:`center_distance`), the turning angle and loops (:func:`turning_angle`), the sense of the
    future rotation (:func:`limit_rotation`), :func:`stability_rate` and :func:`has_invariant_measure`.
    """
    D, E, alpha, beta, c1, c2 = solution_constants(J, L1, L2, M, Z)
    turning, loops = turning_angle(c1, Z, L1)
    centre = where(Z == 0.0, np.nan, c_coordinate(L1, Z))  # limit_radius is its absolute value
    return (D, E, alpha, beta, c1, c2, np.abs(centre), centre, center_distance(D, Z, alpha, c1), turning,
            loops, limit_rotation(Z), stability_rate(E, D), has_invariant_measure(L1, Z))


@jit
def power_of_two_scale(magnitude):
    """1 for ``magnitude`` in ``[2^-64, 2^64]`` (or 0), else the power of two ``s = 2^(floor(log2 magnitude) +
    1)`` (an integer power: ``exp2`` of it is exact), ``magnitude / s`` in ``[1/2, 1)`` up to the rounding of
    ``log2``. The divisor that normalises a tensor by its largest diagonal entry (which bounds every entry of a
    positive-definite tensor), and initial velocities by the larger of them: dividing by a power of two is
    exact and every closed form here is homogeneous, so the normalised values give the same motion, and in the
    band (where no product of the closed forms over- or underflows) the same bits."""
    inside = ((magnitude >= 2.0**-64) & (magnitude <= 2.0**64)) | (magnitude == 0.0)
    return where(inside, 1.0, np.exp2(np.floor(np.log2(where(inside, 1.0, magnitude))) + 1.0))


@jit
def store_asymptotic_fields(out, i, J, L1, L2, M, Z):
    """:func:`asymptotic_fields` of one tensor into element ``i`` of the 14 rows ``out`` (a ``(14, n)`` array or
    a tuple of 14 ``(n,)`` arrays; compiled loops)."""
    D, E, alpha, beta, c1, c2, radius, centre, distance, turning, loops, rotation, rate, invariant = (
        asymptotic_fields(J, L1, L2, M, Z))
    out[0][i], out[1][i], out[2][i], out[3][i], out[4][i], out[5][i] = D, E, alpha, beta, c1, c2
    out[6][i], out[7][i], out[8][i], out[9][i], out[10][i] = radius, centre, distance, turning, loops
    out[11][i], out[12][i], out[13][i] = rotation, rate, 1.0 if invariant else 0.0


@jit
def asymptotic_rows(J, L1, L2, M, Z, out):
    """:func:`asymptotic_fields` of ``n`` tensors into the rows of ``out`` (``(14, n)`` or 14 ``(n,)`` arrays),
    one pass (the compiled engine's loop)."""
    for i in range(J.size):
        store_asymptotic_fields(out, i, J[i], L1[i], L2[i], M[i], Z[i])
