"""The generic EPS engine (issue: core engine). Tolerances are stated per test."""

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from hydrosleigh import EPSSystem
from hydrosleigh.errors import ConstraintError, HydrosleighError, InertiaError
from hydrosleigh.inertia import spatial_rigid_inertia
from hydrosleigh.lie import se3

from hydro_testing import lagrange_dalembert_planar, random_spd


# -- validation ----------------------------------------------------------------------------------
def test_rejects_bad_inertia():
    with pytest.raises(InertiaError, match="shape"):
        EPSSystem("se2", np.eye(4))
    with pytest.raises(InertiaError, match="not symmetric"):
        EPSSystem("se2", np.array([[1.0, 0.5, 0], [0, 1, 0], [0, 0, 1]]))
    with pytest.raises(InertiaError, match="not positive definite"):
        EPSSystem("se2", np.diag([1.0, -1.0, 1.0]))
    for singular in (np.diag([1.0, 0.0, 1.0]), np.diag([1.0, 1e-13, 1.0])):  # semidefinite, or nearly
        with pytest.raises(InertiaError, match="not positive definite"):
            EPSSystem("se2", singular)
    with pytest.raises(InertiaError, match="finite"):
        EPSSystem("se2", np.diag([1.0, np.nan, 1.0]))
    with pytest.raises(HydrosleighError, match="algebra"):
        EPSSystem("so3", np.eye(3))


def test_rejects_bad_constraints():
    with pytest.raises(ConstraintError, match="dependent"):
        EPSSystem("se3", np.eye(6), constraints=[np.eye(6)[0], 2 * np.eye(6)[0]])
    with pytest.raises(ConstraintError, match="at most 2"):
        EPSSystem("se2", np.eye(3), constraints=list(np.eye(3)))
    with pytest.raises(HydrosleighError, match=r"constraints\[0\]"):
        EPSSystem("se2", np.eye(3), constraints=[[0.0, 1.0]])


def test_rejects_initial_velocity_violating_constraint():
    system = EPSSystem.planar_sleigh(np.eye(3))
    with pytest.raises(ConstraintError, match="residual"):
        system.simulate([0.1, 1.0, 0.5], np.linspace(0, 1, 3))


def test_multipliers_keep_constraint_tangent(rng):
    """d/dt <nu, I^-1 mu> = 0 along the vector field (tolerance 1e-12)."""
    inertia = random_spd(rng, 6)
    nus = rng.normal(size=(2, 6))
    system = EPSSystem("se3", inertia, constraints=list(nus))
    mu = system.project(rng.normal(size=6))
    rate = system.constraint_residual(system.velocity(system.vector_field(mu)))
    assert np.max(np.abs(rate)) < 1e-12 * np.linalg.norm(mu) ** 2


# -- Kirchhoff without fluid -----------------------------------------------------------------------
def test_no_fluid_decouples():
    """With the origin at the centre of mass: uniform translation of the centre of mass and Euler's
    free rotation (tolerance 1e-9)."""
    rng = np.random.default_rng(5)
    inertia_cm = random_spd(rng, 3, 5.0)
    system = EPSSystem("se3", spatial_rigid_inertia(2.5, inertia_cm, np.zeros(3)))
    xi0 = rng.normal(size=6)
    t = np.linspace(0, 20, 201)
    traj = system.simulate(xi0, t, rtol=1e-12, atol=1e-13)
    # space-frame linear momentum constant, so the centre of mass moves uniformly
    velocity_space = np.einsum("nij,nj->ni", traj.orientation, traj.xi[:, 3:])
    assert np.allclose(velocity_space, velocity_space[0], atol=1e-9)
    assert np.allclose(traj.position, traj.position[0] + np.outer(t, velocity_space[0]), atol=1e-8)
    # Euler: I w' = (I w) x w
    from scipy.integrate import solve_ivp

    euler = solve_ivp(lambda _t, w: np.linalg.solve(inertia_cm, np.cross(inertia_cm @ w, w)), (0, 20), xi0[:3],
                      t_eval=t, rtol=1e-12, atol=1e-13, method="DOP853")
    assert np.allclose(traj.xi[:, :3], euler.y.T, atol=1e-9)


# -- the planar sleigh: EPS vs Lagrange-d'Alembert vs the paper ------------------------------------
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_planar_eps_equals_lagrange_dalembert_and_paper(seed):
    """omega', v1' from (a) the EPS field, (b) Lagrange-d'Alembert (sympy), (c)
    eq. (16) of the reference paper agree to 1e-10 at random states."""
    rng = np.random.default_rng(seed)
    inertia = random_spd(rng, 3)
    J, L1, L2, M, Z = inertia[0, 0], inertia[0, 2], -inertia[0, 1], inertia[1, 1], inertia[1, 2]
    D = M * J - L2**2
    system = EPSSystem.planar_sleigh(inertia)
    lad = lagrange_dalembert_planar(inertia)
    for _ in range(5):
        omega, v1, phi = rng.normal(size=3)
        mu = system.momentum([omega, v1, 0.0])
        d_xi = system.velocity(system.vector_field(mu))
        out = lad([0.0, 0.0, phi, v1 * np.cos(phi), v1 * np.sin(phi), omega])
        xdd, ydd, phidd = out[3:6]
        d_v1_lad = xdd * np.cos(phi) + ydd * np.sin(phi)
        factor = (L1 * omega + Z * v1) / D
        paper = np.array([factor * (L2 * omega - M * v1), factor * (J * omega - L2 * v1)])
        assert np.allclose(d_xi[:2], paper, rtol=1e-10, atol=1e-12)
        assert np.allclose([phidd, d_v1_lad], paper, rtol=1e-10, atol=1e-12)
        assert abs(d_xi[2]) < 1e-13
        # the multiplier is the constraint force: lambda equals the sympy multiplier
        assert np.isclose(system.multipliers(mu)[0], out[6], rtol=1e-9, atol=1e-12)


# -- long 3D runs ---------------------------------------------------------------------------------
@pytest.mark.parametrize("n_constraints", [1, 2])
def test_random_3d_long_run_conserves_energy_and_constraints(n_constraints):
    """1000 characteristic times (1/|omega0|): relative energy drift <= 1e-10, residual <= 1e-12."""
    rng = np.random.default_rng(10 + n_constraints)
    inertia = random_spd(rng, 6, 5.0)
    system = EPSSystem("se3", inertia, constraints=list(rng.normal(size=(n_constraints, 6))))
    xi0 = system.velocity(system.project(system.momentum(rng.normal(size=6))))
    characteristic = 1.0 / np.linalg.norm(xi0[:3])
    t = np.linspace(0.0, 1000.0 * characteristic, 201)
    traj = system.simulate(xi0, t, rtol=1e-10, atol=1e-12, project=True)
    assert traj.energy_drift <= 1e-10
    assert traj.max_constraint_residual <= 1e-12
    rotations = traj.orientation
    assert np.allclose(np.einsum("nji,njk->nik", rotations, rotations), np.eye(3), atol=1e-12)


def test_projection_off_still_accurate_short_run(rng):
    system = EPSSystem("se3", random_spd(rng, 6), constraints=[rng.normal(size=6)])
    xi0 = system.velocity(system.project(system.momentum(rng.normal(size=6))))
    traj = system.simulate(xi0, np.linspace(-5, 5, 11), rtol=1e-12, atol=1e-14)
    assert traj.energy_drift < 1e-9 and traj.max_constraint_residual < 1e-9
    assert traj.t[5] == 0.0 and np.allclose(traj.xi[5], xi0)


def test_simulate_rejects_bad_grid():
    system = EPSSystem.planar_sleigh(np.eye(3))
    with pytest.raises(HydrosleighError, match="increasing"):
        system.simulate([0.1, 1.0, 0.0], [0.0, 1.0, 1.0])
    with pytest.raises(HydrosleighError, match="finite"):
        system.simulate([0.1, 1.0, 0.0], [0.0, np.inf])
    with pytest.raises(HydrosleighError, match="method"):
        system.simulate([0.1, 1.0, 0.0], [0.0, 1.0], method="Euler")


# -- invariant measure ---------------------------------------------------------------------------
def _block_diagonal(rng, angular=None, linear=None):
    inertia = np.zeros((6, 6))
    inertia[:3, :3] = random_spd(rng, 3) if angular is None else angular
    inertia[3:, 3:] = random_spd(rng, 3) if linear is None else linear
    return inertia


def test_planar_invariant_measure_iff_l1_z_zero(rng):
    for _ in range(10):
        inertia = random_spd(rng, 3)
        assert not EPSSystem.planar_sleigh(inertia).invariant_measure().exists
        inertia[0, 2] = inertia[2, 0] = 0.0
        inertia[1, 2] = inertia[2, 1] = 0.0
        inertia[0, 0] += 50.0  # keep it positive definite
        result = EPSSystem.planar_sleigh(inertia).invariant_measure()
        assert result.exists and result.residual < 1e-14


def test_3d_sleigh_measure_iff_fin_is_eigenvector(rng):
    """a = 0, K = 0: measure iff F is an eigenvector of (m I + M_F)^-1 (section 2)."""
    for _ in range(10):
        inertia = _block_diagonal(rng)
        fin = rng.normal(size=3)
        assert not EPSSystem.underwater_sleigh(inertia, fin).invariant_measure().exists
        eigenvector = np.linalg.eigh(inertia[3:, 3:])[1][:, rng.integers(3)]
        assert EPSSystem.underwater_sleigh(inertia, eigenvector).invariant_measure().exists


def test_suslov_measure_iff_axis_is_eigenvector(rng):
    """F = 0, K = 0: measure iff a is an eigenvector of (I_B + I_F)^-1 (section 2)."""
    for _ in range(10):
        inertia = _block_diagonal(rng)
        axis = rng.normal(size=3)
        assert not EPSSystem.suslov(inertia, axis).invariant_measure().exists
        eigenvector = np.linalg.eigh(inertia[:3, :3])[1][:, rng.integers(3)]
        assert EPSSystem.suslov(inertia, eigenvector).invariant_measure().exists


def test_se3_ad_star_matches_paper_component_form(rng):
    """eq. (13) of [1]: ad*_{(U, W)} (a, F) = (a x U + F x W, F x U) with (U, W) = I^-1 (a, F)."""
    inertia = random_spd(rng, 6)
    nu = rng.normal(size=6)
    U, W = np.split(np.linalg.solve(inertia, nu), 2)
    a, F = np.split(nu, 2)
    paper = np.concatenate([np.cross(a, U) + np.cross(F, W), np.cross(F, U)])
    assert np.allclose(se3.ad_star(np.r_[U, W], nu), paper, atol=1e-13)


def _paper_measure_residual(inertia, nu):
    """Jovanovic's test in the component form of eq. (13) of [1], written out here independently:
    the part of (a x U + F x W, F x U) orthogonal to nu, relative to |I^-1 nu| |nu| (T = 0: SE(3) is
    unimodular)."""
    U, W = np.split(np.linalg.solve(inertia, nu), 2)
    a, F = np.split(nu, 2)
    image = np.concatenate([np.cross(a, U) + np.cross(F, W), np.cross(F, U)])
    orthogonal = image - (image @ nu) / (nu @ nu) * nu
    return np.linalg.norm(orthogonal) / (np.linalg.norm(np.r_[U, W]) * np.linalg.norm(nu))


@pytest.mark.parametrize("seed", range(5))
def test_invariant_measure_with_fully_coupled_inertia_matches_component_form(seed):
    """Fully coupled 6x6 tensors (K != 0), where the order of ad*'s arguments matters: the library's
    residual equals the component form's (1e-10 relative) and the verdict follows it."""
    rng = np.random.default_rng(700 + seed)
    inertia = random_spd(rng, 6)
    nu = rng.normal(size=6)
    result = EPSSystem("se3", inertia, constraints=[nu]).invariant_measure()
    expected = _paper_measure_residual(inertia, nu)
    assert result.residual == pytest.approx(expected, rel=1e-10)
    assert result.exists == (expected <= result.tolerance)


def test_underwater_sleigh_with_coupled_inverse_inertia_has_no_measure():
    """I^-1 = 1 + 0.3 (e0 e5^T + e5 e0^T), fin F = e_z: U = (0.3, 0, 0), W = e_z, so the component form
    gives (0, 0, 0, 0, 0.3, 0), not parallel to nu = e5: no invariant measure (residual 0.3/sqrt(1.09))."""
    inverse = np.eye(6)
    inverse[0, 5] = inverse[5, 0] = 0.3
    system = EPSSystem.underwater_sleigh(np.linalg.inv(inverse), [0.0, 0.0, 1.0])
    result = system.invariant_measure()
    assert not result.exists
    assert result.residual == pytest.approx(0.3 / np.sqrt(1.09), rel=1e-12)


def test_invariant_measure_needs_one_constraint():
    with pytest.raises(ConstraintError, match="exactly one"):
        EPSSystem("se3", np.eye(6)).invariant_measure()


def test_invariant_measure_numerically_divergence_free_when_exists(rng):
    """Where the criterion holds, the divergence of the reduced field on the constraint subspace vanishes
    (finite differences, tolerance 1e-6), and not otherwise."""
    inertia = _block_diagonal(rng)
    eigenvector = np.linalg.eigh(inertia[3:, 3:])[1][:, 0]
    for fin, expected in ((eigenvector, True), (rng.normal(size=3), False)):
        system = EPSSystem.underwater_sleigh(inertia, fin)
        # basis of the constraint subspace in momentum space: mu = I xi with <nu, xi> = 0
        basis = np.linalg.svd(system.constraint_matrix)[2][1:]
        div = _divergence(system, basis, system.project(rng.normal(size=6)))
        assert (abs(div) < 1e-6) == expected
        assert system.invariant_measure().exists == expected


def _divergence(system, basis, mu):
    h = 1e-6
    xi = system.velocity(mu)
    total = 0.0
    for e in basis:
        plus = system.velocity(system.vector_field(system.momentum(xi + h * e)))
        minus = system.velocity(system.vector_field(system.momentum(xi - h * e)))
        total += e @ (plus - minus) / (2 * h) / (e @ e)
    return total


def test_scipy_rotation_roundtrip_of_reconstruction(rng):
    """The rotation reconstructed for pure spin about a body axis equals SciPy's rotation (1e-9)."""
    system = EPSSystem("se3", np.diag([2.0, 2.0, 3.0, 1.0, 1.0, 1.0]))
    xi0 = np.array([0.0, 0.0, 0.7, 0.0, 0.0, 0.0])
    t = np.linspace(0, 3, 4)
    traj = system.simulate(xi0, t, rtol=1e-12, atol=1e-14)
    expected = Rotation.from_rotvec(np.outer(t * 0.7, [0, 0, 1])).as_matrix()
    assert np.allclose(traj.orientation, expected, atol=1e-9)


# -- hypothesis properties -----------------------------------------------------------------------
from hypothesis import given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402


@settings(max_examples=50, deadline=None)
@given(st.integers(0, 2**32 - 1), st.sampled_from([("se2", 1), ("se3", 1), ("se3", 2), ("se3", 0)]))
def test_vector_field_conserves_energy_and_constraints(seed, case):
    """dH/dt = <I^-1 mu, mu'> = 0 and d/dt <nu, xi> = 0 on the constraint subspace (1e-11 relative)."""
    algebra, n_constraints = case
    rng = np.random.default_rng(seed)
    dim = 3 if algebra == "se2" else 6
    system = EPSSystem(algebra, random_spd(rng, dim), constraints=list(rng.normal(size=(n_constraints, dim))))
    mu = system.project(rng.normal(size=dim))
    rate = system.vector_field(mu)
    scale = np.linalg.norm(mu) ** 2 * np.linalg.norm(system.velocity(mu)) + 1e-300
    assert abs(system.velocity(mu) @ rate) <= 1e-11 * scale
    if n_constraints:
        assert np.max(np.abs(system.constraint_residual(system.velocity(rate)))) <= 1e-11 * scale
    assert system.energy(mu) >= 0.0


@settings(max_examples=50, deadline=None)
@given(st.integers(0, 2**32 - 1))
def test_planar_inertia_roundtrip_and_positivity(seed):
    from hydrosleigh import PlanarInertia

    rng = np.random.default_rng(seed)
    matrix = random_spd(rng, 3, 100.0)
    inertia = PlanarInertia.from_matrix(matrix)
    assert np.allclose(inertia.matrix, 0.5 * (matrix + matrix.T), atol=1e-13)
    assert inertia.D > 0.0 and inertia.E >= 0.0


def test_unreachable_time_grid_is_refused_early():
    """A grid far beyond max_steps is refused after the first steps, not integrated for hours."""
    system = EPSSystem.planar_sleigh(np.diag([2.0, 1.0, 3.0]) + 0.1)
    with pytest.raises(HydrosleighError, match="max_steps"):
        system.simulate([0.3, 1.0, 0.0], [0.0, 1e40])
    with pytest.raises(HydrosleighError, match="max_steps must be"):
        system.simulate([0.3, 1.0, 0.0], [0.0, 1.0], max_steps=0)


def test_integrator_has_its_own_word():
    """`integrator` names SciPy's solver; `method` stays its former name (scenario files) and the
    trajectory's `method` says which one ran."""
    system = EPSSystem.planar_sleigh(np.diag([2.0, 1.0, 3.0]) + 0.1)
    t = np.linspace(0.0, 1.0, 3)
    new = system.simulate([0.3, 1.0, 0.0], t, integrator="RK45")
    old = system.simulate([0.3, 1.0, 0.0], t, method="RK45")
    assert new.method == old.method == "RK45"
    np.testing.assert_array_equal(new.mu, old.mu)
    with pytest.raises(HydrosleighError, match="integrator must be one of"):
        system.simulate([0.3, 1.0, 0.0], t, integrator="Euler")
    with pytest.raises(HydrosleighError, match="not both"):
        system.simulate([0.3, 1.0, 0.0], t, integrator="RK45", method="RK45")
    from hydrosleigh import PlanarInertia, PlanarSleigh

    sleigh = PlanarSleigh(PlanarInertia.from_matrix(system.inertia))
    assert sleigh.trajectory(0.3, 1.0, t, method="numeric", integrator="RK23").method == "RK23"


def test_projected_rotation_stays_in_so3():
    """Both integrators re-orthogonalise with lie.se3.nearest_rotation: R^T R = 1 to 1e-13 after 500
    characteristic times, det R = 1."""
    from hydrosleigh.batch_eps import integrate_many

    rng = np.random.default_rng(21)
    system = EPSSystem.underwater_sleigh(random_spd(rng, 6, 5.0), rng.normal(size=3))
    xi0 = system.velocity(system.project(system.momentum(rng.normal(size=6))))
    t = np.linspace(0.0, 500.0 / np.linalg.norm(xi0[:3]), 11)
    for rotations in (system.simulate(xi0, t, project=True, rtol=1e-8, atol=1e-10).rotation,
                      integrate_many([system], xi0[None], t, rtol=1e-8, atol=1e-10).rotation[0]):
        defect = np.einsum("nki,nkj->nij", rotations, rotations) - np.eye(3)
        assert np.max(np.abs(defect)) <= 1e-13
        np.testing.assert_allclose(np.linalg.det(rotations), 1.0, atol=1e-13)
