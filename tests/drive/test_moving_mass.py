"""The sleigh driven by an internal moving mass: an independent Lagrange-d'Alembert derivation, the free sleigh,
the energy balance from Newton's law of the mass, and the acceleration mechanism of Bizyaev-Borisov-Kuznetsov."""

import numpy as np
import pytest
import sympy as sp

import hydrosleigh as hs
from hydrosleigh.errors import HydrosleighError
from hydrosleigh.models.cycles import find_limit_cycle
from hydrosleigh.models.moving_mass import MovingMassSleigh

from hydro_testing import reduced_jacobian_by_differences

HYDRO = hs.PlanarInertia(J=5.0, L1=1.5, L2=0.9, M=6.1, N=14.2, Z=4.4)
PATH = ("0.3 + 0.2*sin(2*t)", "0.4*cos(3*t) - 0.1")


def _lagrange_dalembert():
    """(omega', v1') by Lagrange-d'Alembert in the configuration (x, y, phi) of the blade point, independently of
    the EPS form: the body and fluid energy 1/2 xi^T I xi (I with the added inertia, xi the body velocities written
    through x', y', phi'), the point mass m at (x, y) + R(phi) (X(t), Y(t)) in space, the losses -C xi as
    generalised forces, and the blade constraint -sin(phi) x' + cos(phi) y' = 0 with its multiplier."""
    t = sp.symbols("t")
    m = sp.symbols("m")
    I = sp.Matrix(3, 3, sp.symbols("I0:9"))
    C = sp.Matrix(3, 3, sp.symbols("C0:9"))
    x, y, phi, X, Y = (sp.Function(n)(t) for n in ("x", "y", "phi", "X", "Y"))
    c, s = sp.cos(phi), sp.sin(phi)
    xi = sp.Matrix([phi.diff(t), x.diff(t) * c + y.diff(t) * s, -x.diff(t) * s + y.diff(t) * c])
    px, py = x + c * X - s * Y, y + s * X + c * Y
    T = (xi.T * I * xi)[0] / 2 + m * (px.diff(t) ** 2 + py.diff(t) ** 2) / 2
    f = -C * xi  # body-frame torque and force
    Q = [f[1] * c - f[2] * s, f[1] * s + f[2] * c, f[0]]
    A = [-s, c, 0]
    lam = sp.symbols("lam")
    acc = sp.symbols("xdd ydd phdd")
    q = [x, y, phi]
    eqs = [sp.diff(T.diff(qi.diff(t)), t) - T.diff(qi) - Qi - lam * Ai for qi, Qi, Ai in zip(q, Q, A, strict=True)]
    eqs.append(sp.diff(-s * x.diff(t) + c * y.diff(t), t))
    w, u = sp.symbols("omega v1")
    kin = sp.symbols("X0 Y0 X1 Y1 X2 Y2")
    subs = {qi.diff(t, 2): ai for qi, ai in zip(q, acc, strict=True)}
    subs.update({X.diff(t, 2): kin[4], Y.diff(t, 2): kin[5]})
    eqs = [e.subs(subs) for e in eqs]
    eqs = [e.subs({X.diff(t): kin[2], Y.diff(t): kin[3]}) for e in eqs]
    eqs = [e.subs({x.diff(t): u * c, y.diff(t): u * s, phi.diff(t): w, X: kin[0], Y: kin[1]}) for e in eqs]
    matrix, rhs = sp.linear_eq_to_matrix(eqs, [*acc, lam])
    args = (m, *I, *C, *kin, w, u, phi)
    matrix, rhs = sp.lambdify(args, matrix), sp.lambdify(args, rhs)

    def solve(m, inertia, damping, kinematics, omega, v1, heading):
        values = (m, *inertia.ravel(), *damping.ravel(), *kinematics, omega, v1, heading)
        lhs, right = np.array(matrix(*values), float), np.array(rhs(*values), float).ravel()
        x_dd, y_dd, phi_dd, lam = np.linalg.solve(lhs, right)
        return phi_dd, x_dd * np.cos(heading) + y_dd * np.sin(heading), lam  # (omega', v1') and the reaction

    return solve


def test_reduced_equations_against_an_independent_lagrange_dalembert_derivation(rng):
    solve = _lagrange_dalembert()
    damping = np.array([[0.3, 0.05, 0.1], [0.05, 0.4, 0.0], [0.1, 0.0, 0.2]])
    for inertia in (HYDRO, hs.PlanarInertia(J=0.8, L1=0.6, L2=0.0, M=1.0, N=1.0, Z=0.0)):  # with fluid, classical
        sleigh = MovingMassSleigh(inertia, 0.7, PATH, damping=damping)
        for _ in range(4):
            t, omega, v1, heading = rng.normal(size=4)
            X, Y = sleigh.input(t)
            kinematics = (X, Y, *(law.derivative(t) for law in sleigh.path),
                          *(law.second_derivative(t) for law in sleigh.path))
            *want, reaction = solve(0.7, inertia.matrix, damping, kinematics, omega, v1, heading)
            np.testing.assert_allclose(sleigh.reduced_rhs(t, omega, v1), want, rtol=1e-12, atol=1e-13)
            # the constraint force lambda (-sin phi, cos phi) in space is lambda E2 in the body: the same multiplier
            np.testing.assert_allclose(sleigh.blade_reaction(t, omega, v1), reaction, rtol=1e-11, atol=1e-12)


@pytest.mark.parametrize("position", [(0.3, -0.2), (0.0, 0.0)])
def test_a_mass_at_rest_gives_the_free_sleigh(position):
    sleigh = MovingMassSleigh(HYDRO, 0.7, position)
    t = np.linspace(0.0, 15.0, 61)
    omega, v1 = sleigh.reduced_solution(0.4, -0.8, t)
    loaded = sleigh.loaded_inertia(0.0)  # the tensor with the mass added at its place
    np.testing.assert_allclose(loaded.matrix, HYDRO.matrix + 0.7 * np.array(
        [[position[0] ** 2 + position[1] ** 2, -position[1], position[0]], [-position[1], 1, 0],
         [position[0], 0, 1]]), rtol=1e-15)
    exact = hs.PlanarSleigh(loaded).trajectory(0.4, -0.8, t)  # the explicit solution, eq. (20) of the paper
    np.testing.assert_allclose(omega, exact.omega, atol=1e-9)
    np.testing.assert_allclose(v1, exact.v1, atol=1e-9)


def test_energy_balance_with_the_work_of_the_actuator():
    """H(t) - H(0) equals the work of the actuator's force on the mass (Newton's law of the mass alone, F = m a)
    plus the work of the losses."""
    sleigh = MovingMassSleigh(HYDRO, 0.7, PATH, damping=[0.2, 0.3])
    run = sleigh.trajectory(0.2, 0.5, np.linspace(0.0, 12.0, 121))
    assert run.max_energy_balance_error < 1e-9
    assert np.max(np.abs(run.work)) > 0.1 and run.dissipated[-1] > 0.1  # both terms matter
    # the blade's reaction: the third momentum row closes with the multiplier, and the path is the prescribed one
    np.testing.assert_allclose(run.mass_position, sleigh.input(run.trajectory.t), rtol=1e-15)
    assert np.all(np.isfinite(run.trajectory.multipliers))


def test_reduced_jacobian_against_finite_differences(rng):
    sleigh = MovingMassSleigh(HYDRO, 0.7, PATH, damping=[[0.3, 0.05], [0.05, 0.4]])
    for _ in range(4):
        t, omega, v1 = rng.normal(size=3)
        numeric = reduced_jacobian_by_differences(sleigh, t, omega, v1)
        np.testing.assert_allclose(sleigh.reduced_jacobian(t, omega, v1), numeric, atol=1e-7)


CLASSICAL = hs.PlanarInertia(J=0.55, L1=0.5, L2=0.0, M=1.0, N=1.0, Z=0.0)  # platform: m = 1, a = 0.5, I_c = 0.3


def test_weak_friction_settles_the_speed_gained_from_the_oscillating_mass():
    """Bizyaev-Borisov-Kuznetsov's first mechanism, qualitatively (their text was not readable here): a small mass
    oscillating across the blade behind it drives the sleigh one way on average; friction stops the acceleration at
    a level, higher for weaker friction. The level is that of the limit cycle found by shooting."""
    period = 2.0 * np.pi / 3.0
    speeds = []
    for c in (0.05, 0.1):
        sleigh = MovingMassSleigh(CLASSICAL, 0.2, ("-0.3", "0.2*sin(3*t)"), period=period, damping=[c, c])
        cycle = find_limit_cycle(sleigh)
        assert cycle.stable and abs(cycle.mean_turning_rate) < 1e-9
        assert abs(cycle.balance["power"]) < 1e-12  # the actuator's mean power equals the mean losses
        speeds.append(cycle.mean_speed)
    # a long integration from rest settles on the same motion (sampled once a period)
    t = period * np.arange(121)
    omega, v1 = sleigh.reduced_solution(0.0, 0.0, t, rtol=1e-10, atol=1e-12)
    np.testing.assert_allclose([omega[-1], v1[-1]], cycle.state, atol=1e-5 * abs(cycle.mean_speed))
    assert abs(v1[1]) < 0.5 * abs(cycle.mean_speed)  # it started slow and accelerated
    assert speeds[0] > speeds[1] > 0.0


def test_an_offset_of_the_oscillating_mass_steers_the_sleigh():
    """Steering by the moving mass (the subject of Osborne and Zenkov; their text was not read here): moving the
    line of oscillation sideways by Y0 turns the sleigh, at a mean rate odd and linear in Y0 for small Y0, with the
    speed nearly unchanged, so the drift circle's radius grows like 1 / Y0."""
    cycles = {}
    for offset in (-0.02, 0.02, 0.04):
        sleigh = MovingMassSleigh(CLASSICAL, 0.2, ("-0.3", f"{offset} + 0.2*sin(3*t)"), period=2 * np.pi / 3,
                                  damping=[0.1, 0.1])
        cycles[offset] = find_limit_cycle(sleigh)
        assert cycles[offset].stable
    rate = {k: c.mean_turning_rate for k, c in cycles.items()}
    np.testing.assert_allclose(rate[-0.02], -rate[0.02], rtol=1e-6)
    np.testing.assert_allclose(rate[0.04] / rate[0.02], 2.0, rtol=1e-2)
    assert rate[0.02] < 0.0  # the mass to the left (Y0 > 0) turns the sleigh clockwise
    np.testing.assert_allclose(cycles[0.04].mean_speed, cycles[0.02].mean_speed, rtol=1e-3)
    np.testing.assert_allclose(cycles[0.02].drift_radius / cycles[0.04].drift_radius, 2.0, rtol=1e-2)


def test_bad_moving_mass_sleighs_are_refused():
    with pytest.raises(HydrosleighError, match="mass must be positive"):
        MovingMassSleigh(HYDRO, 0.0, PATH)
    with pytest.raises(HydrosleighError, match="mass_path must be a pair"):
        MovingMassSleigh(HYDRO, 1.0, ("0.1",))
    with pytest.raises(HydrosleighError, match=r"mass_path\[1\]"):
        MovingMassSleigh(HYDRO, 1.0, ("0.1", "__import__('os')"))
    with pytest.raises(HydrosleighError, match="derivatives"):
        MovingMassSleigh(HYDRO, 1.0, ("0.1", lambda t: t))
    with pytest.raises(HydrosleighError, match="damping"):
        MovingMassSleigh(HYDRO, 1.0, PATH, damping=[-0.1, 0.2])


def test_orbit_means_loss_power_is_the_runs_loss_power():
    """One meaning of ``loss_power``: the period mean from ``orbit_means`` is the mean of a run's ``loss_power``
    (the power the losses take, positive) over the same period, by an independent Simpson quadrature (1e-8)."""
    from scipy.integrate import simpson

    period = 2.0 * np.pi / 3.0
    sleigh = MovingMassSleigh(CLASSICAL, 0.2, ("-0.3", "0.2*sin(3*t)"), period=period, damping=[0.1, 0.1])
    t = np.linspace(0.0, period, 2001)
    run = sleigh.trajectory(0.1, 0.4, t, rtol=1e-12, atol=1e-14)
    means = sleigh.orbit_means(0.1, 0.4, period)
    assert np.all(run.loss_power >= 0.0)
    np.testing.assert_allclose(means["loss_power"], simpson(run.loss_power, x=t) / period, rtol=1e-8)
    np.testing.assert_allclose(means["input_power"], simpson(run.input_power, x=t) / period, rtol=1e-8, atol=1e-12)
