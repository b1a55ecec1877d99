"""Item 2 of issue 12: what finite friction does over long times.

Z != 0: the ideal limit circles carry the reaction -K s^2, so the motion drifts along the line of
equilibria with H(t) = H0 / (1 + t / tau); every law is checked against an integration at rtol 1e-12 up to
t = 2000 (about 60 tau). Its corrections are relative O(s / chi): fitted as a polynomial in s, they must
vanish at s = 0. Z = 0: straight-line limits with the first-order energy loss.
"""

import numpy as np
import pytest
from realisation_common import CLASSICAL, HYDRO, loglog_slope

import hydrosleigh as hs
from hydrosleigh.errors import HydrosleighError
from hydrosleigh.models.friction import FrictionSleigh

CHI = 10.0


@pytest.fixture(scope="module")
def long_run():
    sleigh = FrictionSleigh(HYDRO, friction=CHI)
    t = np.concatenate([[0.0], np.geomspace(50.0, 2000.0, 40)])
    return sleigh, sleigh.trajectory(0.3, -1.0, t, method="DOP853", rtol=1e-12, atol=1e-14)


def _intercept(s, relative_error):
    """Value at s = 0 of a quadratic fit of a relative error against the amplitude s."""
    return float(np.polyval(np.polyfit(s, relative_error, 2), 0.0))


def test_energy_decay_law_is_exact_as_t_grows(long_run):
    sleigh, traj = long_run
    late = traj.t >= 300.0
    law = sleigh.circle_decay(traj.energy[-1])
    E, K, _ = law.constants
    s = np.sqrt(2.0 * traj.energy / E)
    # d(1/H)/dt = chi v2^2 / H^2 exactly (energy balance) -> 4 K^2 / (chi E^2)
    rate = CHI * traj.v2**2 / traj.energy**2
    relative = rate / (4.0 * K**2 / (CHI * E**2)) - 1.0
    assert abs(relative[-1]) < 0.05
    assert abs(_intercept(s[late], relative[late])) < 2e-3
    assert loglog_slope(s[late], np.abs(relative[late])) == pytest.approx(1.0, abs=0.1)
    # H t -> chi E^2 / (4 K^2) (within the O(s/chi) and transient corrections at t = 2000)
    assert traj.energy[-1] * traj.t[-1] / law.energy_time_constant == pytest.approx(1.0, abs=0.15)
    # the law started from the state at t = 300 follows the integration within the O(s / chi) drift
    start = int(np.argmax(late))
    predicted = sleigh.circle_decay(traj.energy[start]).energy(traj.t[start:] - traj.t[start])
    np.testing.assert_allclose(predicted, traj.energy[start:], rtol=0.1)


def test_radius_speed_and_slip_near_the_circle(long_run):
    sleigh, traj = long_run
    late = traj.t >= 300.0
    law = sleigh.circle_decay(traj.energy[-1])
    E, K, Q = law.constants
    s = np.sqrt(2.0 * traj.energy / E)
    limit = abs(HYDRO.L1 / HYDRO.Z)
    radius = np.hypot(traj.v1, traj.v2) / np.abs(traj.omega)  # distance of P from the instantaneous centre
    first_order = np.abs(HYDRO.L1 / HYDRO.Z + Q * s / (CHI * HYDRO.Z**2)) - limit
    relative = (radius - limit) / first_order - 1.0
    assert abs(relative[-1]) < 0.05
    assert abs(_intercept(s[late], relative[late])) < 2e-3
    slip = traj.v2 / (K * s**2 / CHI) - 1.0
    assert abs(slip[-1]) < 0.03
    assert abs(_intercept(s[late], slip[late])) < 2e-3
    np.testing.assert_allclose(-traj.omega[late] / (HYDRO.Z * s[late]), 1.0, atol=0.05)
    # the law's own functions at its t = 0 against the final state
    assert law.radius(0.0) == pytest.approx(radius[-1], rel=1e-2)
    assert law.speed(0.0) == pytest.approx(np.hypot(traj.v1[-1], traj.v2[-1]), rel=0.03)
    assert law.normal_velocity(0.0) == pytest.approx(traj.v2[-1], rel=0.03)


def test_no_decay_when_the_circle_carries_no_reaction():
    # L2 Z + M L1 = 0: K = 0, the limit circles are free relative equilibria of the friction sleigh
    inertia = hs.PlanarInertia(J=5.0, L1=-0.9 * 4.4 / 6.1, L2=0.9, M=6.1, N=14.2, Z=4.4)
    sleigh = FrictionSleigh(inertia, friction=CHI)
    law = sleigh.circle_decay(1.0)
    assert law.constants[1] == pytest.approx(0.0, abs=1e-13)
    assert law.timescale > 1e30  # K is zero up to rounding
    s = 0.7
    traj = sleigh.trajectory(-inertia.Z * s, inertia.L1 * s, np.linspace(0.0, 50.0, 11), method="DOP853",
                             rtol=1e-12, atol=1e-14)
    np.testing.assert_allclose(traj.energy, traj.energy[0], rtol=1e-11)
    np.testing.assert_allclose(traj.v2, 0.0, atol=1e-12)


@pytest.mark.parametrize("data", [(0.3, -1.0), (0.8, 0.5)])
def test_classical_energy_loss_to_first_order(data):
    # |omega| first rises for (0.3, -1.0), falls for (0.8, 0.5): both branches of the closed form
    chis = (1e2, 1e3, 1e4)
    errors, finals = [], []
    for chi in chis:
        sleigh = FrictionSleigh(CLASSICAL, friction=chi)
        traj = sleigh.trajectory(*data, [0.0, 100.0], method="LSODA", rtol=1e-12, atol=1e-14)
        limit = sleigh.straight_line_limit(*data)
        assert abs(traj.omega[-1]) < 1e-10 and abs(traj.v2[-1]) < 1e-10  # straight along the blade
        errors.append(abs((traj.energy[0] - traj.energy[-1]) - limit.energy_lost))
        finals.append(abs(traj.v1[-1] - limit.v1))
    # the closed form is the 1/chi term: what it misses falls like 1/chi^2
    assert loglog_slope(chis, errors) == pytest.approx(-2.0, abs=0.15)
    assert loglog_slope(chis, finals) == pytest.approx(-2.0, abs=0.15)


def test_classical_limit_guards():
    with pytest.raises(HydrosleighError, match="Z = 0"):
        FrictionSleigh(HYDRO, 1.0).straight_line_limit(0.3, -1.0)
    with pytest.raises(HydrosleighError, match="Z = 0"):
        FrictionSleigh(CLASSICAL, 1.0).circle_decay(1.0)
    with pytest.raises(HydrosleighError, match="energy"):
        FrictionSleigh(HYDRO, 1.0).circle_decay(-1.0)
    both_zero = hs.PlanarInertia(J=5.0, L1=0.0, L2=0.9, M=6.1, N=7.0, Z=0.0)
    with pytest.raises(HydrosleighError, match="L1 = Z = 0"):
        FrictionSleigh(both_zero, 1.0).circle_decay(1.0)
    with pytest.raises(HydrosleighError, match="L1 != 0"):
        FrictionSleigh(both_zero, 1.0).straight_line_limit(0.3, 1.0)
    on_line = FrictionSleigh(CLASSICAL, 1.0).straight_line_limit(0.0, 0.5)
    assert on_line.energy_lost == 0.0 and on_line.v1 == 0.5
