"""The NumPy engine's uniform-grid quadrature counts its panels from the sample at tau's panel, not from the
first sample (``quadrature.running_integral_grid``).

Counted from the first sample, ``T0 = A t_0 + tau0`` at ``|T0| ~ 20`` put the panels near the transition up to
1e-14 away from the samples, and the drift of C with them, times ``sqrt(D)/Z``. On a tensor with
``|alpha| + |c1| ~ 190`` that was 1.6e-12 of the length against mpmath, and the position at ``t = 0``, which is
the initial position, was 5.3e-13 off. These tests fail on that code.
"""

from __future__ import annotations

import numpy as np
import pytest

from hydrosleigh import PlanarSleigh, batch

from hydro_testing import length_scale, random_spd

TENSOR = random_spd(np.random.default_rng(166490792), 3)  # |alpha| + |c1| ~ 190, sqrt(D)/Z ~ -138
OMEGA0, V10 = 3.0, 0.0


def test_initial_position_is_kept_on_a_wide_grid():
    sleigh = PlanarSleigh(TENSOR)
    length = length_scale(sleigh.inertia)
    for m in (201, 2001):
        t = np.linspace(-1000.0, 1000.0, m)
        for engine in ("numpy", "numba"):
            if engine == "numba":
                pytest.importorskip("numba", reason="numba (the [fast] extra) is not installed")
            run = sleigh.trajectory(OMEGA0, V10, t, x0=1.0, y0=-2.0, engine=engine)
            at_zero = run.position[m // 2]
            assert np.all(np.abs(at_zero - [1.0, -2.0]) <= 2e-14 * length), (m, engine, at_zero)


def test_batch_keeps_the_initial_positions():
    inertias = np.stack([TENSOR, TENSOR])
    t = np.linspace(-1000.0, 1000.0, 201)
    run = batch.trajectories(inertias, [OMEGA0, -1.0], [V10, 0.5], t, x0=[1.0, 0.0], y0=[-2.0, 3.0],
                             engine="numpy")
    length = length_scale(PlanarSleigh(TENSOR).inertia)
    assert np.all(np.abs(run.x[:, 100] - [1.0, 0.0]) <= 2e-14 * length)
    assert np.all(np.abs(run.y[:, 100] - [-2.0, 3.0]) <= 2e-14 * length)


def test_positions_against_mpmath_on_an_extreme_tensor():
    """mpmath at 25 digits (the closed forms written out there, Gauss-Legendre on 200 sub-intervals per unit
    of T: nothing of the code under test) at two samples of the transition: 2e-13 of the length (1.6e-12
    before)."""
    mp = pytest.importorskip("mpmath")
    sleigh = PlanarSleigh(TENSOR)
    sol = sleigh.solution(OMEGA0, V10)
    I = sleigh.inertia
    mp.mp.dps = 25
    J, L1, L2, M, Z = (mp.mpf(float(v)) for v in (I.J, I.L1, I.L2, I.M, I.Z))
    D = J * M - L2**2
    E = M * L1**2 + J * Z**2 + 2 * L2 * L1 * Z
    alpha, beta = -D * Z / E, D * L1 / E
    c1, c2 = mp.sqrt(D) * (Z * L2 + M * L1) / E, mp.sqrt(D) * (L1 * L2 + Z * J) / E
    omega0, v10 = mp.mpf(OMEGA0), mp.mpf(V10)
    H = (J * omega0**2 + M * v10**2 - 2 * L2 * omega0 * v10) / 2
    A = mp.sqrt(2 * H * E) / D
    signed_sech = (L1 * omega0 + Z * v10) / (A * mp.sqrt(D))
    tanh0 = ((Z * L2 + M * L1) * v10 - (L1 * L2 + Z * J) * omega0) / (A * D)
    sigma, tau0 = mp.sign(signed_sech), mp.asinh(tanh0 / abs(signed_sech))
    assert abs(float(A) - sol.A) <= 1e-14 * sol.A and abs(float(tau0) - sol.tau0) <= 1e-14

    def phase(T):
        return sigma * c1 * (2 * mp.atan(mp.e**T) - mp.pi / 2) + alpha * mp.log(mp.cosh(T))

    def velocity(s):
        T = A * s + tau0
        v1 = A * (beta * mp.tanh(T) + sigma * c2 * mp.sech(T))
        return v1, phase(T) - phase(tau0)

    t = np.linspace(-1000.0, 1000.0, 201)
    run = sleigh.trajectory(OMEGA0, V10, t, engine="numpy")
    length = length_scale(I)
    for k in (95, 97):
        points = mp.linspace(0, mp.mpf(float(t[k])), int(abs(t[k]) * float(A) * 200) + 2)
        x = mp.quad(lambda s: velocity(s)[0] * mp.cos(velocity(s)[1]), points, method="gauss-legendre")
        y = mp.quad(lambda s: velocity(s)[0] * mp.sin(velocity(s)[1]), points, method="gauss-legendre")
        error = max(abs(run.position[k, 0] - float(x)), abs(run.position[k, 1] - float(y)))
        assert error <= 2e-13 * length, (k, error / length)
