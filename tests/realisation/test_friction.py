"""Item 1 of issue 12: the friction realisation of the blade, its limit chi -> infinity and the
slow-manifold approximation, each against an independent computation."""

import numpy as np
import pytest
from realisation_common import HYDRO, loglog_slope

import hydrosleigh as hs
from hydrosleigh.errors import HydrosleighError
from hydrosleigh.kernels import realisation as rk
from hydrosleigh.models.friction import FrictionSleigh

T = np.linspace(0.0, 8.0, 161)
CHIS = (1e2, 1e3, 1e4, 1e5)
DATA = (0.3, -1.0)


@pytest.fixture(scope="module")
def runs():
    """Friction motions (LSODA with the analytic Jacobian, rtol 1e-12) and slow-manifold motions."""
    out = {}
    for chi in CHIS:
        sleigh = FrictionSleigh(HYDRO, friction=chi)
        full = sleigh.trajectory(*DATA, T, method="LSODA", rtol=1e-12, atol=1e-14)
        slow = sleigh.trajectory(*DATA, T, method="slow-manifold", rtol=1e-12, atol=1e-14)
        out[chi] = full, slow
    return out


def test_reaction_is_the_multiplier_of_the_eps_engine(rng):
    engine = hs.EPSSystem.planar_sleigh(HYDRO.matrix)
    omega, v1 = rng.normal(size=(2, 50))
    mu = engine.momentum(np.stack([omega, v1, 0.0 * omega], axis=1))
    reaction = FrictionSleigh(HYDRO, 1.0).reaction(omega, v1)
    np.testing.assert_allclose(reaction, engine.multipliers(mu)[:, 0], rtol=1e-12, atol=1e-12)


def test_distance_to_the_ideal_sleigh_falls_like_one_over_chi(runs):
    ideal = hs.PlanarSleigh(HYDRO).trajectory(*DATA, T)
    velocity = [np.max(np.abs(runs[chi][0].xi - ideal.xi)) for chi in CHIS]
    position = [np.max(np.abs(runs[chi][0].position - ideal.position)) for chi in CHIS]
    angle = [np.max(np.abs(runs[chi][0].phi - ideal.phi)) for chi in CHIS]
    for distances in (velocity, position, angle):
        assert loglog_slope(CHIS, distances) == pytest.approx(-1.0, abs=0.05)


def test_slow_manifold_error_falls_like_one_over_chi_squared(runs):
    # uniform on [0, 8] including the initial layer (the composite v2 term); slow momenta and positions too
    for part in ("xi", "position"):
        errors = [np.max(np.abs(getattr(runs[chi][0], part) - getattr(runs[chi][1], part))) for chi in CHIS]
        assert loglog_slope(CHIS, errors) == pytest.approx(-2.0, abs=0.05)
    slow_momenta = [np.max(np.abs(runs[chi][0].mu[:, :2] - runs[chi][1].mu[:, :2])) for chi in CHIS]
    assert loglog_slope(CHIS, slow_momenta) == pytest.approx(-2.0, abs=0.05)


def test_slip_on_the_slow_manifold_is_minus_reaction_over_chi(runs):
    # past the initial layer (rate chi / N_eff >= 10), v2 = -lambda(omega, v1) / chi + O(chi^-2)
    errors = []
    for chi in CHIS:
        full = runs[chi][0]
        later = full.t > 2.0
        predicted = -FrictionSleigh(HYDRO, chi).reaction(full.omega, full.v1) / chi
        errors.append(np.max(np.abs(full.v2[later] - predicted[later])))
        np.testing.assert_allclose(full.multipliers[:, 0], -chi * full.v2)
    assert loglog_slope(CHIS, errors) == pytest.approx(-2.0, abs=0.05)


def test_energy_balance_is_the_friction_power():
    sleigh = FrictionSleigh(HYDRO, friction=30.0)
    t = np.linspace(0.0, 4.0, 4001)
    traj = sleigh.trajectory(*DATA, t, method="LSODA", rtol=1e-12, atol=1e-14)
    power = sleigh.system.power(traj.mu)
    np.testing.assert_allclose(power, -30.0 * traj.v2**2, rtol=1e-12, atol=1e-25)
    # Simpson's rule on 4000 intervals: error ~ h^4 ~ 1e-12 of the dissipated energy
    from scipy.integrate import simpson

    dissipated = -simpson(power, x=t)
    assert traj.energy[0] - traj.energy[-1] == pytest.approx(dissipated, rel=1e-8)
    assert np.all(np.diff(traj.energy) <= 1e-14)


def test_implicit_methods_agree_with_lsoda():
    sleigh = FrictionSleigh(HYDRO, friction=1e4)
    t = np.linspace(0.0, 1.0, 11)
    reference = sleigh.trajectory(*DATA, t, method="LSODA", rtol=1e-12, atol=1e-14)
    for method in ("Radau", "BDF"):
        traj = sleigh.trajectory(*DATA, t, method=method, rtol=1e-9, atol=1e-11)
        assert traj.method == method
        assert np.max(np.abs(traj.xi - reference.xi)) < 1e-7
        assert np.max(np.abs(traj.position - reference.position)) < 1e-7


def test_zero_friction_is_the_free_kirchhoff_body():
    t = np.linspace(0.0, 3.0, 31)
    free = hs.EPSSystem("se2", HYDRO.matrix).simulate([0.3, -1.0, 0.2], t, rtol=1e-12, atol=1e-14)
    traj = FrictionSleigh(HYDRO, 0.0).trajectory(0.3, -1.0, t, method="DOP853", v20=0.2, rtol=1e-12, atol=1e-14)
    np.testing.assert_allclose(traj.xi, free.xi, atol=1e-9)
    np.testing.assert_allclose(traj.position, free.position, atol=1e-9)


def test_initial_layer_rate_is_chi_over_effective_normal_inertia():
    chi = 1e3
    n_eff = rk.effective_normal_inertia(*(HYDRO.J, HYDRO.L1, HYDRO.L2, HYDRO.M, HYDRO.N, HYDRO.Z))
    assert n_eff == pytest.approx(1.0 / np.linalg.inv(HYDRO.matrix)[2, 2], rel=1e-13)
    assert FrictionSleigh(HYDRO, chi).relaxation_rate == pytest.approx(chi / n_eff)


@pytest.mark.parametrize("bad", [-1.0, float("nan"), float("inf"), "x"])
def test_bad_friction_is_refused_naming_the_field(bad):
    with pytest.raises(HydrosleighError, match="friction"):
        FrictionSleigh(HYDRO, friction=bad)


def test_bad_times_and_methods_are_refused():
    sleigh = FrictionSleigh(HYDRO, friction=10.0)
    with pytest.raises(HydrosleighError, match="t: the friction model is dissipative"):
        sleigh.trajectory(*DATA, np.linspace(-1.0, 1.0, 5))
    with pytest.raises(HydrosleighError, match="method"):
        sleigh.trajectory(*DATA, T, method="Euler")
    with pytest.raises(HydrosleighError, match="friction > 0"):
        FrictionSleigh(HYDRO, 0.0).trajectory(*DATA, T, method="slow-manifold")
    with pytest.raises(HydrosleighError, match="v20"):
        sleigh.trajectory(*DATA, T, method="slow-manifold", v20=0.1)


def test_trajectory_type_and_start():
    traj = FrictionSleigh(HYDRO, 50.0).trajectory(*DATA, [0.0, 1.0], phi0=0.4, x0=1.0, y0=-2.0, method="LSODA")
    assert isinstance(traj, hs.PlanarTrajectory)
    np.testing.assert_allclose([traj.omega[0], traj.v1[0], traj.v2[0]], [0.3, -1.0, 0.0], atol=1e-15)
    assert (traj.phi[0], traj.x[0], traj.y[0]) == (0.4, 1.0, -2.0)


def test_both_zero_sleigh_has_the_same_orders():
    # L1 = Z = 0: every ideal state is a uniform circular motion; the reaction omega p1 is still nonzero
    inertia = hs.PlanarInertia(J=5.0, L1=0.0, L2=0.9, M=6.1, N=7.0, Z=0.0)
    t = np.linspace(0.0, 4.0, 41)
    ideal = hs.PlanarSleigh(inertia).trajectory(*DATA, t)
    chis = (1e2, 1e3, 1e4)
    distance, slow_error = [], []
    for chi in chis:
        sleigh = FrictionSleigh(inertia, friction=chi)
        full = sleigh.trajectory(*DATA, t, method="LSODA", rtol=1e-12, atol=1e-14)
        slow = sleigh.trajectory(*DATA, t, method="slow-manifold", rtol=1e-12, atol=1e-14)
        distance.append(np.max(np.abs(full.xi - ideal.xi)))
        slow_error.append(np.max(np.abs(full.xi - slow.xi)))
    assert loglog_slope(chis, distance) == pytest.approx(-1.0, abs=0.05)
    assert loglog_slope(chis, slow_error) == pytest.approx(-2.0, abs=0.05)
