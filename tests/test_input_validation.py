"""Issue 10 item 5: bad input to the EPS engine and the shared validators is one of the library's own
errors, naming the argument (each case failed differently, or was accepted, before)."""

from __future__ import annotations

import numpy as np
import pytest

import hydrosleigh as hs
from hydrosleigh.batch_eps import integrate_many
from hydrosleigh.errors import ConstraintError, HydrosleighError
from hydrosleigh.simulate import integrate

PLANAR = hs.EPSSystem.planar_sleigh(np.diag([2.0, 1.0, 3.0]) + 0.1)
SPATIAL = hs.EPSSystem.suslov(np.diag([1.0, 2.0, 3.0, 4.0, 5.0, 6.0]), [0.0, 0.0, 1.0])
XI2, XI3 = [1.0, 0.5, 0.0], [1.0, 0.5, 0.0, 0.1, 0.2, 0.3]
GRID = [0.0, 1.0]


@pytest.mark.parametrize("call,match", [
    (lambda: integrate(PLANAR, XI2, GRID, position0=[np.nan, 0.0]), "position0 must be finite"),
    (lambda: integrate(SPATIAL, XI3, GRID, position0=[0.0, np.inf, 0.0]), "position0 must be finite"),
    (lambda: integrate(PLANAR, XI2, GRID, orientation0=np.nan), "orientation0 must be finite"),
    (lambda: integrate(SPATIAL, XI3, GRID, orientation0=np.full((3, 3), np.nan)), "orientation0 must be finite"),
    (lambda: integrate_many([PLANAR], [XI2], GRID, position0=[[np.nan, 0.0]]), "position0 must be finite"),
])
def test_non_finite_configuration(call, match):
    with pytest.raises(HydrosleighError, match=match):
        call()


def test_orientation_must_be_a_rotation():
    with pytest.raises(HydrosleighError, match="orientation0 is not a rotation"):
        integrate(SPATIAL, XI3, GRID, orientation0=2.0 * np.eye(3))
    with pytest.raises(HydrosleighError, match="reflection"):
        integrate(SPATIAL, XI3, GRID, orientation0=np.diag([1.0, 1.0, -1.0]))
    with pytest.raises(HydrosleighError, match="orientation0 is not a rotation"):
        integrate_many([SPATIAL], [XI3], GRID, orientation0=[np.eye(3) + 1e-3])
    # a rotation with rounding error is accepted and made exact
    angle = 0.3
    R = np.array([[np.cos(angle), -np.sin(angle), 0.0], [np.sin(angle), np.cos(angle), 0.0], [0.0, 0.0, 1.0]])
    traj = integrate(SPATIAL, XI3, GRID, orientation0=R * (1.0 + 1e-12))
    assert np.max(np.abs(traj.rotation[0].T @ traj.rotation[0] - np.eye(3))) <= 1e-15


@pytest.mark.parametrize("t", [[0.0, 1.7e308], [-1.7e308, 1.7e308], [0.0, 1e51]])
def test_time_grid_beyond_the_largest_magnitude(t):
    for call in (lambda: integrate(PLANAR, XI2, t), lambda: integrate_many([PLANAR], [XI2], t)):
        with pytest.raises(HydrosleighError, match="t must be at most"):
            call()


@pytest.mark.parametrize("t", [[0.0, 5e-324], [0.0, 1e-310, 1.0], [1e-320, 1.0]])
def test_subnormal_time_steps(t):
    for call in (lambda: integrate(PLANAR, XI2, t), lambda: integrate_many([PLANAR], [XI2], t)):
        with pytest.raises(HydrosleighError, match="subnormal"):
            call()


@pytest.mark.parametrize("call,name", [
    (lambda: integrate(PLANAR, np.array(XI2) + 1j, GRID), "xi0"),
    (lambda: integrate(PLANAR, XI2, np.array(GRID) + 0j), "t"),
    (lambda: integrate(PLANAR, XI2, GRID, position0=np.array([1.0, 2.0]) + 1j), "position0"),
    (lambda: hs.EPSSystem("se2", np.eye(3) * (1.0 + 1j)), "inertia"),
    (lambda: hs.EPSSystem("se2", np.eye(3), constraints=[np.array([0.0, 0.0, 1.0 + 1j])]), r"constraints\[0\]"),
])
def test_complex_arrays_are_refused(call, name):
    with pytest.raises(HydrosleighError, match=rf"{name} must hold real numbers, got complex"):
        call()


@pytest.mark.parametrize("call,name", [
    (lambda: integrate(PLANAR, ["1", "0.5", "0"], GRID), "xi0"),
    (lambda: integrate(PLANAR, XI2, ["0", "1"]), "t"),
    (lambda: integrate(PLANAR, XI2, GRID, position0=["1", "2"]), "position0"),
    (lambda: integrate(PLANAR, XI2, GRID, orientation0="0.5"), "orientation0"),
    (lambda: hs.EPSSystem("se2", [["1", "0", "0"], ["0", "1", "0"], ["0", "0", "1"]]), "inertia"),
    (lambda: hs.EPSSystem("se2", np.eye(3), constraints=[["0", "0", "1"]]), r"constraints\[0\]"),
    (lambda: integrate_many([PLANAR], [["1", "0.5", "0"]], GRID), "xi0"),
])
def test_strings_are_not_numbers(call, name):
    with pytest.raises(HydrosleighError, match=rf"{name} must hold real numbers, got strings"):
        call()


@pytest.mark.parametrize("call,name", [
    (lambda: integrate(PLANAR, XI2, GRID, rtol=-1e-8), "rtol"),
    (lambda: integrate(PLANAR, XI2, GRID, atol=float("nan")), "atol"),
    (lambda: integrate_many([PLANAR], [XI2], GRID, rtol=float("nan")), "rtol"),
    (lambda: PLANAR.invariant_measure(tolerance=-1.0), "tolerance"),
    (lambda: PLANAR.invariant_measure(tolerance=float("nan")), "tolerance"),
    (lambda: PLANAR.check_initial_velocity(XI2, rtol=float("nan")), "rtol"),
    (lambda: PLANAR.check_initial_velocity(XI2, rtol=-1.0), "rtol"),
])
def test_bad_tolerances(call, name):
    with pytest.raises(HydrosleighError, match=name):
        call()


@pytest.mark.parametrize("call,option", [
    (lambda: integrate(PLANAR, XI2, GRID, metod="RK45"), "metod"),
    (lambda: PLANAR.simulate(XI2, GRID, rtoll=1e-8), "rtoll"),
    (lambda: hs.PlanarSleigh(hs.PlanarInertia.from_matrix(PLANAR.inertia)).trajectory(
        0.3, 1.0, GRID, method="numeric", projct=True), "projct"),
    (lambda: integrate_many([PLANAR], [XI2], GRID, orientation=[0.0]), "orientation"),
    (lambda: hs.EPSSystem("se2", np.eye(3), constraint=[[0.0, 0.0, 1.0]]), "constraint"),
])
def test_unknown_options_are_named(call, option):
    with pytest.raises(HydrosleighError, match=rf"unknown option '{option}'"):
        call()


def test_integrate_keeps_its_signature():
    import inspect

    assert "rtol" in inspect.signature(integrate).parameters
    assert integrate.__name__ == "integrate"


@pytest.mark.parametrize("small", [1e-9, 1e-6])
def test_nearly_dependent_constraints_are_refused_as_such(small):
    """The dependence test is the condition number of the Gram matrix the multipliers are solved with."""
    with pytest.raises(ConstraintError, match="dependent or nearly so"):
        hs.EPSSystem("se3", np.eye(6), constraints=[[0, 0, small, 0, 0, 1], [0, 0, 0, 0, 0, 1]])


def test_independent_constraints_of_different_units_are_accepted():
    """Scale-free: rows of lengths 1e-20 and 1e20 that are orthogonal are independent."""
    system = hs.EPSSystem("se3", np.eye(6), constraints=[[1e-20, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 1e20]])
    mu = system.project(np.arange(1.0, 7.0))
    assert np.allclose(system.velocity(mu)[[0, 5]], 0.0, atol=1e-12)
    with pytest.raises(ConstraintError, match="zero covector"):
        hs.EPSSystem("se3", np.eye(6), constraints=[[0, 0, 0, 0, 0, 1], np.zeros(6)])


def test_project_flag_must_be_a_boolean():
    with pytest.raises(HydrosleighError, match="project must be True or False"):
        integrate(PLANAR, XI2, GRID, project="no")



@pytest.mark.parametrize("call,name", [
    (lambda: hs.forces.GyroscopicForce(1j * np.eye(3)), "gyroscopic matrix"),
    (lambda: hs.forces.LinearDamping(np.ones(3) + 1j), "damping coefficients"),
    (lambda: hs.forces.ExternalForce(np.ones(3) * 1j), "ExternalForce value"),
    (lambda: hs.forces.ExternalForce(times=[0.0, 1.0], samples=[[1j, 0, 0], [0, 0, 0]]), "ExternalForce samples"),
])
def test_complex_forces_are_refused(call, name):
    with pytest.raises(HydrosleighError, match=f"{name} must hold real numbers, got complex"):
        call()


def test_rotation_written_to_six_digits_is_accepted():
    c = 0.707107  # cos 45 degrees to six digits: max |R^T R - 1| ~ 5e-7
    R = np.array([[c, -c, 0.0], [c, c, 0.0], [0.0, 0.0, 1.0]])
    traj = integrate(SPATIAL, XI3, GRID, orientation0=R)
    assert np.max(np.abs(traj.rotation[0].T @ traj.rotation[0] - np.eye(3))) <= 1e-15
    with pytest.raises(HydrosleighError, match="not a rotation"):
        integrate(SPATIAL, XI3, GRID, orientation0=np.array([[0.7, -0.7, 0.0], [0.7, 0.7, 0.0], [0.0, 0.0, 1.0]]))
