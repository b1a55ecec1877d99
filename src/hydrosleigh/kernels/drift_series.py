"""The drift of the point C in closed form: one power series in ``z = tan(theta/4)`` for every use.

During a transition C moves with ``dC/dT = scale sech T e^{i phi(T)}`` (:func:`~.sleigh.point_c`, the proof of
Proposition 4.1 of [1]_), ``phi = c gd T + alpha log(2 cosh T) + offset`` (eq. (22) of [1]_, ``c = sigma c1``,
:func:`~.sleigh.heading`). For ``T >= 0`` put ``u = e^{-T}`` and ``z = u / (1 + sqrt(1 + u^2))``, i.e.
``z = tan(theta/4)`` with ``theta = pi/2 - gd T``: the half-line ``T >= 0`` is ``0 < z <= sqrt 2 - 1``. Then

.. math:: \\int_T^\\infty \\operatorname{sech} s\\, e^{i\\phi(s)}\\, ds = e^{i\\phi(T)}\\, G(z), \\qquad
          G(z) = \\sum_{k\\ge1} \\gamma_k z^k .

Derivation: ``dz/dT = -z (1 - z^2)/(1 + z^2)``, ``sech T = 4z(1 - z^2)/(1 + z^2)^2`` and
``tanh T = (1 - 6z^2 + z^4)/(1 + z^2)^2``, so ``d/dT [e^{i phi} G] = -sech T e^{i phi}`` with
``phi' = c sech T + alpha tanh T`` is, times ``(1 + z^2)^2``,

.. math:: i(\\alpha + 4cz - 6\\alpha z^2 - 4cz^3 + \\alpha z^4)\\, G - z(1 - z^4)\\, G' = -4z + 4z^3 ,

whose coefficients obey the five-term recurrence (:func:`next_coefficient`, ``gamma_k = 0`` for ``k <= 0``)

.. math:: (i\\alpha - k)\\,\\gamma_k = -4\\delta_{k1} + 4\\delta_{k3} - 4ic\\,\\gamma_{k-1} + 6i\\alpha\\,\\gamma_{k-2}
          + 4ic\\,\\gamma_{k-3} - (i\\alpha + k - 4)\\,\\gamma_{k-4}

(``gamma_1 = 4/(1 - i alpha)``; for ``c = alpha = 0``, ``G = 4 arctan z = pi/2 - gd T``). ``G`` is analytic in
``|z| < 1`` (the poles of ``sech`` at ``T = +-i pi/2`` are at ``z = +-1, +-i``), so the series converges on
the whole half-line with ratio ``sqrt 2 - 1`` at worst, and like ``e^{-|T|}/2`` far out. The past half-line is
the same with ``c -> -c``, which is ``gamma_k -> (-1)^{k+1} gamma_k``: for ``T < 0``,
``int_{-inf}^T sech s e^{i phi(s)} ds = -e^{i phi(T)} G(-z)``. So one series gives

- the drift of C past a window ``|T| > T0`` at each sample of a trajectory (:func:`tail_coefficients`,
  :func:`tail_drift`: a dozen terms at ``T0 = 3``), and
- the limit centres from any ``tau0`` (:mod:`hydrosleigh.kernels.limit_centres`, :func:`limit_sums`):
  ``I(-inf, inf) = 2 e^{i phi(0)} sum_{k odd} gamma_k (sqrt 2 - 1)^k``, which is Theorem 4.2 of [1]_.

The terms are bounded by ``max |G|`` on the circle of the largest ``|z|`` used (about
``exp(0.5 |alpha| + 1.8 |c|)`` at ``sqrt 2 - 1``); the sums lose about ``2^-52`` of the largest term, which
the callers bound (:data:`TAIL_GROWTH`, :data:`LARGEST_TERM`). Checked against mpmath quadrature in
``tests/sleigh/test_fast_paths.py`` and ``tests/sleigh/test_limit_centre_series.py``.

References
----------
.. [1] Yu. N. Fedorov and L. C. Garcia-Naranjo, "The hydrodynamic Chaplygin sleigh",
   J. Phys. A: Math. Theor. 43 (2010) 434013, arXiv:1004.4484.
"""

from __future__ import annotations

import math

import numpy as np

from ._jit import every_but, jit

__all__ = ["Z_HALF", "MAX_TERMS", "TAIL_STARTS", "TAIL_TERMS", "TAIL_RTOL", "TAIL_GROWTH", "TERM_TOLERANCE",
           "LARGEST_TERM", "z_of", "recurrence_factors", "next_coefficient", "tail_coefficients", "tail_reach",
           "terms_at", "series_parts", "series_at", "tail_drift", "limit_sums", "tail_buffer"]

Z_HALF = math.sqrt(2.0) - 1.0  # z at T = 0 (u = 1): the whole half-line is |z| <= Z_HALF
MAX_TERMS = 160  # terms of the whole-half-line sums at most
TAIL_STARTS = (3.0, 6.0, 12.0, 24.0)  # candidate windows T0 of the per-sample tails, smallest first
TAIL_TERMS = 48  # coefficients gamma_1 .. gamma_48 of a per-sample tail at most
TAIL_RTOL = 1e-17  # the first neglected terms of a tail, relative to its first term at the window
TAIL_GROWTH = 64.0  # largest term of a tail allowed, relative to the first (rounding of the sum)
TERM_TOLERANCE = 2.0**-54  # 5.6e-17: the neglected part of a whole-half-line sum (G is ~4 at Z_HALF)
LARGEST_TERM = 128.0  # rounding of the whole-half-line sums <~ 128 * 2^-52 * (a few) ~ 1e-13 of the drift
CHECK_EVERY = 4


@jit
def z_of(u):
    """``z = u / (1 + sqrt(1 + u^2))`` for ``u = e^{-|T|}`` (``tan(theta/4)``, no cancellation)."""
    return u / (1.0 + np.sqrt(1.0 + u * u))


@jit
def recurrence_factors(c, alpha):
    """The factors of :func:`next_coefficient` that do not depend on ``k``: ``(i alpha, 4 i c, 6 i alpha,
    alpha^2)`` (computed once per solution: on arrays each is a pass over the data)."""
    ia = 1j * alpha
    return ia, 4j * c, 6.0 * ia, alpha * alpha


@jit
def next_coefficient(k, factors, g1, g2, g3, g4):
    """``gamma_k`` from ``gamma_{k-1} .. gamma_{k-4}`` (``g1 .. g4``) by the module's recurrence (``k >= 1``),
    with ``factors`` from :func:`recurrence_factors`. The inputs are not modified; on arrays the result is a new
    array."""
    ia, four_ic, six_ia, alpha2 = factors
    # the sum (source - 4ic (g1 - g3) + 6i alpha g2 - (i alpha + k - 4) g4) / (i alpha - k), in that order, with
    # in-place steps on arrays: a third fewer passes over the data than the plain expression, the same bits
    work = g1 - g3
    work *= four_ic
    if k == 1 or k == 3:
        total = (-4.0 if k == 1 else 4.0) - work
        total += six_ia * g2
    else:  # (0 - x) + y is y - x exactly: the zero source costs no pass
        total = six_ia * g2
        total -= work
    # one name for the temporaries: each is released as the next is made, whose memory it then is (in cache)
    work = ia + (k - 4.0)
    work *= g4
    total -= work
    work = -k - ia  # 1 / (i alpha - k) without a complex division
    work *= 1.0 / (k * k + alpha2)
    total *= work
    return total


@jit
def _fill_tail(c, alpha, z0, gamma):
    """``gamma[1:]`` by the recurrence; the count of terms that reaches ``TAIL_RTOL`` at ``z0``, or 0 where a
    term exceeded ``TAIL_GROWTH`` times the first or it did not converge within the buffer."""
    gamma[0] = 0.0
    g1 = g2 = g3 = g4 = 0.0j
    first = 0.0
    power = 1.0
    small = 0
    factors = recurrence_factors(c, alpha)
    for k in range(1, gamma.size):
        g = next_coefficient(k, factors, g1, g2, g3, g4)
        gamma[k] = g
        g1, g2, g3, g4 = g, g1, g2, g3
        power *= z0
        term = abs(g) * power
        if k == 1:
            first = term
            continue
        if term > TAIL_GROWTH * first:
            return 0
        small = small + 1 if term <= TAIL_RTOL * first else 0
        if small == 2:
            return k
    return 0


@jit
def tail_coefficients(c, alpha, gamma):
    """``(T0, terms)``: the smallest window of :data:`TAIL_STARTS` beyond which the per-sample series converges
    (``gamma`` complex, ``TAIL_TERMS + 1``, gets the coefficients); ``(inf, 0)`` when at none."""
    for T0 in TAIL_STARTS:
        terms = _fill_tail(c, alpha, z_of(math.exp(-T0)), gamma)
        if terms > 0:
            return T0, terms
    return math.inf, 0


@jit
def tail_reach(gamma, window):
    """``log(TAIL_GROWTH |gamma_1| z0 / TAIL_RTOL)`` at ``z0 = z(e^{-window})``: with it :func:`terms_at` bounds
    the terms needed farther out."""
    return math.log(TAIL_GROWTH * abs(gamma[1]) * z_of(math.exp(-window)) / TAIL_RTOL)


@jit
def terms_at(terms, reach, excess):
    """Terms needed at ``|T| = window + excess``: each term is at most ``TAIL_GROWTH |gamma_1| z0`` times
    ``(z/z0)^k <= exp(-k (excess - 1e-3))`` (``z0 <= z(e^{-3})``), below ``TAIL_RTOL`` once that exponent
    reaches ``reach``."""
    margin = excess - 1e-3
    if margin <= 0.0:
        return terms
    return min(terms, max(1, int(math.ceil(reach / margin))))


@jit
def series_parts(gamma, terms, z):
    """The real and imaginary parts of ``G(z) = sum_{k=1}^{terms} gamma_k z^k`` at a real ``z`` (Horner): two
    real chains (a complex product per term would cost a third more on the chain, and round the same)."""
    re, im = 0.0, 0.0
    for k in range(terms, 0, -1):
        g = gamma[k]
        re = (re + g.real) * z
        im = (im + g.imag) * z
    return re, im


@jit
def series_at(gamma, terms, z):
    """``G(z)`` of :func:`series_parts`, complex."""
    re, im = series_parts(gamma, terms, z)
    return complex(re, im)


@jit
def tail_drift(gamma, terms, u, side, cos_phi, sin_phi):
    """``int_T^inf`` (``side = 1``, ``T > 0``) or ``int_{-inf}^T`` (``side = -1``, ``T < 0``) of
    ``sech s e^{i phi(s)}`` as ``(x, y)``: ``side e^{i phi(T)} G(side z)``, ``u = e^{-|T|}``."""
    re, im = series_parts(gamma, terms, side * z_of(u))
    re, im = side * re, side * im
    return cos_phi * re - sin_phi * im, sin_phi * re + cos_phi * im


@jit
def limit_sums(c, alpha, z_signed, spare=0):
    """The sums of the whole-half-line series: ``(odd, at_z, converged)`` with ``odd`` the odd terms of ``G``
    at ``Z_HALF`` (``G(Z) - G(-Z) = 2 odd``) and ``at_z = G(z_signed)`` (``|z_signed| <= Z_HALF``). Broadcasts
    (arrays of solutions, or floats). ``converged`` is false where the terms at ``Z_HALF`` were still above
    ``TERM_TOLERANCE`` after :data:`MAX_TERMS` terms, or where one exceeded :data:`LARGEST_TERM`.

    On arrays the terms run until every solution converged; with ``spare > 0``, already once all but ``spare``
    of them did: the others are then reported as not converged, for the caller to run again on their own
    (a few late solutions would otherwise hold the whole array for one or more rounds of terms)."""
    zero = 0.0j * (c + alpha + z_signed)
    g1, g2, g3, g4 = zero, zero, zero, zero
    odd, at_z = zero * 1.0, zero * 1.0  # own arrays (the sums are updated in place), the same bits
    z_complex = z_signed + zero  # the powers of z as complex numbers: no mixed-type product per term
    power, power_z = Z_HALF, z_complex * 1.0  # Z_HALF^k is the same for every solution: a float
    converged = zero.real > 0.0
    largest = 0.0 * zero.real
    previous = largest  # the size of the term before, at the checks
    factors = recurrence_factors(c, alpha)
    for k in range(1, MAX_TERMS + 1):
        g = next_coefficient(k, factors, g1, g2, g3, g4)
        g1, g2, g3, g4 = g, g1, g2, g3
        if k % 2 == 1:
            odd += g * power
        at_z += g * power_z
        phase = k % CHECK_EVERY
        if phase == CHECK_EVERY - 2:  # two consecutive terms (for c = 0 the even ones vanish) ...
            previous = np.abs(g)
            previous *= power
        elif phase == CHECK_EVERY - 1:  # ... both small when the larger is: one comparison, one maximum
            size = np.abs(g)
            size *= power
            size = np.maximum(size, previous)
            largest = np.maximum(largest, size)
            converged = size <= TERM_TOLERANCE
            if every_but(converged, spare):
                break
        power = power * Z_HALF
        power_z *= z_complex
    return odd, at_z, converged & (largest <= LARGEST_TERM)


def tail_buffer() -> np.ndarray:
    """A coefficient buffer for :func:`tail_coefficients`."""
    return np.empty(TAIL_TERMS + 1, dtype=np.complex128)
