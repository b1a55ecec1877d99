"""Forces in the EPS engine: energy balance, exact constraints, and a closed-form check."""

import numpy as np
import pytest

import hydrosleigh as hs
from hydrosleigh.errors import HydrosleighError
from hydrosleigh.forces import ExternalForce, GyroscopicForce, LinearDamping

SLEIGH = np.array([[5.0, -0.9, 1.5], [-0.9, 6.1, 4.4], [1.5, 4.4, 14.2]])


def _energy_work(run, system):
    """Energy change and the integral of the power (trapezoid on a fine grid)."""
    power = system.power(run.mu, run.t)
    work = np.concatenate([[0.0], np.cumsum(0.5 * (power[1:] + power[:-1]) * np.diff(run.t))])
    return run.energy - run.energy[0], work


def test_damping_and_drive_energy_balance_with_exact_constraint():
    drive = ExternalForce(lambda t, xi: np.stack([0.3 * np.sin(2.0 * t) + 0 * xi[..., 0],
                                                  0.1 + 0 * xi[..., 0], 0 * xi[..., 0]], axis=-1))
    system = hs.EPSSystem.planar_sleigh(SLEIGH).with_forces(LinearDamping([0.2, 0.1, 0.0]), drive)
    assert not system.conservative
    t = np.linspace(0.0, 10.0, 20001)
    run = system.simulate([0.3, -1.0, 0.0], t, rtol=1e-12, atol=1e-14)
    change, work = _energy_work(run, system)
    # trapezoid error at dt = 5e-4 is ~1e-8 of the energy scale
    assert np.max(np.abs(change - work)) < 1e-7
    assert run.max_constraint_residual < 1e-10


def test_gyroscopic_force_conserves_energy_and_turns_a_free_cylinder():
    # A circular cylinder (mass m, added mass m_a) with a Kutta--Joukowski force kappa e3 x V at its
    # centre: m_tot V' = kappa (-v2, v1) in space, so V rotates at frequency -kappa/m_tot
    m_tot, kappa = 2.5, 0.75
    inertia = np.diag([1.0, m_tot, m_tot])
    gyro = np.zeros((3, 3))
    gyro[1, 2], gyro[2, 1] = -kappa, kappa  # (dp1, dp2) += kappa (-v2, v1)
    system = hs.EPSSystem("se2", inertia, forces=[GyroscopicForce(gyro)])
    assert system.conservative
    t = np.linspace(0.0, 20.0, 401)
    run = system.simulate([0.0, 1.0, 0.0], t, rtol=1e-12, atol=1e-14)
    assert run.energy_drift < 1e-11
    # space velocity of the centre: (cos(k t / m), sin(k t / m)) with k = kappa
    omega_c = kappa / m_tot
    x_exact = np.sin(omega_c * t) / omega_c
    y_exact = (1.0 - np.cos(omega_c * t)) / omega_c
    assert np.max(np.abs(run.x - x_exact)) < 1e-9
    assert np.max(np.abs(run.y - y_exact)) < 1e-9


def test_sampled_force_interpolates_and_bad_forces_are_refused():
    force = ExternalForce(times=[0.0, 1.0], samples=[[0.0, 0.0, 0.0], [1.0, 2.0, 0.0]])
    np.testing.assert_allclose(force(0.5, np.zeros(3)), [0.5, 1.0, 0.0])
    with pytest.raises(HydrosleighError, match="antisymmetric"):
        GyroscopicForce(np.eye(3))
    with pytest.raises(HydrosleighError, match="non-negative"):
        LinearDamping([-1.0, 0.0, 0.0])
    with pytest.raises(HydrosleighError, match="forces\\[0\\]"):
        hs.EPSSystem("se2", np.eye(3), forces=[3.0])


def test_trajectory_kinds_have_their_own_names_only():
    planar = hs.EPSSystem.planar_sleigh(SLEIGH).simulate([0.3, -1.0, 0.0], np.linspace(0.0, 1.0, 5))
    assert isinstance(planar, hs.PlanarTrajectory)
    np.testing.assert_array_equal(planar.omega, planar.xi[:, 0])
    spatial = hs.EPSSystem("se3", np.eye(6)).simulate(np.arange(1.0, 7.0), np.linspace(0.0, 1.0, 5))
    assert isinstance(spatial, hs.SpatialTrajectory)
    assert spatial.omega.shape == (5, 3) and spatial.V.shape == (5, 3)
    for planar_name in ("v1", "v2", "phi", "x", "y"):
        assert not hasattr(spatial, planar_name)


def test_linear_damping_against_its_closed_form():
    """A free body with no rotation and a loss c on v1: m v1' = -c v1, so v1 = v0 exp(-c t / m) (1e-10)."""
    mass, c = 2.0, 0.5
    system = hs.EPSSystem("se2", np.diag([1.0, mass, 3.0]), forces=[LinearDamping([0.0, c, 0.0])])
    t = np.linspace(0.0, 4.0, 9)
    run = system.simulate([0.0, 1.5, 0.0], t, rtol=1e-12, atol=1e-14)
    np.testing.assert_allclose(run.v1, 1.5 * np.exp(-c * t / mass), rtol=1e-10)
    assert np.all(system.power(run.mu, run.t) <= 0.0)
