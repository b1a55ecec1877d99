"""The fast paths of exact trajectories against the existing ones, on the extreme inputs of
``tests/test_kernels_engines.py`` (a generic tensor, Z = 1e-160, L1 = 0, Z = 0, L1 = Z = 0, data on the line of
equilibria, rest, phases |A t| up to 1e8):

- the closed-form momenta and blade reaction (``kernels.reaction``) against the generic EPS engine
  (``EPSSystem.momentum``, ``EPSSystem.multipliers``), 1e-12 of the scale ``|mu| |xi|``;
- the compiled one-pass loop (``kernels.samples.grid_states``: C frozen past T_CUT, anchors anywhere, grids of
  one sample up) and the NumPy engine against the clamped general quadrature evaluated at every sample (the path
  both engines took before), 1e-12 of the length scale.
"""

from __future__ import annotations

import numpy as np
import pytest

from hydrosleigh import PlanarInertia, PlanarSleigh
from hydrosleigh.sleigh import trajectory as tr

from hydro_testing import length_scale

BASE = dict(J=5.0, L1=1.5, L2=0.9, M=6.1, N=14.2, Z=4.4)
TENSORS = [BASE, {**BASE, "Z": 1e-160}, {**BASE, "L1": 0.0}, {**BASE, "Z": 0.0}, {**BASE, "L1": 0.0, "Z": 0.0},
           dict(J=1.0, L1=2.0, L2=-0.2, M=6.1, N=14.2, Z=0.3)]
IDS = ["generic", "Z=1e-160", "L1=0", "Z=0", "L1=Z=0", "other"]


def _initial(c):
    """Generic data, data on the line of equilibria L1 omega + Z v1 = 0, and rest."""
    on_line = (-c["Z"] * 0.7, c["L1"] * 0.7) if (c["Z"], c["L1"]) != (0.0, 0.0) else (0.4, 0.2)
    return [(0.3, -1.0), (-1.0, 3.0), on_line, (0.0, 0.0)]


def _grids(sol):
    """Grids in t: across the transition, |A t| to 1e3 and 1e8, one side only, one and two samples, 11."""
    A = sol.A if sol.A > 0.0 else 1.0
    centre = sol.time_shift
    return [np.linspace(-40.0, 40.0, 401) / A, np.linspace(-1e3, 1e3, 1001) / A, np.linspace(-1e8, 1e8, 201) / A,
            centre + np.linspace(3.0, 90.0, 301) / A, centre + np.linspace(-50.0, -45.0, 7) / A, np.array([2.5 / A]),
            np.array([-1.0, 1.5]) / A, np.linspace(-30.0, 30.0, 11) / A]


@pytest.mark.parametrize("tensor", TENSORS, ids=IDS)
def test_closed_form_multipliers_equal_the_eps_engine(tensor):
    sleigh = PlanarSleigh(PlanarInertia(**tensor))
    system = sleigh.eps_system
    for omega0, v10 in _initial(tensor):
        sol = sleigh.solution(omega0, v10)
        for t in _grids(sol):
            traj = sleigh.trajectory(omega0, v10, t, phi0=0.3, x0=1.0, y0=-2.0)
            mu = system.momentum(traj.xi)
            scale = 1e-300 + np.linalg.norm(mu, axis=1) * np.linalg.norm(traj.xi, axis=1)
            assert np.all(np.abs(traj.mu - mu) <= 1e-12 * scale[:, None])
            generic = system.multipliers(mu)
            assert np.all(np.abs(traj.multipliers - generic) <= 1e-12 * scale[:, None])


def _existing(sol, t, x0, y0):
    """The clamped general quadrature at every sample (a 2-D grid never takes the grid paths)."""
    record = sol.arrays(x0, y0)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        state = tr._numpy_states(record, t[None, :])
        tr._near_classical_fix(record, t[None, :], state)
    return [s[0] for s in state]


@pytest.mark.parametrize("engine", ["numpy", "numba"])
@pytest.mark.parametrize("tensor", TENSORS, ids=IDS)
def test_fast_paths_equal_the_general_quadrature(tensor, engine):
    if engine == "numba":
        pytest.importorskip("numba", reason="numba (the [fast] extra) is not installed")
    sleigh = PlanarSleigh(PlanarInertia(**tensor))
    for omega0, v10 in _initial(tensor):
        sol = sleigh.solution(omega0, v10, 0.3)
        if sol.regime != "transition":
            continue
        length = length_scale(sleigh.inertia)
        for t in _grids(sol):
            xi, _mu, _multipliers, phi, position = tr.exact_fields(sol, t, 1.0, -2.0, engine=engine)
            got = [xi[:, 0], xi[:, 1], phi, position[:, 0], position[:, 1]]
            want = _existing(sol, t, 1.0, -2.0)
            for k, name in enumerate(("omega", "v1", "phi")):
                np.testing.assert_allclose(got[k], want[k], rtol=1e-12, atol=1e-300, err_msg=name)
            # an ulp of phi ~ 1e8 moves P by ~1e-8 r in any implementation (as in test_kernels_engines)
            tol = 1e-12 * (length + np.maximum(np.abs(want[3]), np.abs(want[4]))) + 4e-16 * np.abs(want[2]) * length
            for k, name in ((3, "x"), (4, "y")):
                assert np.all(np.abs(got[k] - want[k]) <= tol), (name, t.size, float(np.max(np.abs(got[k] - want[k]))))


@pytest.mark.parametrize("alpha, c", [(-1.6, 0.87), (0.0, 0.0), (3.0, -2.0), (-10.0, 5.0), (1e-160, 1.0),
                                      (30.0, 0.1), (0.2, 8.0)])
@pytest.mark.parametrize("side", [1.0, -1.0])
def test_tail_series_against_mpmath_quadrature(alpha, c, side):
    """int_T^inf (and int_-inf^-T) of sech s e^{i phi(s)} by the per-sample series of kernels.drift_series against
    mpmath's Gauss-Legendre quadrature at 20 digits over 40 units past T (independent: the integrand written out
    in mpmath; beyond it the integrand is below 1e-18): 1e-16 absolute (the integral is at most pi)."""
    mp = pytest.importorskip("mpmath")
    from hydrosleigh.kernels import drift_series as ds

    mp.mp.dps = 20
    gamma = ds.tail_buffer()
    start, terms = ds.tail_coefficients(c, alpha, gamma)
    assert terms > 0 and start in ds.TAIL_STARTS
    reach = ds.tail_reach(gamma, start)

    def phi(s):
        return c * (2 * mp.atan(mp.e**s) - mp.pi / 2) + alpha * mp.log(2 * mp.cosh(s)) + mp.mpf("0.3")

    for T in (start, start + 4.0):
        ends = (T, T + 40) if side > 0 else (-T - 40, -T)
        pieces = mp.linspace(*ends, 41 if abs(alpha) < 10 else 241)
        exact = mp.quad(lambda s: mp.sech(s) * mp.expj(phi(s)), pieces, method="gauss-legendre")
        p = float(phi(mp.mpf(side * T)))
        got = ds.tail_drift(gamma, ds.terms_at(terms, reach, T - start), np.exp(-T), side, np.cos(p), np.sin(p))
        assert abs(got[0] - float(exact.real)) < 1e-16 and abs(got[1] - float(exact.imag)) < 1e-16, T


def test_new_kernels_agree_across_engines():
    """The kernels the compiled loop adds (heading from its parts, tanh from e^2, the body point from cos and
    sin, the momenta and the reaction, the series) on scalars, in Python and compiled: 1e-12 relative."""
    pytest.importorskip("numba", reason="numba (the [fast] extra) is not installed")
    from hydrosleigh.kernels import drift_series as ds
    from hydrosleigh.kernels import reaction as kr
    from hydrosleigh.kernels import sleigh as ks
    from hydrosleigh.kernels import special
    from hydrosleigh.kernels._jit import compiled

    def same(kernel, *args):
        want, got = np.atleast_1d(kernel(*args)), np.atleast_1d(compiled(kernel)(*args))
        np.testing.assert_allclose(got, want, rtol=1e-12, atol=1e-300, err_msg=kernel.__name__)
        return want

    for s in (-1e8, -40.5, -2.0, -0.5, -1e-9, 0.0, 1e-9, 0.49, 0.7, 40.0, 1e3):
        a, e, e2 = special.exp_parts(s)
        np.testing.assert_allclose(same(special.tanh_from, s, a, e2), np.tanh(s), rtol=4e-16, atol=0.0)
        np.testing.assert_array_equal(same(ks.heading_from, s, a, e, e2, 0.87, -1.6, 0.3),
                                      ks.heading(s, 0.87, -1.6, 0.3))
        same(ks.body_point_cs, 1.0, -2.0, np.cos(s), np.sin(s), 0.34)
        same(kr.blade_momenta, 5.0, 0.9, 6.1, 0.7, -1.0, 5.3, 0.3 * s / (1 + abs(s)), -1.0, e)
        same(kr.blade_reaction, 0.9, 6.1, 0.7, -1.0, 5.3, 0.3, -1.0, np.tanh(s), 2 * e / (1 + e2))
    h = ds.tail_buffer()
    start, terms = ds.tail_coefficients(0.87, -1.6, h)
    fast = ds.tail_buffer()
    assert compiled(ds.tail_coefficients)(0.87, -1.6, fast) == (start, terms)
    np.testing.assert_allclose(fast[:terms + 1], h[:terms + 1], rtol=1e-12, atol=0.0)
    for u in (np.exp(-start), 1e-5, 0.0):
        for side in (1.0, -1.0):
            same(ds.tail_drift, h, terms, u, side, 0.6, 0.8)
