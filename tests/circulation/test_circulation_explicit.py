"""The explicit motion with circulation in every regime against DOP853 (rtol 1e-12): omega, v1, phi
to 1e-9 and positions to 1e-9 of the path's size; regimes separated by the critical energy."""

import numpy as np
import pytest
from circulation_reference import reference, sleigh_at_energy_ratio

from hydrosleigh import PlanarInertia, PlanarSleigh
from hydrosleigh.kernels import circulation as kc
from hydrosleigh.models.circulation import CirculationSleigh

from hydro_testing import random_spd


def critical_start(sleigh):
    """A point of the critical ellipse: minus the point of tangency (same energy, off the line)."""
    omega_t, v1_t = sleigh.equilibrium_line(0.0)
    return -omega_t, -v1_t


@pytest.mark.parametrize(("seed", "ratio", "motion"), [(0, 0.3, "periodic"), (1, 0.9, "periodic"),
                                                      (2, 1.2, "asymptotic"), (3, 4.0, "asymptotic"),
                                                      (4, None, "critical"), (5, None, "critical")])
def test_exact_trajectory_matches_dop853(seed, ratio, motion):
    rng = np.random.default_rng(seed)
    omega0, v10 = rng.normal(size=2)
    if ratio is None:
        sleigh = sleigh_at_energy_ratio(rng, 1.0, omega0, v10)
        omega0, v10 = critical_start(sleigh)
    else:
        sleigh = sleigh_at_energy_ratio(rng, ratio, omega0, v10)
    assert sleigh.motion(omega0, v10) == motion
    rate = float(sleigh.parameters(omega0, v10).rate)
    t = np.linspace(-25.0, 25.0, 51) / rate
    exact = sleigh.trajectory(omega0, v10, t)
    ref = reference(sleigh, omega0, v10, t)
    scale = 1.0 + np.max(np.abs(ref[:, 3:]))
    assert np.max(np.abs(exact.omega - ref[:, 0])) < 1e-9
    assert np.max(np.abs(exact.v1 - ref[:, 1])) < 1e-9
    assert np.max(np.abs(exact.phi - ref[:, 2])) < 1e-9 * (1.0 + np.max(np.abs(ref[:, 2])))
    assert np.max(np.hypot(exact.x - ref[:, 3], exact.y - ref[:, 4])) < 1e-9 * scale
    assert np.allclose(sleigh.energy(exact.omega, exact.v1), exact.energy, rtol=1e-12)


def test_both_arcs_of_the_asymptotic_regime(rng):
    """The arc sigma = sign(W): data on either side of the shifted line, both against DOP853."""
    sleigh = sleigh_at_energy_ratio(rng, 3.0, 0.6, -0.4)
    I = sleigh.inertia
    seen = set()
    omega_t, v1_t = sleigh.equilibrium_line(0.0)
    for sign in (1.0, -1.0):
        n = np.array([I.L1, I.Z]) / np.hypot(I.L1, I.Z)
        omega0, v10 = np.array([omega_t, v1_t]) + sign * 2.0 * n  # off the line on the side sign
        prm = sleigh.parameters(omega0, v10)
        assert kc.MOTIONS[int(prm.motion)] == "asymptotic"
        seen.add(float(prm.branch))
        t = np.linspace(-10, 10, 21) / float(prm.rate)
        exact = sleigh.trajectory(omega0, v10, t)
        ref = reference(sleigh, omega0, v10, t)
        assert np.max(np.abs(exact.omega - ref[:, 0])) < 1e-9
        assert np.max(np.hypot(exact.x - ref[:, 3], exact.y - ref[:, 4])) < 1e-9 * (1 + np.abs(ref[:, 3:]).max())
    assert seen == {1.0, -1.0}


def test_critical_energy_separates_the_regimes(rng):
    sleigh = sleigh_at_energy_ratio(rng, 1.0, 0.5, 0.3)
    I = sleigh.inertia
    assert np.isclose(sleigh.critical_energy, I.D * sleigh.chi**2 / (2 * I.E), rtol=1e-14)
    base = np.array(critical_start(sleigh))
    assert sleigh.motion(*base) == "critical"
    assert sleigh.motion(*(base * (1 - 1e-6))) == "periodic"
    assert sleigh.motion(*(base * (1 + 1e-6))) == "asymptotic"
    assert sleigh.motion(*sleigh.equilibrium_line(0.0)) == "equilibrium"
    assert sleigh.motion(0.0, 0.0) == "rest"
    # the energy ellipse through the data is the conic H = const: the closed form stays on it
    t = np.linspace(0, 30, 31)
    run = sleigh.trajectory(*(base * 0.5), t)
    assert np.allclose(sleigh.energy(run.omega, run.v1), sleigh.energy(*(base * 0.5)), rtol=1e-13)


def test_without_blade_offset_there_is_no_critical_energy():
    """L1 = Z = 0 (E = 0): the shifted line is empty, every motion periodic (uniform on the ellipse)."""
    inertia = PlanarInertia(J=2.0, L1=0.0, L2=0.3, M=3.0, N=4.0, Z=0.0)
    sleigh = CirculationSleigh(inertia, circulation=1.5, conformal_center=(0.7, 0.1))
    assert sleigh.critical_energy == np.inf
    for state in ((0.4, 0.2), (30.0, -10.0)):
        assert sleigh.motion(*state) == "periodic"
        t = np.linspace(-6, 6, 13)
        ref = reference(sleigh, *state, t)
        exact = sleigh.trajectory(*state, t)
        assert np.max(np.abs(exact.omega - ref[:, 0])) < 1e-9 * (1 + np.abs(ref[:, 0]).max())
        assert np.max(np.hypot(exact.x - ref[:, 3], exact.y - ref[:, 4])) < 1e-9 * (1 + np.abs(ref[:, 3:]).max())


def test_zero_circulation_is_the_plain_sleigh_bit_for_bit(rng):
    inertia = PlanarInertia.from_matrix(random_spd(rng, 3))
    plain = PlanarSleigh(inertia)
    mine = CirculationSleigh(inertia, circulation=0.0, conformal_center=(0.3, 0.4))
    t = np.linspace(-5, 5, 21)
    a, b = plain.trajectory(0.4, -0.2, t), mine.trajectory(0.4, -0.2, t)
    for name in ("xi", "mu", "multipliers", "orientation", "position", "energy"):
        assert np.array_equal(getattr(a, name), getattr(b, name))
    old, new = plain.asymptotics(0.4, -0.2).as_dict(), mine.asymptotics(0.4, -0.2).as_dict()
    assert all(new[key] == value for key, value in old.items())
    assert new["motion"] == "asymptotic" and new["critical_energy"] == 0.0


def test_conformal_centre_on_the_blade_normal_only_changes_the_reaction(rng):
    """c1 = 0: chi = 0, so omega, v1, phi, x, y are those without circulation; the multiplier gains
    kappa (v1 - omega c2) (the force's p2 component) - checked against the numeric engine."""
    inertia = PlanarInertia.from_matrix(random_spd(rng, 3))
    mine = CirculationSleigh(inertia, circulation=2.0, conformal_center=(0.0, 0.5))
    t = np.linspace(0, 4, 9)
    exact, plain = mine.trajectory(0.4, -0.2, t), PlanarSleigh(inertia).trajectory(0.4, -0.2, t)
    assert np.array_equal(exact.position, plain.position)
    numeric = mine.trajectory(0.4, -0.2, t, method="numeric", rtol=1e-12, atol=1e-13)
    assert np.max(np.abs(exact.multipliers - numeric.multipliers)) < 1e-9
    assert np.max(np.abs(exact.multipliers - plain.multipliers)) > 1e-3
