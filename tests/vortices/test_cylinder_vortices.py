"""A circular cylinder with N point vortices: the integrals, and the limits named by the issue.

Independent checks: the energy is derived from the fluid's kinetic energy (the Kirchhoff--Routh function
outside the circle), not from the equations of motion, so its conservation checks both; the classical
N-vortex system and its relative equilibria (co-rotating pair, Thomson polygons) are closed forms.
"""

import numpy as np
import pytest

from hydrosleigh.kernels import vortices as kernel
from hydrosleigh.models.vortices import CylinderWithVortices, PointVortex, VortexError

SEVERAL = [((3.0, 0.5), 1.3), ((-2.5, 2.8), -0.8), ((0.5, -1.9), 0.5), ((-1.5, -3.5), 0.9)]


@pytest.mark.parametrize("density,radius,mass,circulation", [(1.0, 1.0, 2.0, 0.7), (1.7, 0.6, 0.4, -1.1)])
def test_energy_and_impulses_are_conserved_with_several_vortices(density, radius, mass, circulation):
    body = CylinderWithVortices(radius=radius, mass=mass, density=density, circulation=circulation)
    run = body.simulate((0.0, 0.0), (0.3, -0.1), SEVERAL, np.linspace(0.0, 60.0, 61), rtol=1e-13, atol=1e-13)
    assert run.drift("energy") < 1e-10
    assert run.drift("linear_impulse") < 1e-10
    assert run.drift("angular_impulse") < 1e-10
    # the run is not trivial: the body has moved and the vortices have travelled by several radii
    assert np.hypot(*(run.center[-1] - run.center[0])) > 0.5 * radius
    assert np.max(np.hypot(*(run.vortices - run.vortices[0]).T)) > 2 * radius


def test_far_vortex_leaves_the_cylinder_in_uniform_motion():
    """A vortex 1e4 radii away: the body moves as a free cylinder (V constant) to O(Gamma/R) effects."""
    body = CylinderWithVortices(radius=1.0, mass=1.0)
    t = np.linspace(0.0, 20.0, 5)
    run = body.simulate((0.0, 0.0), (0.5, 0.2), [((1e4, 0.0), 1.0)], t)
    np.testing.assert_allclose(run.velocity, np.tile([0.5, 0.2], (t.size, 1)), atol=1e-6)
    np.testing.assert_allclose(run.center, np.outer(t, [0.5, 0.2]), atol=1e-5)


def test_vanishing_cylinder_gives_the_kirchhoff_system():
    """a = 1e-4 beside three vortices: the vortices follow the classical N-vortex equations to O(a^2)."""
    from scipy.integrate import solve_ivp

    body = CylinderWithVortices(radius=1e-4, mass=1.0)
    gammas = np.array([1.0, 0.6, -0.4])
    z0 = np.array([1.0 + 0.2j, -0.5 + 0.9j, -0.3 - 0.8j])
    vortices = [((z.real, z.imag), g) for z, g in zip(z0, gammas, strict=True)]
    t = np.linspace(0.0, 5.0, 6)
    run = body.simulate((5.0, 5.0), (0.0, 0.0), vortices, t)

    def classical(_t, y):
        dz = kernel.kirchhoff_field(y[:3] + 1j * y[3:], gammas)
        return np.concatenate([dz.real, dz.imag])

    ref = solve_ivp(classical, (0.0, 5.0), np.concatenate([z0.real, z0.imag]), t_eval=t, method="DOP853",
                    rtol=1e-12, atol=1e-12).y
    np.testing.assert_allclose(run.vortices[..., 0], ref[:3].T, atol=1e-7)
    np.testing.assert_allclose(run.vortices[..., 1], ref[3:].T, atol=1e-7)


@pytest.mark.parametrize("count", [2, 3, 5, 6])
def test_thomson_polygons_rotate_rigidly_at_the_known_rate(count):
    """N equal vortices on a circle of radius R: Omega = Gamma (N - 1) / (4 pi R^2) (Thomson 1883)."""
    gamma, R = 1.3, 0.8
    z = R * np.exp(2j * np.pi * np.arange(count) / count)
    dz = kernel.kirchhoff_field(z, np.full(count, gamma))
    omega = kernel.thomson_polygon_rate(gamma, count, R)
    np.testing.assert_allclose(dz, 1j * omega * z, rtol=1e-13, atol=1e-15)
    if count == 2:
        assert omega == pytest.approx(kernel.corotating_pair_rate(gamma, gamma, 2 * R), rel=1e-14)


def test_corotating_pair_of_unequal_vortices_rotates_about_its_centroid():
    g1, g2, d = 1.0, 0.25, 1.5
    z = np.array([0.0, d], dtype=complex)
    centroid = (g1 * z[0] + g2 * z[1]) / (g1 + g2)
    dz = kernel.kirchhoff_field(z, np.array([g1, g2]))
    np.testing.assert_allclose(dz, 1j * kernel.corotating_pair_rate(g1, g2, d) * (z - centroid), rtol=1e-13)


def test_bad_vortices_and_close_approaches_are_named():
    body = CylinderWithVortices(radius=1.0, mass=1.0)
    with pytest.raises(VortexError, match=r"vortex\[1\].*inside the body"):
        body.simulate((0.0, 0.0), (0.0, 0.0), [((3.0, 0.0), 1.0), ((0.2, 0.1), 1.0)], [0.0, 1.0])
    with pytest.raises(VortexError, match=r"vortex\[0\].*boundary"):
        body.simulate((0.0, 0.0), (0.0, 0.0), [((1.0, 0.0), 1.0)], [0.0, 1.0])
    with pytest.raises(VortexError, match="non-zero"):
        PointVortex((2.0, 0.0), 0.0)
    with pytest.raises(ValueError, match="finite"):
        PointVortex((2.0, np.nan), 1.0)
    # a cylinder driven past a vortex closer than the gap allowed (two radii here): refused, with the
    # vortex and the time, instead of a run through the model's breakdown
    wide = CylinderWithVortices(radius=1.0, mass=1.0, min_gap=2.0)
    with pytest.raises(VortexError, match=r"vortex\[0\] reached the body at t = "):
        wide.simulate((0.0, 0.0), (3.0, 0.0), [((5.0, 0.5), 0.05)], [0.0, 5.0])


def test_backward_and_forward_in_one_grid():
    body = CylinderWithVortices(radius=1.0, mass=2.0, circulation=0.3)
    t = np.array([-2.0, -1.0, 0.0, 1.0, 2.0])
    run = body.simulate((0.0, 0.0), (0.2, 0.0), SEVERAL[:2], t)
    forward = body.simulate((0.0, 0.0), (0.2, 0.0), SEVERAL[:2], [0.0, 1.0, 2.0])
    np.testing.assert_allclose(run.center[2:], forward.center, atol=1e-12)
    assert run.drift("energy") < 1e-10


# -- the bladed body ----------------------------------------------------------------------------------
from hydrosleigh import PlanarSleigh  # noqa: E402
from hydrosleigh.models.vortices import BladedCylinderWithVortices  # noqa: E402

BLADED = BladedCylinderWithVortices(radius=1.0, mass=2.0, inertia=0.8, contact_point=(0.9, 0.3), density=1.0)


def _contact_point(body, run):
    p = complex(*body.contact_point)
    point = run.center[:, 0] + 1j * run.center[:, 1] + p * np.exp(1j * run.phi)
    return point.real, point.imag


def test_bladed_body_without_vortices_is_the_reference_papers_sleigh():
    """No vortices, no circulation: the classical sleigh (Z = 0) with the tensor about P of the body plus
    its added mass, solved in closed form by hs.PlanarSleigh (eqs. (20)-(22) of [1]); 1e-9."""
    t = np.linspace(-6.0, 6.0, 25)
    run = BLADED.simulate(0.4, -0.7, [], t, phi0=0.3, contact0=(1.0, -2.0))
    exact = PlanarSleigh(BLADED.sleigh_inertia()).trajectory(0.4, -0.7, t, phi0=0.3, x0=1.0, y0=-2.0)
    x, y = _contact_point(BLADED, run)
    np.testing.assert_allclose(run.phi, exact.phi, atol=1e-9)
    np.testing.assert_allclose(run.omega, exact.omega, atol=1e-9)
    np.testing.assert_allclose(x, exact.x, atol=1e-9)
    np.testing.assert_allclose(y, exact.y, atol=1e-9)


def test_bladed_body_among_vortices_conserves_energy_and_keeps_the_blade_constraint():
    t = np.linspace(0.0, 40.0, 81)
    body = BladedCylinderWithVortices(radius=1.0, mass=2.0, inertia=0.8, contact_point=(0.9, 0.3), circulation=0.4)
    run = body.simulate(0.3, 0.8, SEVERAL, t, rtol=1e-13, atol=1e-13)
    assert run.drift("energy") < 1e-10
    # the velocity of P across the blade, from the sampled centre velocity and spin
    e1 = np.exp(1j * run.phi)
    velocity_p = run.velocity[:, 0] + 1j * run.velocity[:, 1] + 1j * run.omega * complex(*body.contact_point) * e1
    assert np.max(np.abs((velocity_p * np.conj(1j * e1)).real)) < 1e-12
    # the impulses are not integrals any more: the blade's reaction changes them
    free = CylinderWithVortices(radius=1.0, mass=2.0, circulation=0.4)
    assert free.simulate(run.center[0], run.velocity[0], SEVERAL, [0.0, 1.0]).drift("linear_impulse") < 1e-10


def test_bladed_body_with_circulation_and_no_vortices_is_the_circulation_sleigh():
    """Body circulation, no vortices: the sleigh with the Kutta--Joukowski force at the conformal centre,
    which for a circle is its centre (-p from P), integrated by the generic EPS engine (1e-9)."""
    from hydrosleigh.models.circulation import CirculationSleigh

    gamma0, rho = 0.9, 1.3
    body = BladedCylinderWithVortices(radius=1.0, mass=2.0, inertia=0.8, contact_point=(0.9, 0.3),
                                      density=rho, circulation=gamma0)
    t = np.linspace(0.0, 8.0, 17)
    run = body.simulate(0.4, -0.7, [], t, phi0=0.3, contact0=(1.0, -2.0))
    p1, p2 = body.contact_point
    sleigh = CirculationSleigh(body.sleigh_inertia(), circulation=gamma0, density=rho, conformal_center=(-p1, -p2))
    engine = sleigh.engine().simulate([0.4, -0.7, 0.0], t, orientation0=0.3, position0=[1.0, -2.0],
                                      rtol=1e-12, atol=1e-14)
    x, y = _contact_point(body, run)
    np.testing.assert_allclose(run.omega, engine.omega, atol=1e-9)
    np.testing.assert_allclose(x, engine.x, atol=1e-9)
    np.testing.assert_allclose(y, engine.y, atol=1e-9)


# -- scattering -----------------------------------------------------------------------------------------
from hydrosleigh.models.vortex_scattering import scatter, weak_vortex_turn  # noqa: E402

SCATTERER = BladedCylinderWithVortices(radius=1.0, mass=2.0, inertia=0.8, contact_point=(-0.9, 0.0))


def test_weak_vortex_turn_matches_the_first_order_theory():
    """Direct simulation against the transverse-impulse formula with a passive tracer (weak_vortex_turn):
    the relative mismatch is first order in Gamma (it halves with Gamma: fitted order 1 +- 0.1) and below
    3e-3 at Gamma = 0.005."""
    distance = 20.0
    mismatch = []
    for gamma in (0.01, 0.005):
        data = scatter(SCATTERER, 1.0, [((distance, 2.5), gamma)])
        first_order = weak_vortex_turn(SCATTERER, 1.0, (distance, 2.5), gamma, 2 * distance)
        mismatch.append(abs(data.delta_phi / first_order - 1.0))
        assert data.energy_drift < 1e-10
    assert np.log2(mismatch[0] / mismatch[1]) == pytest.approx(1.0, abs=0.1)
    assert mismatch[1] < 3e-3


def test_scattering_mirror_symmetry_and_settling():
    """The body is symmetric about its blade (p2 = 0): the mirror image (b, Gamma) -> (-b, -Gamma) turns it
    the other way by the same angle (1e-12), and the vortex's displacement is mirrored."""
    right = scatter(SCATTERER, 1.0, [((20.0, 2.5), 0.1)])
    left = scatter(SCATTERER, 1.0, [((20.0, -2.5), -0.1)])
    assert left.delta_phi == pytest.approx(-right.delta_phi, rel=1e-10)
    np.testing.assert_allclose(left.vortex_displacements, right.vortex_displacements * [1.0, -1.0], rtol=1e-8)
    assert right.window_error <= 1e-2 * abs(right.delta_phi)
    with pytest.raises(ValueError, match="ahead"):
        scatter(SCATTERER, 1.0, [((-5.0, 2.5), 0.1)])
    with pytest.raises(ValueError, match="stable direction"):
        scatter(SCATTERER, -1.0, [((20.0, 2.5), 0.1)])


def test_batch_over_placements_equals_single_runs_and_names_a_failing_case():
    from hydrosleigh.models.vortices import simulate_placements

    placements = [SEVERAL[:1], SEVERAL[:2], [((0.0, 3.0), -0.7)]]
    t = np.linspace(0.0, 3.0, 4)
    runs = simulate_placements(BLADED, placements, t, omega0=0.2, v10=0.5)
    for vortices, run in zip(placements, runs, strict=True):
        single = BLADED.simulate(0.2, 0.5, vortices, t)
        np.testing.assert_array_equal(run.vortices, single.vortices)
    with pytest.raises(VortexError, match=r"placements\[1\]: vortex\[0\]"):
        simulate_placements(BLADED, [SEVERAL[:1], [((-0.9, -0.2), 1.0)]], t, omega0=0.2, v10=0.5)


def test_complex_potential_satisfies_the_moving_boundary_condition_and_gives_the_vortex_velocity():
    """On the circle the stream function equals that of the rigid translation, Im(conj(V) z) + const
    (no flow through the moving boundary: the circle theorem and the images), to 1e-12; and a vortex moves
    with the flow of w less its own term, by a finite difference of w (1e-7)."""
    Z, V = 0.3 - 0.2j, 0.7 + 0.4j
    z = np.array([2.5 + 0.5j, -1.0 + 2.2j])
    gammas, gamma0, a = np.array([1.1, -0.6]), 0.4, 1.0
    circle = Z + a * np.exp(1j * np.linspace(0.0, 2 * np.pi, 50, endpoint=False))
    # branch cuts of the logarithms do not change the imaginary part's derivative along the circle;
    # compare the real stream function of each term with log moduli instead
    w = kernel.complex_potential(circle, Z, V, z, a, gamma0, gammas)
    stream = np.imag(-a * a * V / (circle - Z)) - (gamma0 / (2 * np.pi)) * np.log(np.abs(circle - Z))
    for position, gamma in zip(z, gammas, strict=True):
        image = Z + a * a / np.conj(position - Z)
        stream = stream - gamma / (2 * np.pi) * (np.log(np.abs(circle - position)) - np.log(np.abs(circle - image))
                                                 + np.log(np.abs(circle - Z)))
    np.testing.assert_allclose(np.imag(w) - np.imag(w[0]), stream - stream[0], atol=1e-12)  # same function
    rigid = np.imag(np.conj(V) * circle)
    assert np.ptp(stream - rigid) < 1e-12
    # vortex 0 moves with d/dz [w - Gamma_0/(2 pi i) log(z - z_0)] at z_0
    h = 1e-6

    def regular(point):
        return (kernel.complex_potential(point, Z, V, z, a, gamma0, gammas)
                - gammas[0] / (2j * np.pi) * np.log(point - z[0]))

    derivative = (regular(z[0] + h) - regular(z[0] - h)) / (2 * h)
    velocity = kernel.vortex_velocities(Z, V, z, a, gamma0, gammas)[0]
    assert abs(np.conj(derivative) - velocity) < 1e-7
