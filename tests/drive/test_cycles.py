"""Limit cycles: shooting against a settling integration, Floquet multipliers against finite differences,
the balance laws on converged orbits, the path, continuation and harmonic balance."""

import numpy as np
import pytest

import hydrosleigh as hs
from hydrosleigh.errors import HydrosleighError
from hydrosleigh.models.cycles import continue_cycles, find_limit_cycle, harmonic_balance, period_map
from hydrosleigh.models.driven import DrivenSleigh
from hydrosleigh.models.harmonic import first_harmonic_speed
from hydrosleigh.models.laws import TimeLaw

M_, A_, IC, JR = 1.0, 0.5, 0.3, 0.1
CLASSICAL = hs.PlanarInertia(J=IC + M_ * A_**2 + JR, L1=M_ * A_, L2=0.0, M=M_, N=M_, Z=0.0)
HYDRO = hs.PlanarInertia(J=5.0, L1=1.5, L2=0.9, M=6.1, N=14.2, Z=4.4)


def _classical(amplitude=1.0, frequency=2.0):
    return DrivenSleigh(CLASSICAL, rotor_inertia=JR, torque=TimeLaw.sine(amplitude, frequency), damping=[0.2, 0.5])


def _hydro():  # a biased torque: the sleigh turns on average
    return DrivenSleigh(HYDRO, rotor_inertia=1.0, torque=TimeLaw.sine(3.0, 1.5, offset=0.2), damping=[0.5, 1.0])


@pytest.fixture(scope="module")
def cycles():
    return {"classical": find_limit_cycle(_classical()), "hydro": find_limit_cycle(_hydro())}


def test_shooting_orbit_is_where_a_long_integration_settles(cycles):
    for name, sleigh, periods in (("classical", _classical(), 25), ("hydro", _hydro(), 45)):
        cycle = cycles[name]
        # contraction per period is max |multiplier| (0.2 and 0.59): after `periods` periods < 1e-10
        times = cycle.period * np.arange(periods - 1, periods + 1)
        omega, v1 = sleigh.reduced_solution(0.0, 0.0, times)
        np.testing.assert_allclose([omega[-1], v1[-1]], cycle.state, atol=1e-8)
        np.testing.assert_allclose([omega[0], v1[0]], cycle.state, atol=1e-8)
        assert cycle.residual < 1e-11 and cycle.stable


def test_floquet_multipliers_against_a_finite_difference_monodromy(cycles):
    for name, sleigh in (("classical", _classical()), ("hydro", _hydro())):
        cycle, h = cycles[name], 1e-5
        columns = []
        for j in range(2):
            step = np.zeros(2)
            step[j] = h
            up, _ = period_map(sleigh, np.array(cycle.state) + step, cycle.period)
            down, _ = period_map(sleigh, np.array(cycle.state) - step, cycle.period)
            columns.append((up - down) / (2 * h))
        numeric = np.column_stack(columns)
        # central differences: O(h^2) ~ 1e-10, and rtol 1e-12 / h ~ 1e-7 at worst (measured: 1e-10)
        np.testing.assert_allclose(cycle.monodromy, numeric, atol=1e-8)
        fd_multipliers = np.sort(np.abs(np.linalg.eigvals(numeric)))
        np.testing.assert_allclose(np.sort(np.abs(cycle.floquet_multipliers)), fd_multipliers, atol=1e-8)


def _sample_means(cycle, sleigh):
    """Averages from the path samples by the periodic trapezoid rule (independent of the quadrature)."""
    p = cycle.path
    t, omega, v1 = p["t"][:-1], p["omega"][:-1], p["v1"][:-1]
    u = sleigh.input(t)
    return {"v1": v1.mean(), "omega": omega.mean(), "omega2": (omega**2).mean(), "omega_v1": (omega * v1).mean(),
            "v1_2": (v1**2).mean(), "u": u.mean(), "u_omega": (u * omega).mean()}


def test_balance_laws_hold_on_converged_orbits(cycles):
    for name, sleigh, (c_w, c_1) in (("classical", _classical(), (0.2, 0.5)), ("hydro", _hydro(), (0.5, 1.0))):
        cycle = cycles[name]
        assert max(abs(r) for r in cycle.balance.values()) < 1e-8
        I = sleigh.inertia
        for means in (cycle.means, _sample_means(cycle, sleigh)):  # quadrature and samples (401 per period)
            # <v1> = (L1 <omega^2> + Z <omega v1>) / c_1
            assert abs(c_1 * means["v1"] - (I.L1 * means["omega2"] + I.Z * means["omega_v1"])) < 1e-8
            # angular momentum: L1 <omega v1> + Z <v1^2> + c_w <omega> + <u> = 0
            assert abs(I.L1 * means["omega_v1"] + I.Z * means["v1_2"] + c_w * means["omega"] + means["u"]) < 1e-8
            # power: the rotor feeds the losses, -<u omega> = c_w <omega^2> + c_1 <v1^2>
            assert abs(-means["u_omega"] - (c_w * means["omega2"] + c_1 * means["v1_2"])) < 1e-8
        assert cycle.mean_speed > 0.1


def test_the_path_straight_or_around_the_drift_circle(cycles):
    straight, turning = cycles["classical"], cycles["hydro"]
    # the symmetric torque gives omega(t + T/2) = -omega(t): no net turning
    assert abs(straight.mean_turning_rate) < 1e-10 and straight.drift_center is None
    assert np.hypot(*straight.net_velocity) > 0.1
    # turning: three periods of the generic engine from the cycle's state end on the drift circle
    sleigh, n = _hydro(), 3
    run = sleigh.trajectory(*turning.state, np.linspace(0.0, n * turning.period, 3), rtol=1e-12, atol=1e-13)
    end = run.trajectory.position[-1]
    assert abs(np.hypot(*(end - turning.drift_center)) - turning.drift_radius) < 1e-8
    assert abs(run.trajectory.phi[-1] - n * turning.rotation) < 1e-8
    assert abs(turning.rotation - turning.period * turning.mean_turning_rate) < 1e-10


def test_harmonic_balance_converges_to_the_shooting_mean_speed(cycles):
    for name, sleigh in (("classical", _classical()), ("hydro", _hydro())):
        exact = cycles[name].mean_speed
        errors, guess = [], None
        for harmonics in (1, 2, 4, 8):
            guess = harmonic_balance(sleigh, harmonics, guess=guess)
            errors.append(abs(guess.mean_speed - exact))
        assert errors[0] > errors[1] > errors[2] and errors[-1] < 1e-10, errors
        omega, v1 = guess.evaluate(cycles[name].path["t"])
        np.testing.assert_allclose(omega, cycles[name].path["omega"], atol=1e-9)
    # one harmonic of the classical sleigh is the closed-form cubic
    one = harmonic_balance(_classical(), 1)
    assert abs(one.mean_speed - first_harmonic_speed(M_, A_, IC + M_ * A_**2, 0.2, 0.5, 1.0, 2.0)) < 1e-10


def test_continuation_in_amplitude_and_frequency():
    sleigh = _classical()
    branch = continue_cycles(sleigh, "amplitude", [0.5, 1.0, 1.5], tol=1e-10)
    direct = find_limit_cycle(_classical(amplitude=1.5))
    assert abs(branch.cycles[-1].mean_speed - direct.mean_speed) < 1e-9
    assert np.all(np.diff(branch.mean_speed) > 0.0) and np.all(branch.stable)
    faster = continue_cycles(sleigh, "frequency", [1.0, 1.5])
    assert abs(faster.cycles[1].period - 2 * np.pi / 3.0) < 1e-14
    assert faster.cycles[1].mean_speed < faster.cycles[0].mean_speed  # a faster torque, less swing
    assert max(abs(r) for c in faster.cycles for r in c.balance.values()) < 1e-8


def test_no_cycle_or_no_period_is_a_clear_error():
    with pytest.raises(HydrosleighError, match="period"):
        find_limit_cycle(DrivenSleigh(CLASSICAL, rotor_inertia=JR, torque=lambda t: np.sin(t) ** 2, damping=[0.2, 0.5]))
    # no longitudinal loss: <v1> cannot settle (c_1 <v1> = m a <omega^2>), the sleigh keeps accelerating
    with pytest.raises(HydrosleighError, match="cycle"):
        find_limit_cycle(DrivenSleigh(CLASSICAL, rotor_inertia=JR, torque=TimeLaw.sine(1.0, 2.0), damping=[0.2, 0.0]),
                         guess=(0.5, 0.5), max_iter=3)
    with pytest.raises(HydrosleighError, match="does not repeat"):
        find_limit_cycle(_classical(), period=2.0)
    with pytest.raises(HydrosleighError, match="amplitude"):
        continue_cycles(_classical(), "amplitude", [-1.0])


def test_cycle_figures(cycles, tmp_path):
    from hydrosleigh.plots.cycle import cycle_figure, cycle_path, mean_speed_figure

    cycle = cycles["hydro"]
    figure = cycle_figure(cycle, periods=3, harmonic=harmonic_balance(_hydro(), 2), path=tmp_path / "cycle.png")
    assert (tmp_path / "cycle.png").stat().st_size > 1000
    line = next(a for ax in figure.axes for a in ax.lines if a.get_gid() == "cycle-path")
    phi, x, y = cycle_path(cycle, 3)
    np.testing.assert_allclose(line.get_xdata(), x)
    assert abs(phi[-1] - 3 * cycle.rotation) < 1e-12
    branch = continue_cycles(_classical(), "amplitude", [1.0], tol=1e-10)
    mean_speed_figure(branch, path=tmp_path / "speed.png")
    assert (tmp_path / "speed.png").stat().st_size > 1000


def test_without_blade_coupling_the_sleigh_cannot_swim():
    # L1 = Z = 0: the first balance law gives c_1 <v1> = 0 whatever the torque
    inertia = hs.PlanarInertia(J=2.0, L1=0.0, L2=0.4, M=3.0, N=4.0, Z=0.0)
    sleigh = DrivenSleigh(inertia, rotor_inertia=0.5, torque=TimeLaw.sine(1.0, 1.3), damping=[0.3, 0.6])
    cycle = find_limit_cycle(sleigh)
    assert abs(cycle.mean_speed) < 1e-12 and cycle.stable
    assert max(abs(r) for r in cycle.balance.values()) < 1e-10
