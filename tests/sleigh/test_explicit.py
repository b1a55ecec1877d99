"""The explicit solution (eqs. sol, pars, phi's) against numerical integration of the EPS equations."""

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from hydrosleigh import PlanarInertia, PlanarSleigh
from hydrosleigh.errors import InertiaError

from hydro_testing import random_spd


def random_sleigh(rng):
    return PlanarSleigh(PlanarInertia.from_matrix(random_spd(rng, 3)))


def reduced_reference(sleigh, omega0, v10, t):
    """Tight DOP853 integration of omega, v1, phi from t = 0, forwards and backwards."""

    def rhs(_t, y):
        d_omega, d_v1 = sleigh.reduced_rhs(y[0], y[1])
        return [d_omega, d_v1, y[0]]

    out = np.empty((t.size, 3))
    for mask in (t >= 0, t < 0):
        if not mask.any():
            continue
        index = np.flatnonzero(mask)[np.argsort(np.abs(t[mask]))]
        sol = solve_ivp(rhs, (0.0, t[index[-1]]), [omega0, v10, 0.0], t_eval=t[index], rtol=1e-13,
                        atol=1e-14, method="DOP853")
        out[index] = sol.y.T
    return out


@pytest.mark.parametrize("seed", range(6))
def test_explicit_solution_matches_integration(seed):
    """omega, v1, phi: explicit vs DOP853 (rtol 1e-13), agreement 1e-9 over the whole transition."""
    rng = np.random.default_rng(seed)
    sleigh = random_sleigh(rng)
    omega0, v10 = rng.normal(size=2)
    sol = sleigh.solution(omega0, v10)
    t = sol.time_shift + np.linspace(-15, 15, 61) / sol.A
    ref = reduced_reference(sleigh, omega0, v10, t)
    assert np.allclose(sol.omega(t), ref[:, 0], atol=1e-9)
    assert np.allclose(sol.v1(t), ref[:, 1], atol=1e-9)
    assert np.allclose(sol.phi(t), ref[:, 2], atol=1e-8)


def test_both_branches_occur_and_match(rng):
    sleigh = random_sleigh(rng)
    I = sleigh.inertia
    seen = set()
    for sign in (+1, -1):
        # a point off the line on either side: L1 w + Z v1 has the sign of sigma
        omega0, v10 = 0.3, sign * (1.0 + abs(I.L1 * 0.3 / I.Z)) * np.sign(I.Z)
        sol = sleigh.solution(omega0, v10)
        seen.add(sol.sigma)
        assert np.sign(I.L1 * omega0 + I.Z * v10) == sol.sigma
        t = np.linspace(-3, 3, 13)
        ref = reduced_reference(sleigh, omega0, v10, t)
        assert np.allclose(sol.omega(t), ref[:, 0], atol=1e-9)
    assert seen == {1, -1}


def test_initial_state_reproduced_and_energy(rng):
    """At t = 0 the solution returns (omega0, v10) to 1e-13; H = D^2 A^2 / (2E) (section 4) to 1e-13."""
    for _ in range(20):
        sleigh = random_sleigh(rng)
        omega0, v10 = rng.normal(size=2) * 3
        sol = sleigh.solution(omega0, v10)
        assert np.isclose(sol.omega(0.0), omega0, rtol=1e-12, atol=1e-13)
        assert np.isclose(sol.v1(0.0), v10, rtol=1e-12, atol=1e-13)
        I = sleigh.inertia
        assert np.isclose(sol.energy, I.D**2 * sol.A**2 / (2 * I.E), rtol=1e-13)
        assert np.isclose(sol.energy, sleigh.energy(omega0, v10), rtol=1e-14)


def test_far_times_finite_and_on_asymptotes(rng):
    """|A t| = 1e6 (and 1e8): finite, omega -> A alpha, v1 -> A beta (tolerance 1e-12 relative)."""
    sleigh = random_sleigh(rng)
    sol = sleigh.solution(0.4, -0.9)
    for big in (1e6, 1e8):
        t = np.array([-big, big]) / sol.A
        omega, v1, phi = sol.omega(t), sol.v1(t), sol.phi(t)
        assert np.all(np.isfinite(omega)) and np.all(np.isfinite(v1)) and np.all(np.isfinite(phi))
        assert np.allclose(omega, [-sol.A * sol.alpha, sol.A * sol.alpha], rtol=1e-12)
        assert np.allclose(v1, [-sol.A * sol.beta, sol.A * sol.beta], rtol=1e-12)
        # phi grows like |A alpha t|: d phi / dt on the asymptote
        slope = (sol.phi(t[1] + 1.0) - sol.phi(t[1] - 1.0)) / 2.0
        assert np.isclose(slope, sol.A * sol.alpha, rtol=1e-6)


def test_equilibrium_line_data_give_uniform_motion(rng):
    sleigh = random_sleigh(rng)
    omega0, v10 = sleigh.equilibrium_line(0.7)
    sol = sleigh.solution(omega0, v10)
    assert sol.regime == "equilibrium"
    t = np.linspace(-50, 50, 11)
    assert np.allclose(sol.omega(t), omega0) and np.allclose(sol.v1(t), v10)
    assert np.allclose(sol.phi(t), omega0 * t)


def test_zero_energy_is_rest(rng):
    sol = random_sleigh(rng).solution(0.0, 0.0)
    assert sol.regime == "rest" and sol.A == 0.0
    assert np.all(sol.omega(np.linspace(-1, 1, 3)) == 0.0)


def test_l1_z_zero_all_equilibria():
    sleigh = PlanarSleigh(PlanarInertia(J=3.0, L1=0.0, L2=0.4, M=2.0, N=2.5, Z=0.0))
    sol = sleigh.solution(0.5, 1.0)
    assert sol.regime == "all-equilibria"
    assert np.allclose(sleigh.reduced_rhs(0.5, 1.0), 0.0)
    traj = sleigh.trajectory(0.5, 1.0, np.linspace(0, 4 * np.pi, 9))
    # uniform circle of radius v1/omega = 2 about (0, 2)
    assert np.allclose(np.hypot(traj.x, traj.y - 2.0), 2.0, atol=1e-13)


def test_planar_inertia_validation():
    with pytest.raises(InertiaError, match="positive definite"):
        PlanarInertia(J=1.0, L1=2.0, L2=0.0, M=1.0, N=1.0, Z=0.0)
    with pytest.raises(InertiaError, match="J must be positive"):
        PlanarInertia(J=-1.0, L1=0.0, L2=0.0, M=1.0, N=1.0, Z=0.0)
    with pytest.raises(ValueError, match="finite"):
        PlanarInertia(J=np.nan, L1=0.0, L2=0.0, M=1.0, N=1.0, Z=0.0)
    with pytest.raises(ValueError, match="real number"):
        PlanarInertia(J="1", L1=0.0, L2=0.0, M=1.0, N=1.0, Z=0.0)
    m = np.array([[5.0, -0.9, 1.5], [-0.9, 6.1, 4.4], [1.5, 4.4, 14.2]])
    inertia = PlanarInertia.from_matrix(m)
    assert (inertia.J, inertia.L1, inertia.L2, inertia.M, inertia.N, inertia.Z) == (5.0, 1.5, 0.9, 6.1, 14.2, 4.4)
    assert np.array_equal(inertia.matrix, m)
    assert np.isclose(inertia.D, np.linalg.det(m) * np.linalg.inv(m)[2, 2])
    x = np.array([inertia.Z, -inertia.L1, 0.0])
    assert np.isclose(inertia.E, x @ m @ x)


def test_inverse_formula_of_the_paper(rng):
    """The paper's explicit I^-1 (section 3) equals numpy's inverse (1e-12)."""
    inertia = PlanarInertia.from_matrix(random_spd(rng, 3))
    J, L1, L2, M, N, Z = inertia.J, inertia.L1, inertia.L2, inertia.M, inertia.N, inertia.Z
    paper = np.array([[M * N - Z**2, Z * L1 + N * L2, -Z * L2 - M * L1],
                      [Z * L1 + N * L2, J * N - L1**2, -L1 * L2 - J * Z],
                      [-Z * L2 - M * L1, -L1 * L2 - J * Z, J * M - L2**2]]) / np.linalg.det(inertia.matrix)
    assert np.allclose(paper, np.linalg.inv(inertia.matrix), rtol=1e-12, atol=1e-14)


from hypothesis import assume, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402


@settings(max_examples=100, deadline=None)
@given(st.integers(0, 2**32 - 1), st.floats(-5, 5), st.floats(-5, 5), st.floats(-1e3, 1e3))
def test_energy_is_conserved_and_field_satisfied(seed, omega0, v10, t):
    """Along the explicit solution H stays at its initial value (1e-12 relative) and the closed form
    satisfies the reduced equations (central difference of the closed form vs the field, to 1e-5 A^2)."""
    # nonzero subnormal velocities are refused (test_scale_and_limits.py's test of them)
    assume(all(x == 0.0 or abs(x) >= np.finfo(float).tiny for x in (omega0, v10)))
    rng = np.random.default_rng(seed)
    sleigh = random_sleigh(rng)
    sol = sleigh.solution(omega0, v10)
    omega, v1 = sol.omega(t), sol.v1(t)
    assert np.isfinite(omega) and np.isfinite(v1) and np.isfinite(sol.phi(t))
    assert np.isclose(sleigh.energy(omega, v1), sol.energy, rtol=1e-12, atol=1e-300)
    h = 1e-4 / sol.A if sol.A > 0 else 1.0  # a fixed fraction of the time scale 1/A: rounding stays small
    d_omega = (sol.omega(t + h) - sol.omega(t - h)) / (2 * h)
    d_v1 = (sol.v1(t + h) - sol.v1(t - h)) / (2 * h)
    field = sleigh.reduced_rhs(omega, v1)
    scale = max(sol.A, 1e-12) ** 2 * 10 + 1e-300
    assert abs(d_omega - field[0]) <= 1e-6 * scale and abs(d_v1 - field[1]) <= 1e-6 * scale


@pytest.mark.parametrize("omega0,v10", [(0.3, -1.0), (-1.0, 3.0), (2.0, 0.5)])
def test_time_shift_is_the_turning_point_of_the_integrated_motion(omega0, v10):
    """The transition's centre, independently of the closed form: along the integrated motion the
    distance to the line of equilibria, |L1 omega + Z v1| = A |L1 c1 + Z c2| sech T (eq. (20) of [1]),
    is largest at T = 0. Its maximum is located on a fine numerical grid (DOP853, rtol 1e-12) and refined
    by a parabola; it must be the time shift to 1e-6 of the time scale 1/A."""
    from hydrosleigh import EPSSystem

    inertia = PlanarInertia(J=5.0, L1=1.5, L2=0.9, M=6.1, N=14.2, Z=4.4)
    sol = PlanarSleigh(inertia).solution(omega0, v10)
    scale = 1.0 / sol.A
    t = np.linspace(sol.time_shift - 3 * scale, sol.time_shift + 3 * scale, 2001)
    t = np.unique(np.append(t, 0.0))
    run = EPSSystem.planar_sleigh(inertia.matrix).simulate([omega0, v10, 0.0], t, rtol=1e-12, atol=1e-14)
    distance = np.abs(inertia.L1 * run.omega + inertia.Z * run.v1)
    k = int(np.argmax(distance))
    y0, y1, y2 = distance[k - 1:k + 2]
    h = t[k + 1] - t[k]
    peak = t[k] + 0.5 * h * (y0 - y2) / (y0 - 2 * y1 + y2)
    assert peak == pytest.approx(sol.time_shift, abs=1e-6 * scale)
    assert np.tanh(sol.A * sol.time_shift + sol.tau0) == pytest.approx(0.0, abs=1e-14)
