"""The series of C's drift (``kernels/drift_series.py``) against the project's Gauss quadrature of the same
integral, and its two evaluation routes against each other.

The per-sample tails of the compiled trajectory loop (coefficients in a buffer, Horner at each sample) and the
whole-half-line sums of the limit centres (coefficients on the fly) are one series; here the tails are checked
against :func:`hydrosleigh.kernels.samples.composite_gauss` (panels of 20-node Gauss rules, an independent
method) to 1e-14 of the integral's scale (pi), and the two routes against each other to 1e-15. mpmath checks
are in ``test_fast_paths.py`` and ``test_limit_centre_series.py``."""

import numpy as np
import pytest

from hydrosleigh.kernels import drift_series as ds
from hydrosleigh.kernels import positions as kp
from hydrosleigh.kernels import samples as ksm
from hydrosleigh.kernels import sleigh as ks
from hydrosleigh.sleigh import quadrature as q

CASES = [(0.0, 0.0), (1.58, 0.87), (-2.9, -1.9), (0.3, 4.0), (5.0, -2.5)]


@pytest.mark.parametrize("alpha, c", CASES)
@pytest.mark.parametrize("T", [3.5, 7.0, 15.0, -4.0, -12.0])
def test_tail_against_gauss_quadrature(alpha, c, T):
    offset = 0.7
    gamma = ds.tail_buffer()
    window, terms = ds.tail_coefficients(c, alpha, gamma)
    assert terms > 0 and window <= abs(T)
    phi = ks.heading(T, c, alpha, offset)[0]
    got = ds.tail_drift(gamma, ds.terms_at(terms, ds.tail_reach(gamma, window), abs(T) - window), np.exp(-abs(T)),
                        np.sign(T), np.cos(phi), np.sin(phi))
    lo, hi = (T, kp.T_CUT + 20.0) if T > 0 else (-kp.T_CUT - 20.0, T)
    want = ksm.composite_gauss(lo, hi, kp.panel_width(alpha, c), q.NODES, q.WEIGHTS, c, alpha, offset, False, 0.0, 0.0)
    assert abs(complex(*got) - complex(*want)) < 1e-14 * np.pi


@pytest.mark.parametrize("alpha, c", CASES)
@pytest.mark.parametrize("z", [0.02, -0.02, 1e-3, -1e-6])
def test_tail_route_equals_whole_half_line_route(alpha, c, z):
    gamma = ds.tail_buffer()
    _window, terms = ds.tail_coefficients(c, alpha, gamma)
    _odd, at_z, converged = ds.limit_sums(c, alpha, z)
    if not converged:
        pytest.skip("beyond the whole-half-line sums' reach (the tails still converge)")
    assert abs(ds.series_at(gamma, terms, z) - at_z) < 1e-15 * np.pi
