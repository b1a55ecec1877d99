"""The forced EPS engine with an internal rotor: energy balance, exact constraints, Casimirs, two input modes."""

import numpy as np
import pytest
from scipy.interpolate import CubicSpline

import hydrosleigh as hs
from hydrosleigh.errors import HydrosleighError
from hydrosleigh.forces import ExternalForce, LinearDamping
from hydrosleigh.models.laws import TimeLaw
from hydrosleigh.models.rotor import DrivenSystem, Rotor

SLEIGH = np.array([[5.0, -0.9, 1.5], [-0.9, 6.1, 4.4], [1.5, 4.4, 14.2]])


def _spatial_inertia(rng):
    a = rng.normal(size=(6, 6))
    return a @ a.T + 6.0 * np.eye(6)


def test_without_rotor_matches_the_core_engine_and_balances_energy():
    thrust = ExternalForce(lambda t, xi: np.stack([0.2 * np.cos(t) + 0 * xi[..., 0], 0.1 + 0 * xi[..., 0],
                                                   0 * xi[..., 0]], axis=-1))
    system = hs.EPSSystem.planar_sleigh(SLEIGH).with_forces(LinearDamping([0.3, 0.2, 0.0]), thrust)
    t = np.linspace(-2.0, 8.0, 201)
    run = DrivenSystem(system).simulate([0.3, -1.0, 0.0], t, rtol=1e-12, atol=1e-14)
    core = system.simulate([0.3, -1.0, 0.0], t, rtol=1e-12, atol=1e-14)
    # two integrations of the same equations at rtol 1e-12
    np.testing.assert_allclose(run.trajectory.xi, core.xi, atol=1e-9)
    np.testing.assert_allclose(run.trajectory.position, core.position, atol=1e-9)
    assert run.max_energy_balance_error < 1e-9
    assert run.trajectory.max_constraint_residual < 1e-12
    assert np.all(run.dissipated[t > 0] > 0.0)


@pytest.mark.parametrize("mode", ["torque", "angle"])
def test_planar_rotor_energy_balance_and_constraint(mode):
    law = TimeLaw.sine(0.8, 2.0, phase=0.3)
    rotor = Rotor(1.2, torque=law) if mode == "torque" else Rotor(1.2, angle=law)
    times = np.linspace(0.0, 10.0, 11)  # a sampled thrust and torque, interpolated in time
    sampled = ExternalForce(times=times, samples=np.stack([0.1 * np.cos(times), 0.2 + 0.05 * times,
                                                           np.zeros_like(times)], axis=1))
    system = hs.EPSSystem.planar_sleigh(SLEIGH).with_forces(LinearDamping([0.2, 0.4, 0.0]), sampled)
    run = DrivenSystem(system, rotor).simulate([0.1, 0.5, 0.0], np.linspace(0.0, 10.0, 201), rotor_rate0=0.4,
                                               rtol=1e-12, atol=1e-13)
    assert run.max_energy_balance_error < 1e-9
    assert run.trajectory.max_constraint_residual < 1e-12
    assert np.max(np.abs(run.work)) > 0.1 and run.dissipated[-1] > 0.05  # the inputs really act


def test_spatial_gyrostat_keeps_the_casimirs_under_any_rotor_torque(rng):
    # without constraints and forces mu' = ad*_xi mu: |p|^2 and <k, p> are Casimirs of se(3)*,
    # whatever the (internal) rotor torque does
    system = hs.EPSSystem("se3", _spatial_inertia(rng))
    rotor = Rotor(0.7, torque=TimeLaw.sine(1.5, 3.0), axis=(0.3, -0.2, 1.0))
    run = DrivenSystem(system, rotor).simulate(rng.normal(size=6), np.linspace(0.0, 10.0, 101), rtol=1e-12,
                                               atol=1e-13)
    k, p = run.trajectory.mu[:, :3], run.trajectory.mu[:, 3:]
    np.testing.assert_allclose(np.sum(p * p, axis=1), np.sum(p[0] ** 2), rtol=1e-9)
    np.testing.assert_allclose(np.sum(k * p, axis=1), np.sum(k[0] * p[0]), rtol=1e-9, atol=1e-9)
    assert run.max_energy_balance_error < 1e-9
    assert np.ptp(run.rotor_momentum) > 0.5


def test_spatial_angle_mode_and_torque_mode_agree(rng):
    # drive the rotor's angle, record the torque it takes, then drive the torque: the same motion
    inertia = _spatial_inertia(rng)
    fin = np.array([0.0, 0.0, 0.0, 0.2, 1.0, 0.1])
    system = hs.EPSSystem("se3", inertia, constraints=[fin], forces=[LinearDamping(np.full(6, 0.1))])
    xi0 = system.project(system.momentum(rng.normal(size=6))) @ system.inertia_inverse
    angle = TimeLaw.sine(0.9, 2.5)
    t = np.linspace(0.0, 6.0, 6001)
    by_angle = DrivenSystem(system, Rotor(0.6, angle=angle, axis=(0, 1, 1))).simulate(xi0, t, rtol=1e-12, atol=1e-13)
    torque = CubicSpline(t, by_angle.rotor_torque)
    by_torque = DrivenSystem(system, Rotor(0.6, torque=TimeLaw(torque), axis=(0, 1, 1))).simulate(
        xi0, t, rotor_rate0=float(angle.derivative(0.0)), rtol=1e-12, atol=1e-13)
    # the spline of the torque on a 1e-3 grid is accurate to ~1e-10 of its scale
    np.testing.assert_allclose(by_torque.trajectory.xi, by_angle.trajectory.xi, atol=1e-7)
    np.testing.assert_allclose(by_torque.rotor_rate, angle.derivative(t), atol=1e-7)
    assert by_angle.trajectory.max_constraint_residual < 1e-11
    assert by_torque.max_energy_balance_error < 1e-9 and by_angle.max_energy_balance_error < 1e-9


def test_bad_rotors_are_refused():
    system = hs.EPSSystem.planar_sleigh(SLEIGH)
    with pytest.raises(HydrosleighError, match="rotor inertia"):
        Rotor(-1.0)
    with pytest.raises(HydrosleighError, match="not both"):
        Rotor(1.0, torque=TimeLaw.sine(1, 1), angle=TimeLaw.sine(1, 1))
    with pytest.raises(HydrosleighError, match="derivatives"):
        Rotor(1.0, angle=lambda t: np.sin(t))
    with pytest.raises(HydrosleighError, match="rotor's axial inertia"):
        DrivenSystem(system, Rotor(6.0, torque=0.1))  # more than the locked J = 5
