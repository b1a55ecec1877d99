"""Item 4 of issue 12: the fin of the underwater sleigh realised by friction along its normal."""

import numpy as np
import pytest
from realisation_common import loglog_slope

from hydrosleigh.errors import HydrosleighError
from hydrosleigh.models.friction_fin import FrictionFin

from hydro_testing import random_spd


@pytest.fixture(scope="module")
def body():
    rng = np.random.default_rng(12)
    inertia = random_spd(rng, 6, condition=8.0)
    fin = np.array([0.3, 1.0, -0.2])
    ideal = FrictionFin(inertia, fin, 1.0).ideal
    xi0 = ideal.velocity(ideal.project(ideal.momentum(np.array([0.4, -0.2, 0.3, 1.0, 0.2, 0.5]))))
    return inertia, fin, xi0


def test_friction_fin_tends_to_the_eps_motion_like_one_over_chi(body):
    inertia, fin, xi0 = body
    t = np.linspace(0.0, 5.0, 51)
    limit = FrictionFin(inertia, fin, 1.0).ideal.simulate(xi0, t, rtol=1e-12, atol=1e-14)
    chis = (1e2, 1e3, 1e4, 1e5)
    errors = {"xi": [], "position": [], "orientation": []}
    for chi in chis:
        traj = FrictionFin(inertia, fin, chi).trajectory(xi0, t, method="LSODA", rtol=1e-12, atol=1e-14)
        assert np.all(np.diff(traj.energy) <= 1e-13)
        for name in errors:
            errors[name].append(np.max(np.abs(getattr(traj, name) - getattr(limit, name))))
        slip = traj.constraint_residual[:, 0]
        np.testing.assert_allclose(slip, traj.xi[:, 3:] @ (fin / np.linalg.norm(fin)))
    for name, values in errors.items():
        assert loglog_slope(chis, values) == pytest.approx(-1.0, abs=0.05), name


def test_fin_slip_balances_the_eps_reaction(body):
    # on the slow manifold the friction force -chi (n . V) n is the EPS reaction lambda nu, nu = (0, n), |n| = 1
    inertia, fin, xi0 = body
    chi = 1e4
    t = np.linspace(0.0, 3.0, 31)
    model = FrictionFin(inertia, fin, chi)
    traj = model.trajectory(xi0, t, method="Radau", rtol=1e-10, atol=1e-12)
    later = t > 1.0
    reaction = model.ideal.multipliers(traj.mu[later])[:, 0]
    np.testing.assert_allclose(traj.multipliers[later, 0], reaction, rtol=20.0 / chi,
                               atol=20.0 / chi * np.max(np.abs(reaction)))


def test_fin_input_checks(body):
    inertia, fin, xi0 = body
    with pytest.raises(HydrosleighError, match="fin_normal"):
        FrictionFin(inertia, [0.0, 0.0, 0.0], 1.0)
    with pytest.raises(HydrosleighError, match="friction"):
        FrictionFin(inertia, fin, -2.0)
    with pytest.raises(HydrosleighError, match="rotation0"):
        FrictionFin(inertia, fin, 1.0).trajectory(xi0, [0.0, 1.0], rotation0=2.0 * np.eye(3))
