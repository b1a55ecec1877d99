"""Item 3 of issue 12: the vakonomic contrast (the large-normal-inertia limit, Kozlov)."""

import numpy as np
import pytest
from realisation_common import HYDRO, loglog_slope

import hydrosleigh as hs
from hydrosleigh.errors import HydrosleighError
from hydrosleigh.models.vakonomic import VakonomicSleigh

DATA = (0.3, -1.0)
VAKONOMIC = VakonomicSleigh(HYDRO)


def spatial_momentum(traj):
    c, s = np.cos(traj.phi), np.sin(traj.phi)
    p1, p2 = traj.mu[:, 1], traj.mu[:, 2]
    return np.stack([c * p1 - s * p2, s * p1 + c * p2], axis=1)


@pytest.mark.parametrize("multiplier0", [0.0, 0.7])
def test_kirchhoff_body_with_growing_normal_inertia_tends_to_the_vakonomic_motion(multiplier0):
    t = np.linspace(-3.0, 6.0, 91)
    limit = VAKONOMIC.trajectory(*DATA, t, multiplier0=multiplier0, rtol=1e-12, atol=1e-14)
    normal_inertias = (1e2, 1e3, 1e4, 1e5)
    errors = {"xi": [], "position": [], "mu": []}
    for N in normal_inertias:
        # v2(0) = m0 / N keeps p2(0) = L1 omega0 + Z v10 + m0 for every N
        free = VAKONOMIC.unconstrained(N).simulate([*DATA, multiplier0 / N], t, rtol=1e-12, atol=1e-14)
        for name in errors:
            errors[name].append(np.max(np.abs(getattr(free, name) - getattr(limit, name))))
    for name, values in errors.items():
        assert loglog_slope(normal_inertias, values) == pytest.approx(-1.0, abs=0.05), name


def test_vakonomic_integrals_and_reversibility():
    t = np.linspace(-50.0, 50.0, 1001)
    traj = VAKONOMIC.trajectory(*DATA, t, rtol=1e-12, atol=1e-14)
    assert traj.energy_drift < 1e-9
    np.testing.assert_allclose(traj.mu[:, 1] ** 2 + traj.mu[:, 2] ** 2, traj.mu[500, 1] ** 2 + traj.mu[500, 2] ** 2,
                               rtol=1e-9)
    P = spatial_momentum(traj)
    np.testing.assert_allclose(P, np.broadcast_to(P[500], P.shape), atol=1e-9)
    angular = traj.mu[:, 0] + traj.x * P[:, 1] - traj.y * P[:, 0]
    np.testing.assert_allclose(angular, angular[500], atol=1e-8)
    # reversibility: (omega, v1, p2, t) -> (-omega, -v1, -p2, -t) maps motions to motions
    back = VAKONOMIC.trajectory(-traj.omega[-1], -traj.v1[-1], [0.0, 50.0], traj.phi[-1], traj.x[-1], traj.y[-1],
                                multiplier0=-traj.multipliers[-1, 0], rtol=1e-12, atol=1e-14)
    np.testing.assert_allclose([back.omega[-1], back.v1[-1], back.x[-1], back.y[-1]],
                               [-traj.omega[500], -traj.v1[500], traj.x[500], traj.y[500]], atol=1e-7)


def test_no_limit_circles_the_path_drifts_along_the_spatial_momentum():
    t = np.linspace(0.0, 200.0, 2001)
    vakonomic = VAKONOMIC.trajectory(*DATA, t, rtol=1e-12, atol=1e-14)
    ideal = hs.PlanarSleigh(HYDRO).trajectory(*DATA, t)

    def off_line(traj):
        return np.abs(HYDRO.L1 * traj.omega + HYDRO.Z * traj.v1)

    early, late = slice(0, 300), slice(-300, None)
    # ideal: on the line of equilibria (the limit circle) to rounding; vakonomic: periodic, it keeps leaving it
    assert off_line(ideal)[late].max() < 1e-12 * off_line(ideal)[early].max()
    assert off_line(vakonomic)[late].max() == pytest.approx(off_line(vakonomic)[early].max(), rel=1e-3)
    # the ideal sleigh ends on a circle of radius |L1/Z|; the vakonomic one ends far away, along P
    P = spatial_momentum(vakonomic)[0]
    end = vakonomic.position[-1]
    assert np.linalg.norm(end) > 50.0 * abs(HYDRO.L1 / HYDRO.Z)
    assert abs(end[0] * P[1] - end[1] * P[0]) / (np.linalg.norm(end) * np.linalg.norm(P)) < 0.02


def test_ideal_limit_circles_are_vakonomic_motions_only_without_reaction():
    s = 0.5
    on_circle = (-HYDRO.Z * s, HYDRO.L1 * s)
    traj = VAKONOMIC.trajectory(*on_circle, np.linspace(0.0, 5.0, 51), rtol=1e-12, atol=1e-14)
    assert np.max(np.abs(traj.omega - on_circle[0])) > 0.1 * abs(on_circle[0])
    # K = Z (L2 Z + M L1) = 0: p1 = 0 on the circle, a vakonomic relative equilibrium
    inertia = hs.PlanarInertia(J=5.0, L1=-0.9 * 4.4 / 6.1, L2=0.9, M=6.1, N=14.2, Z=4.4)
    on_circle = (-inertia.Z * s, inertia.L1 * s)
    traj = VakonomicSleigh(inertia).trajectory(*on_circle, np.linspace(0.0, 5.0, 51), rtol=1e-12, atol=1e-14)
    np.testing.assert_allclose(traj.omega, on_circle[0], atol=1e-12)
    np.testing.assert_allclose(traj.v1, on_circle[1], atol=1e-12)


def test_vakonomic_circles_have_zero_momentum_and_radius_l2_over_m():
    omega = 0.8
    v1, multiplier = VAKONOMIC.circle(omega)
    t = np.linspace(0.0, 2.0 * np.pi / omega, 9)
    traj = VAKONOMIC.trajectory(omega, v1, t, multiplier0=multiplier, rtol=1e-12, atol=1e-14)
    np.testing.assert_allclose(traj.mu[:, 1:], 0.0, atol=1e-12)
    centre = np.array([-np.sin(0.0), np.cos(0.0)]) * v1 / omega
    np.testing.assert_allclose(np.linalg.norm(traj.position - centre, axis=1), abs(HYDRO.L2 / HYDRO.M), atol=1e-10)


def test_vakonomic_input_checks():
    with pytest.raises(HydrosleighError, match="multiplier0"):
        VAKONOMIC.trajectory(*DATA, [0.0, 1.0], multiplier0=float("nan"))
    with pytest.raises(HydrosleighError, match="N"):
        VAKONOMIC.unconstrained(-1.0)
    traj = VAKONOMIC.trajectory(*DATA, [-1.0, 0.0, 1.0])
    assert isinstance(traj, hs.PlanarTrajectory)
    assert np.all(traj.v2 == 0.0)
