"""The closed-form limit centres (kernels/limit_centres: the exactly integrated series of the drift of C)
against independent computations: mpmath quadrature at 30 digits, Theorem 4.2, the Gauss quadrature of
the drift to T_CUT (sleigh.trajectory.limit_centres) and the numerical EPS integration."""

import mpmath as mp
import numpy as np
import pytest

from hydrosleigh import PlanarInertia, PlanarSleigh, batch
from hydrosleigh.kernels import limit_centres as klc
from hydrosleigh.sleigh import trajectory
from hydrosleigh.sleigh.centres import limit_centres

from hydro_testing import random_spd


def _reference(c, alpha, phi0, tau0):
    """``I(tau0, -inf), I(tau0, +inf)`` of sech s exp(i phi(s)) by mpmath at 30 digits."""
    with mp.workdps(30):
        gd = lambda s: 2 * mp.atan(mp.exp(s)) - mp.pi / 2  # noqa: E731
        offset = phi0 - (c * gd(tau0) + alpha * mp.log(2 * mp.cosh(tau0)))
        f = lambda s: mp.sech(s) * mp.expj(c * gd(s) + alpha * mp.log(2 * mp.cosh(s)) + offset)  # noqa: E731
        cuts = sorted({tau0, 0.0, -3.0, 3.0, -10.0, 10.0})
        future = mp.quad(f, [p for p in cuts if p >= tau0] + [mp.inf])
        past = -mp.quad(f, [-mp.inf] + [p for p in cuts if p <= tau0])
    return complex(past), complex(future)


@pytest.mark.parametrize("c, alpha, phi0, tau0", [
    (0.87, 1.58, 0.3, 0.8), (-1.9, 2.9, 1.0, -1.2), (0.3, 0.9, 0.0, 0.0), (1.0, -2.0, 2.0, 5.0),
    (0.0, 1.3, -1.0, -0.3), (0.5, 0.0, 0.1, 30.0), (3.0, 4.0, 0.2, 0.4), (-0.4, 0.7, 0.0, -45.0)])
def test_series_against_mpmath(c, alpha, phi0, tau0):
    """Both drifts to 1e-14 of the sech integral's scale (pi), on both sides of tau0 = 0, far out, c = 0, alpha = 0."""
    past, future, converged = klc.limit_drifts(tau0, c, alpha, phi0)
    want_past, want_future = _reference(c, alpha, phi0, tau0)
    assert converged
    assert abs(past - want_past) < 1e-14 * np.pi and abs(future - want_future) < 1e-14 * np.pi


def _cases(n, seed):
    rng = np.random.default_rng(seed)
    inertias = np.array([random_spd(rng, 3, 4.0) for _ in range(n)])
    return inertias, rng.normal(size=n), rng.normal(size=n) * 2.0, rng.uniform(-3, 3, n)


@pytest.mark.parametrize("engine", ["numpy", "numba"])
def test_series_against_quadrature_and_theorem_4_2(engine):
    """Against the Gauss quadrature of the drift to T_CUT (1e-12 of the length scale) and Theorem 4.2:
    |C(+inf) - C(-inf)| = d (relative 1e-12)."""
    inertias, omega0, v10, phi0 = _cases(300, 7)
    data = batch.asymptotics(inertias, omega0, v10, phi0, 0.5, -0.25, engine="numpy")
    moving = np.flatnonzero(data["regime"] == batch.TRANSITION)
    assert moving.size > 250
    cases = [PlanarSleigh(PlanarInertia.from_matrix(inertias[i])).solution(omega0[i], v10[i], phi0[i]) for i in moving]
    sol = _stack([s.arrays(0.5, -0.25) for s in cases])
    *_, converged = klc.limit_centre_points(*sol.arrays())
    used = np.flatnonzero(converged & (np.abs(sol.alpha) + np.abs(sol.c1) <= klc.SERIES_LIMIT))
    assert used.size > 120  # the others (|alpha| or |c1| of 5 to 70 here) take the quadrature itself
    series = limit_centres(sol, engine)[used]
    quadrature = trajectory.limit_centres(sol.take(used), "numpy")
    scale = np.maximum(1.0, data["radius"][moving[used]])[:, None]
    np.testing.assert_allclose(series / scale, quadrature / scale, rtol=0, atol=1e-12)
    distance = np.hypot(series[:, 2] - series[:, 0], series[:, 3] - series[:, 1])
    np.testing.assert_allclose(distance, data["center_distance"][moving[used]], rtol=1e-12)


def _stack(records):
    from hydrosleigh.sleigh.records import SolutionArrays

    return SolutionArrays(*(np.concatenate([r.arrays()[k] for r in records]) for k in range(13)))


def test_engines_share_the_series():
    """NumPy and numba run the same kernel: where the series is used the centres agree to 1e-12 of the
    length scale (the two engines' quadratures, still used beyond the series, agree to 1e-9), including
    |tau0| large and Z = 1e-160."""
    inertias, omega0, v10, _ = _cases(200, 11)
    tiny = PlanarInertia(J=2.0, L1=0.6, L2=0.3, M=3.0, N=5.0, Z=1e-160).matrix
    near = PlanarInertia(J=2.0, L1=0.6, L2=0.3, M=3.0, N=5.0, Z=0.8).matrix
    inertias = np.concatenate([inertias, tiny[None], near[None]])
    omega0 = np.append(omega0, [0.3, 1.0])
    v10 = np.append(v10, [-1.0, -0.6 / 0.8 + 1e-12])  # 1e-12 off the line L1 omega + Z v1 = 0: |tau0| ~ 28
    fast = batch.asymptotics(inertias, omega0, v10, engine="numba")
    slow = batch.asymptotics(inertias, omega0, v10, engine="numpy")
    with np.errstate(invalid="ignore"):
        *_, series = klc.limit_drifts(-slow["time_shift"] * slow["A"], slow["sigma"] * slow["c1"], slow["alpha"], 0.0)
    series &= np.abs(slow["alpha"]) + np.abs(slow["c1"]) <= klc.SERIES_LIMIT
    assert series.sum() > 80 and series[-2:].all()
    for name in batch.INITIAL_FIELDS[5:]:
        scale = np.maximum(1.0, np.abs(slow["radius"]))
        np.testing.assert_allclose(fast[name][series] / scale[series], slow[name][series] / scale[series], rtol=0,
                                   atol=1e-12)
    assert np.isfinite(slow["limit_center_x"][-2]) and abs(slow["time_shift"][-1] * slow["A"][-1]) > 10


@pytest.mark.parametrize("L1, Z", [(0.15, 0.05), (0.1, 0.02)])
def test_large_parameters_fall_back_to_quadrature(L1, Z):
    """Where the terms would grow past LARGEST_TERM (|c1| = 6 here) or beyond SERIES_LIMIT (|alpha| + |c1|
    = 11.5) the centres come from the quadrature, unchanged."""
    sleigh = PlanarSleigh(PlanarInertia(J=1.0, L1=L1, L2=0.0, M=1.0, N=3.0, Z=Z))
    sol = sleigh.solution(0.3, -1.0)
    *_, converged = klc.limit_drifts(sol.tau0, sol.sigma * sol.c1, sol.alpha, 0.0)
    assert not converged
    record = sol.arrays(0.0, 0.0)
    np.testing.assert_array_equal(limit_centres(record), trajectory.limit_centres(record))


def test_limit_centres_against_the_eps_engine():
    """The future and past centres are where C rests in a numerical EPS integration (DOP853, rtol 1e-12)
    run 40 characteristic times past the transition (1e-8 of the length scale)."""
    rng = np.random.default_rng(5)
    sleigh = PlanarSleigh(PlanarInertia.from_matrix(random_spd(rng, 3, 6.0)))
    sol = sleigh.solution(0.7, -0.4, 0.2)
    t = np.unique([sol.time_shift - 40.0 / sol.A, 0.0, sol.time_shift + 40.0 / sol.A])
    run = sleigh.trajectory(0.7, -0.4, t, phi0=0.2, x0=1.0, y0=-2.0, method="numeric", rtol=1e-12, atol=1e-14)
    offset = -sleigh.inertia.L1 / sleigh.inertia.Z
    c = np.stack([run.x - offset * np.sin(run.phi), run.y + offset * np.cos(run.phi)], axis=1)
    centres = np.array(sleigh.asymptotics(0.7, -0.4, 0.2, 1.0, -2.0).limit_centers)
    assert np.allclose(centres, c[[0, -1]], atol=1e-8 * max(1.0, abs(offset)))


@pytest.mark.parametrize("c, alpha, phi0, tau0", [
    (0.87, -1.6, 0.3, 0.8), (0.0, 0.0, 0.0, 0.0), (3.0, 4.0, 0.2, -0.4), (-1.9, 2.9, 1.0, -1.2), (0.5, 1e-9, 0.1, 5.0),
    (2.0, 0.0, -0.7, 12.0)])  # the last: 1/Gamma(0), no drift at all
def test_whole_line_drift_against_the_beta_integral(c, alpha, phi0, tau0):
    """C(+inf) - C(-inf) in units of scale, phase included, against a closed form independent of the series: with
    theta = gd s, I(-inf, inf) = e^{i offset} 2^{i alpha} int_{-pi/2}^{pi/2} cos^{-i alpha} theta e^{i c theta} dtheta,
    and the cosine-power integral (Gradshteyn-Ryzhik 3.631.9) gives
    pi 4^{i alpha} Gamma(1 - i alpha) / (Gamma(1 + (c - i alpha)/2) Gamma(1 - (c + i alpha)/2)): 1e-14 of pi.
    Its modulus is Theorem 4.2."""
    from scipy.special import gamma, rgamma

    from hydrosleigh.kernels import sleigh as ks

    past, future, converged = klc.limit_drifts(tau0, c, alpha, phi0)
    assert converged
    offset = ks.heading_offset(tau0, c, alpha, phi0)
    closed = (np.pi * np.exp(1j * (offset + alpha * np.log(4.0))) * gamma(1.0 - 1j * alpha)
              * rgamma(1.0 + (c - 1j * alpha) / 2.0) * rgamma(1.0 - (c + 1j * alpha) / 2.0))
    assert abs((future - past) - closed) < 1e-14 * np.pi
    if alpha != 0.0:  # alpha = -D Z / E vanishes only with Z, where there are no limit circles
        np.testing.assert_allclose(abs(closed), ks.center_distance(1.0, 1.0, alpha, c), rtol=1e-13, atol=1e-15)
