"""The analytic Jacobian of the stiff integrator against central finite differences (se(2) and se(3))."""

import numpy as np
import pytest

from hydrosleigh import EPSSystem
from hydrosleigh.errors import HydrosleighError
from hydrosleigh.forces import ExternalForce, GyroscopicForce, LinearDamping
from hydrosleigh.models._stiff import integrate_stiff, rhs_and_jacobian

from hydro_testing import random_spd


def finite_difference(rhs, y, h=1e-6):
    columns = []
    for j in range(y.size):
        step = np.zeros_like(y)
        step[j] = h
        columns.append((rhs(0.0, y + step) - rhs(0.0, y - step)) / (2.0 * h))
    return np.stack(columns, axis=1)


@pytest.mark.parametrize("algebra", ["se2", "se3"])
def test_jacobian_matches_finite_differences(rng, algebra):
    n = 3 if algebra == "se2" else 6
    damping = rng.normal(size=(n, n))
    antisymmetric = rng.normal(size=(n, n))
    system = EPSSystem(algebra, random_spd(rng, n), forces=[LinearDamping(damping @ damping.T),
                                                            GyroscopicForce(antisymmetric - antisymmetric.T)])
    rhs, jac = rhs_and_jacobian(system)
    if algebra == "se2":
        y = rng.normal(size=6)
    else:
        rotation, _ = np.linalg.qr(rng.normal(size=(3, 3)))
        y = np.concatenate([rng.normal(size=6), rotation.ravel(), rng.normal(size=3)])
    # central differences of a quadratic-plus-trigonometric field: error ~ h^2 |f'''| ~ 1e-11
    np.testing.assert_allclose(jac(0.0, y), finite_difference(rhs, y), rtol=0, atol=1e-7)


def test_stiff_integrator_refuses_what_it_cannot_do(rng):
    with pytest.raises(HydrosleighError, match="unconstrained"):
        rhs_and_jacobian(EPSSystem.planar_sleigh(random_spd(rng, 3)))
    with pytest.raises(HydrosleighError, match="linear forces"):
        rhs_and_jacobian(EPSSystem("se2", random_spd(rng, 3), forces=[ExternalForce([0.0, 1.0, 0.0])]))
    stiff = EPSSystem("se2", np.eye(3), forces=[LinearDamping([0.0, 0.0, 1e6])])
    with pytest.raises(HydrosleighError, match="max_steps"):
        integrate_stiff(stiff, np.array([0.1, 1.0, 0.0]), np.array([0.0, 100.0]), orientation0=0.0,
                        position0=np.zeros(2), method="RK45", max_steps=300)
