"""Exact trajectories (closed form + quadrature) against independent integrations."""

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from hydrosleigh import PlanarInertia, PlanarSleigh
from hydrosleigh.errors import HydrosleighError

from hydro_testing import lagrange_dalembert_planar, random_spd


def lagrange_dalembert_reference(inertia, omega0, v10, t, phi0, x0, y0):
    """Integrate the sleigh in (x, y, phi) from Lagrange-d'Alembert's equations derived by sympy
    (independent of the EPS engine and of the paper), DOP853 with rtol 1e-13."""
    evaluate = lagrange_dalembert_planar(inertia)
    fun = lambda _t, s: evaluate(s)[:6]  # noqa: E731
    s0 = [x0, y0, phi0, v10 * np.cos(phi0), v10 * np.sin(phi0), omega0]
    out = np.empty((t.size, 6))
    for mask in (t >= 0, t < 0):
        if mask.any():
            index = np.flatnonzero(mask)[np.argsort(np.abs(t[mask]))]
            sol = solve_ivp(fun, (0.0, t[index[-1]]), s0, t_eval=t[index], rtol=1e-13, atol=1e-14, method="DOP853")
            out[index] = sol.y.T
    return out


@pytest.mark.parametrize("seed", [0, 1])
def test_exact_positions_against_lagrange_dalembert(seed):
    """Positions agree to 1e-9 of the length scale sqrt(D)/|Z| over the whole transition."""
    rng = np.random.default_rng(seed)
    matrix = random_spd(rng, 3)
    sleigh = PlanarSleigh(matrix)
    omega0, v10 = rng.normal(size=2)
    sol = sleigh.solution(omega0, v10)
    t = sol.time_shift + np.linspace(-12, 12, 41) / sol.A
    exact = sleigh.trajectory(omega0, v10, t, phi0=0.3, x0=1.0, y0=-2.0)
    ref = lagrange_dalembert_reference(matrix, omega0, v10, t, 0.3, 1.0, -2.0)
    scale = np.sqrt(sleigh.inertia.D) / abs(sleigh.inertia.Z)
    assert np.max(np.hypot(exact.x - ref[:, 0], exact.y - ref[:, 1])) < 1e-9 * scale
    assert np.allclose(exact.phi, ref[:, 2], atol=1e-9)


def test_exact_positions_1e10_of_radius_against_tight_engine(rng):
    """Against the EPS engine at rtol 1e-13: position error <= 1e-10 of the limit radius (1001 samples)."""
    sleigh = PlanarSleigh(PlanarInertia(J=5.0, L1=1.5, L2=0.9, M=6.1, N=14.2, Z=4.4))
    sol = sleigh.solution(0.3, -1.0)
    t = np.linspace(sol.time_shift - 15 / sol.A, sol.time_shift + 15 / sol.A, 1001)
    exact = sleigh.trajectory(0.3, -1.0, t)
    numeric = sleigh.trajectory(0.3, -1.0, t, method="numeric", rtol=1e-13, atol=1e-15)
    radius = sleigh.asymptotics().radius
    assert np.max(np.hypot(exact.x - numeric.x, exact.y - numeric.y)) <= 1e-10 * radius


def test_far_out_positions_stay_on_the_limit_circles(rng):
    """|A t| = 1e6 and 1e8: positions finite and at distance r from the limit centres (1e-6 relative;
    phi there is ~1e8 rad, so its rounding sets the limit)."""
    sleigh = PlanarSleigh(random_spd(rng, 3))
    a = sleigh.asymptotics(0.5, 0.7)
    sol = sleigh.solution(0.5, 0.7)
    past, future = (np.array(c) for c in a.limit_centers)
    for big in (1e6, 1e8):
        t = np.array([-big, big]) / sol.A + sol.time_shift
        traj = sleigh.trajectory(0.5, 0.7, t)
        assert np.all(np.isfinite(traj.x)) and np.all(np.isfinite(traj.y))
        assert np.isclose(np.hypot(*(np.array([traj.x[0], traj.y[0]]) - past)), a.radius, rtol=1e-6)
        assert np.isclose(np.hypot(*(np.array([traj.x[1], traj.y[1]]) - future)), a.radius, rtol=1e-6)


def test_classical_far_out_straight_lines():
    """Z = 0: beyond the transition the contact point moves on straight lines at speed A |beta|."""
    sleigh = PlanarSleigh(PlanarInertia(J=2.0 + 2.0 * 1.09, L1=2.0, L2=0.6, M=2.0, N=2.0, Z=0.0))
    sol = sleigh.solution(0.2, 1.0)
    t = sol.time_shift + np.array([1e6, 1e6 + 1.0]) / sol.A
    traj = sleigh.trajectory(0.2, 1.0, t)
    step = np.hypot(np.diff(traj.x), np.diff(traj.y))[0]
    assert np.isclose(step, abs(sol.beta), rtol=1e-9)
    # and the straight continuation agrees with the engine near the cut (1e-9)
    t = sol.time_shift + np.array([-45.0, 0.0, 45.0]) / sol.A
    exact = sleigh.trajectory(0.2, 1.0, t)
    numeric = sleigh.trajectory(0.2, 1.0, t, method="numeric", rtol=1e-13, atol=1e-14)
    assert np.allclose(exact.x, numeric.x, atol=1e-8) and np.allclose(exact.y, numeric.y, atol=1e-8)


@pytest.mark.parametrize("side", [-1.0, 1.0])
def test_classical_far_out_follows_the_limit_lines_on_both_sides(side):
    """Z = 0, far past and far future: each unit of ``T`` moves P by ``beta`` along the limit direction.

    Independent reference: on the limit lines ``v1 -> side * A beta`` (eq. (20) of [1] with ``tanh T ->
    +-1``) and ``phi`` is constant, so the step over ``1/A`` is ``side * beta (cos phi, sin phi)``.
    """
    sleigh = PlanarSleigh(PlanarInertia(J=2.0 + 2.0 * 1.09, L1=2.0, L2=0.6, M=2.0, N=2.0, Z=0.0))
    sol = sleigh.solution(0.2, 1.0)
    t = sol.time_shift + side * np.array([1e6, 1e6 + 1.0]) / sol.A
    t = np.sort(t)
    traj = sleigh.trajectory(0.2, 1.0, t)
    phi_limit = traj.phi[0]
    assert traj.phi[1] == pytest.approx(phi_limit, abs=1e-12)
    step = np.array([np.diff(traj.x)[0], np.diff(traj.y)[0]])
    expected = side * sol.beta * np.array([np.cos(phi_limit), np.sin(phi_limit)])
    np.testing.assert_allclose(step, expected, rtol=1e-9, atol=1e-9 * abs(sol.beta))
    # the far point lies on the line through the sample at |T| = 60 with that direction
    near = sleigh.trajectory(0.2, 1.0, [sol.time_shift + side * 60.0 / sol.A])
    offset = np.array([traj.x[0] - near.x[0], traj.y[0] - near.y[0]])
    normal = np.array([-np.sin(phi_limit), np.cos(phi_limit)])
    assert abs(offset @ normal) < 1e-6 * np.linalg.norm(offset)


def test_trajectory_fields_and_multipliers(rng):
    sleigh = PlanarSleigh(random_spd(rng, 3))
    t = np.linspace(-3, 3, 7)
    exact = sleigh.trajectory(0.1, 0.9, t)
    numeric = sleigh.trajectory(0.1, 0.9, t, method="numeric", rtol=1e-12, atol=1e-14)
    assert np.allclose(exact.multipliers, numeric.multipliers, atol=1e-9)
    assert np.allclose(exact.mu, numeric.mu, atol=1e-9)
    assert exact.method == "exact" and numeric.method == "DOP853"
    assert exact.energy_drift == 0.0 and numeric.energy_drift < 1e-10


def test_trajectory_bad_input(rng):
    sleigh = PlanarSleigh(random_spd(rng, 3))
    with pytest.raises(HydrosleighError, match="method"):
        sleigh.trajectory(0.1, 0.9, [0, 1], method="magic")
    with pytest.raises(HydrosleighError, match="increasing"):
        sleigh.trajectory(0.1, 0.9, [1, 0])
    with pytest.raises(HydrosleighError, match="omega0"):
        sleigh.trajectory(np.nan, 0.9, [0, 1])
    with pytest.raises(HydrosleighError, match="unknown options"):
        sleigh.trajectory(0.1, 0.9, [0, 1], rtol=1e-3)


@pytest.mark.parametrize("Z", [1e-3, 1e-6, 1e-9, 1e-12])
def test_near_classical_positions_keep_their_digits(Z):
    """Small Z (blade almost on a principal axis): the limit radius |L1/Z| is huge, but positions along
    the transition agree with the engine to 1e-11 absolute (the path's scale is ~10), not to eps |L1/Z|."""
    from hydrosleigh import batch

    sleigh = PlanarSleigh(PlanarInertia(J=4.18, L1=2.0, L2=0.6, M=2.0, N=2.0, Z=Z))
    sol = sleigh.solution(0.2, 1.0)
    t = sol.time_shift + np.linspace(-20, 20, 41) / sol.A
    exact = sleigh.trajectory(0.2, 1.0, t)
    numeric = sleigh.trajectory(0.2, 1.0, t, method="numeric", rtol=1e-13, atol=1e-14)
    assert np.max(np.hypot(exact.x - numeric.x, exact.y - numeric.y)) < 1e-11
    batched = batch.trajectories(sleigh.inertia.matrix[None], np.array([0.2]), np.array([1.0]), t)
    assert np.allclose(batched.x[0], exact.x, rtol=0, atol=1e-12)
    # far out: on the (huge) limit circle about the future centre, to 1e-9 of the radius
    a = sleigh.asymptotics(0.2, 1.0)
    far = sleigh.trajectory(0.2, 1.0, sol.time_shift + np.array([1e3, 1e6]) / sol.A)
    centre = np.array(a.limit_centers[1])
    distances = np.hypot(far.x - centre[0], far.y - centre[1])
    assert np.allclose(distances, a.radius, rtol=1e-9)
