"""The batched EPS integrator against a loop of the core engine, and its guarantees."""

from __future__ import annotations

import numpy as np
import pytest

import hydrosleigh as hs
from hydrosleigh import forces
from hydrosleigh._types import PlanarTrajectoryBatch, SpatialTrajectory, SpatialTrajectoryBatch
from hydrosleigh.batch_eps import integrate_many
from hydrosleigh.errors import ConstraintError, HydrosleighError
from hydrosleigh.simulate import integrate


def _spd(rng, k):
    a = rng.normal(size=(k, k))
    return a @ a.T + k * np.eye(k)


def _admissible(system, rng):
    return system.velocity(system.project(system.momentum(rng.normal(size=system.dim))))


def _systems(rng, n=6):
    out = []
    for i in range(n):
        if i % 2:
            out.append(hs.EPSSystem.underwater_sleigh(_spd(rng, 6), rng.normal(size=3)))
        else:
            out.append(hs.EPSSystem.suslov(_spd(rng, 6), rng.normal(size=3)))
    return out


@pytest.mark.parametrize("project", [False, True])
def test_batch_equals_loop_of_engine(project):
    rng = np.random.default_rng(5)
    systems = _systems(rng)
    xi0 = np.array([_admissible(s, rng) for s in systems])
    t = np.linspace(-1.0, 2.0, 31)
    result = integrate_many(systems, xi0, t, project=project)
    for i, system in enumerate(systems):
        single = integrate(system, xi0[i], t, project=project)
        # the same DOP853 steps: agreement far below the tolerance
        np.testing.assert_allclose(result.mu[i], single.mu, rtol=0, atol=1e-9 * np.max(np.abs(single.mu)))
        np.testing.assert_allclose(result.orientation[i], single.orientation, atol=1e-9)
        scale = max(1.0, np.max(np.abs(single.position)))
        np.testing.assert_allclose(result.position[i], single.position, atol=1e-9 * scale)
        traj = result.trajectory(i)
        assert traj.method == "DOP853-batch"
        if project:
            assert traj.energy_drift <= 1e-13
            assert traj.max_constraint_residual <= 1e-13 * np.max(np.abs(traj.xi))
            rotations = traj.orientation
            defect = np.einsum("nki,nkj->nij", rotations, rotations) - np.eye(3)
            assert np.max(np.abs(defect)) <= 1e-13


def test_planar_batch_matches_exact_solution():
    """Independent check: the se(2) sleigh in batch against the closed-form motion."""
    inertias = [hs.PlanarInertia(J=5.0, L1=1.5, L2=0.9, M=6.1, N=14.2, Z=z) for z in (4.4, 0.0, -1.0)]
    systems = [hs.EPSSystem.planar_sleigh(I.matrix) for I in inertias]
    xi0 = np.array([[0.3, -1.0, 0.0], [1.0, 0.5, 0.0], [-0.4, 2.0, 0.0]])
    t = np.linspace(-10.0, 10.0, 81)
    result = integrate_many(systems, xi0, t, orientation0=[0.1, 0.2, 0.3], position0=[[0, 0], [1, 1], [2, -1]])
    for i, I in enumerate(inertias):
        exact = hs.PlanarSleigh(I).trajectory(xi0[i, 0], xi0[i, 1], t, phi0=[0.1, 0.2, 0.3][i],
                                              x0=[0, 1, 2][i], y0=[0, 1, -1][i])
        np.testing.assert_allclose(result.xi[i, :, 0], exact.omega, atol=1e-8)
        np.testing.assert_allclose(result.orientation[i], exact.phi, atol=1e-8)
        np.testing.assert_allclose(result.position[i], exact.position, atol=1e-8)


def test_bad_batches():
    rng = np.random.default_rng(1)
    se3 = hs.EPSSystem.suslov(_spd(rng, 6), [0.0, 0.0, 1.0])
    se2 = hs.EPSSystem.planar_sleigh(_spd(rng, 3))
    with pytest.raises(HydrosleighError, match="one algebra"):
        integrate_many([se3, se2], np.zeros((2, 6)), [0.0, 1.0])
    with pytest.raises(HydrosleighError, match=r"xi0 must have shape \(2, 6\)"):
        integrate_many([se3, se3], np.zeros((3, 6)), [0.0, 1.0])
    xi0 = np.array([_admissible(se3, rng), [0.0, 0.0, 1.0, 0.0, 0.0, 0.0]])
    with pytest.raises(ConstraintError, match=r"xi0\[1\]"):
        integrate_many([se3, se3], xi0, [0.0, 1.0])
    with pytest.raises(HydrosleighError, match="non-empty"):
        integrate_many([], np.zeros((0, 6)), [0.0, 1.0])


def test_batch_results_have_the_single_names_with_a_leading_axis():
    rng = np.random.default_rng(2)
    systems = _systems(rng, 3)
    xi0 = np.array([_admissible(s, rng) for s in systems])
    t = np.linspace(0.0, 1.0, 5)
    result = integrate_many(systems, xi0, t)
    assert isinstance(result, SpatialTrajectoryBatch) and len(result) == 3
    assert result.omega.shape == (3, 5, 3) and result.V.shape == (3, 5, 3) and result.rotation.shape == (3, 5, 3, 3)
    single = result[1]
    assert isinstance(single, SpatialTrajectory)
    np.testing.assert_array_equal(single.omega, result.omega[1])
    assert result.energy_drift.shape == (3,)
    planar = integrate_many([hs.EPSSystem.planar_sleigh(np.diag([2.0, 1.0, 3.0]))], [[0.3, 1.0, 0.0]], t)
    assert isinstance(planar, PlanarTrajectoryBatch)
    for name in ("omega", "v1", "v2", "phi", "x", "y"):
        assert getattr(planar, name).shape == (1, 5)
        np.testing.assert_array_equal(getattr(planar[0], name), getattr(planar, name)[0])


def test_stacked_operators_are_the_single_operators():
    """One operator set: the stack's vector field is each system's own, to rounding (1e-13 relative)."""
    from hydrosleigh.eps import EPSOperators

    rng = np.random.default_rng(8)
    systems = _systems(rng, 4)
    stack = EPSOperators.stack([s.operators for s in systems])
    mu = rng.normal(size=(4, 6))
    stacked = stack.rate(mu)
    for i, system in enumerate(systems):
        np.testing.assert_allclose(stacked[i], system.vector_field(mu[i]), rtol=1e-13, atol=1e-13)
        np.testing.assert_allclose(stack.project(mu)[i], system.project(mu[i]), rtol=1e-13, atol=1e-13)


def test_linear_forces_in_batch_match_the_engine():
    """Damping and a gyroscopic force in a batch against simulate.integrate (1e-8), energy decaying."""
    rng = np.random.default_rng(4)
    base = _systems(rng, 2)
    S = rng.normal(size=(6, 6))
    systems = [base[0].with_forces(forces.LinearDamping(np.full(6, 0.2))),
               base[1].with_forces(forces.GyroscopicForce(S - S.T))]
    xi0 = np.array([_admissible(s, rng) for s in systems])
    t = np.linspace(0.0, 2.0, 9)
    result = integrate_many(systems, xi0, t)
    for i, system in enumerate(systems):
        single = integrate(system, xi0[i], t, project=True)
        np.testing.assert_allclose(result.mu[i], single.mu, atol=1e-8 * np.max(np.abs(single.mu)))
        np.testing.assert_allclose(result.multipliers[i], single.multipliers, rtol=1e-7, atol=1e-8)
    assert np.all(np.diff(result.energy[0]) < 0.0)
    assert result.energy_drift[1] < 1e-12


def test_batch_refuses_forces_it_cannot_stack():
    rng = np.random.default_rng(4)
    system = _systems(rng, 1)[0].with_forces(forces.ExternalForce(np.ones(6)))
    with pytest.raises(HydrosleighError, match=r"systems\[0\]: forces\[0\]"):
        integrate_many([system], [_admissible(system, rng)], [0.0, 1.0])
