"""The sleigh with circulation: the model against a Lagrange--d'Alembert derivation, the EPS engine and
the Chaplygin--Lamb circular cylinder."""

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from hydrosleigh import PlanarInertia
from hydrosleigh.errors import HydrosleighError
from hydrosleigh.kernels import circulation as kc
from hydrosleigh.models.circulation import CirculationSleigh, chaplygin_lamb_body

from hydro_testing import random_spd


def random_model(rng, kappa=None):
    inertia = PlanarInertia.from_matrix(random_spd(rng, 3))
    kappa = rng.normal() if kappa is None else kappa
    return CirculationSleigh(inertia, circulation=kappa / 1.3, density=1.3, conformal_center=rng.normal(size=2))


def lagrange_dalembert(inertia, kappa, c1, c2):
    """The sleigh with the Kutta--Joukowski force, derived in (phi, x, y) by sympy: Euler--Lagrange
    equations of L = 1/2 xi^T I xi with the generalised force of kappa e3 x V_C applied at
    C = (x, y) + R(phi) c, and the multiplier of the blade -x' sin(phi) + y' cos(phi) = 0.

    Returns ``f(phi, omega, v1) -> (omega', v1', lambda)`` (the multiplier of the body-frame covector
    (0, 0, 1))."""
    import sympy as sp

    t = sp.Symbol("t")
    phi, x, y = (sp.Function(n)(t) for n in ("phi", "x", "y"))
    q = [phi, x, y]
    qd = [sp.diff(v, t) for v in q]
    c, s = sp.cos(phi), sp.sin(phi)
    xi = sp.Matrix([qd[0], qd[1] * c + qd[2] * s, -qd[1] * s + qd[2] * c])
    I = sp.Matrix(inertia)
    lagrangian = (xi.T * I * xi)[0] / 2
    r_c = sp.Matrix([x + c * c1 - s * c2, y + s * c1 + c * c2])
    v_c = sp.diff(r_c, t)
    force = kappa * sp.Matrix([-v_c[1], v_c[0]])  # kappa e3 x V_C in space
    lam = sp.Symbol("lam")
    constraint = [0, -s, c]
    qdd = sp.symbols("a0:3")
    equations = []
    for k in range(3):
        lhs = sp.diff(sp.diff(lagrangian, qd[k]), t) - sp.diff(lagrangian, q[k])
        generalised = (force.T * sp.diff(r_c, q[k]))[0]
        equations.append(lhs - generalised - lam * constraint[k])
    # the differentiated constraint closes the system
    equations.append(sp.diff(xi[2], t))
    P, w, V = sp.symbols("P w V")
    subs = {sp.diff(v, t, 2): a for v, a in zip(q, qdd, strict=True)}
    values = {qd[0]: w, qd[1]: V * sp.cos(P), qd[2]: V * sp.sin(P), phi: P}
    system = [e.subs(subs).subs(values) for e in equations]
    matrix, rhs = sp.linear_eq_to_matrix(system, [*qdd, lam])  # linear in (q'', lambda)
    matrix_f = sp.lambdify((P, w, V), matrix, "numpy")
    rhs_f = sp.lambdify((P, w, V), rhs, "numpy")

    def evaluate(p, omega, v1):
        a0, a1, a2, multiplier = np.linalg.solve(np.asarray(matrix_f(p, omega, v1), float),
                                                 np.asarray(rhs_f(p, omega, v1), float).ravel())
        # omega' = phi'', v1' = x'' cos + y'' sin + phi' v2 (v2 = 0)
        return a0, a1 * np.cos(p) + a2 * np.sin(p), multiplier

    return evaluate


def test_lagrange_dalembert_confirms_the_reduced_equations_and_the_multiplier(rng):
    """Reduced field and blade reaction: model vs sympy's Lagrange--d'Alembert, to 1e-11."""
    sleigh = random_model(rng)
    c1, c2 = sleigh.conformal_center
    derived = lagrange_dalembert(sleigh.inertia.matrix, sleigh.kappa, c1, c2)
    engine = sleigh.engine()
    for _ in range(5):
        phi, omega, v1 = rng.normal(size=3)
        d_omega, d_v1, lam = derived(phi, omega, v1)
        mine = sleigh.reduced_rhs(omega, v1)
        mu = engine.momentum([omega, v1, 0.0])
        scale = 1.0 + abs(d_omega) + abs(d_v1)
        assert abs(mine[0] - d_omega) < 1e-11 * scale
        assert abs(mine[1] - d_v1) < 1e-11 * scale
        assert abs(engine.multipliers(mu)[0] - lam) < 1e-11 * (1.0 + abs(lam))


def test_force_matrix_is_the_issue_momentum_form(rng):
    """S xi = kappa (c1 v1 + c2 v2, -(v2 + omega c1), v1 - omega c2): the terms stated in issue 11."""
    kappa, c1, c2 = rng.normal(size=3)
    xi = rng.normal(size=3)
    w, v1, v2 = xi
    expected = kappa * np.array([c1 * v1 + c2 * v2, -(v2 + w * c1), v1 - w * c2])
    S = kc.gyroscopic_matrix(kappa, c1, c2)
    assert np.allclose(S @ xi, expected, rtol=0, atol=1e-15)
    assert np.allclose(S, -S.T)


@pytest.mark.parametrize("seed", range(3))
def test_engine_field_reduces_to_the_closed_form(seed):
    """The EPS engine with GyroscopicForce, mapped to (omega', v1'), equals reduced_rhs (1e-12)."""
    rng = np.random.default_rng(seed)
    sleigh = random_model(rng)
    engine = sleigh.engine()
    states = rng.normal(size=(20, 2))
    xi = np.column_stack([states, np.zeros(20)])
    d_xi = engine.velocity(engine.vector_field(engine.momentum(xi)))
    d_omega, d_v1 = sleigh.reduced_rhs(states[:, 0], states[:, 1])
    assert np.allclose(d_xi[:, 0], d_omega, rtol=1e-12, atol=1e-12)
    assert np.allclose(d_xi[:, 1], d_v1, rtol=1e-12, atol=1e-12)
    assert np.max(np.abs(d_xi[:, 2])) < 1e-12


def test_numeric_run_matches_reduced_integration_and_conserves_energy(rng):
    """The engine's constrained run with the force against DOP853 on the reduced system (1e-9); energy
    drift below 1e-10, constraint residual below 1e-12."""
    sleigh = random_model(rng, kappa=2.0)
    t = np.linspace(0.0, 8.0, 41)
    omega0, v10 = 0.7, -0.4
    run = sleigh.engine().simulate([omega0, v10, 0.0], t, rtol=1e-12, atol=1e-13)

    def rhs(_t, y):
        return list(sleigh.reduced_rhs(y[0], y[1]))

    ref = solve_ivp(rhs, (0.0, t[-1]), [omega0, v10], t_eval=t, rtol=1e-13, atol=1e-14, method="DOP853")
    assert np.allclose(run.omega, ref.y[0], atol=1e-9)
    assert np.allclose(run.v1, ref.y[1], atol=1e-9)
    assert run.energy_drift < 1e-10
    assert np.allclose(sleigh.energy(run.omega, run.v1), run.energy, rtol=1e-12)
    assert run.max_constraint_residual < 1e-12
    assert np.max(np.abs(sleigh.engine().power(run.mu))) < 1e-12


@pytest.mark.parametrize("offset", [(0.0, 0.0), (0.4, -0.3)])
def test_circular_cylinder_with_circulation_moves_its_centre_on_a_circle(offset):
    """Chaplygin--Lamb: a circular cylinder (mass m, added mass rho pi R^2) with circulation and no
    blade. In space m' U' = kappa e3 x U (isotropic added mass, no torque about the centre), so the
    centre's velocity turns at the rate kappa / m': z(t) = z0 + U0 (exp(i kappa t / m') - 1) / (i kappa/m').
    The body origin sits at ``offset`` from the centre (inertia and conformal centre transported)."""
    from hydrosleigh.inertia.transport import transport_planar

    m, R, rho, gamma, J = 1.7, 0.6, 1.1, 2.3, 0.9
    m_total = m + rho * np.pi * R**2
    kappa = rho * gamma
    centre = -np.asarray(offset)  # the centre's body coordinates relative to the body origin
    inertia = transport_planar(np.diag([J, m_total, m_total]), centre)
    body = chaplygin_lamb_body(inertia, gamma, rho, centre)
    xi0 = np.array([0.8, 0.5, -0.2])
    t = np.linspace(0.0, 6.0, 31)
    run = body.simulate(xi0, t, rtol=1e-12, atol=1e-13)
    phi = run.phi
    z_centre = run.x + 1j * run.y + np.exp(1j * phi) * (centre[0] + 1j * centre[1])
    u0 = (xi0[1] - xi0[0] * centre[1]) + 1j * (xi0[2] + xi0[0] * centre[0])  # V_C at t = 0 (phi0 = 0)
    rate = kappa / m_total
    z0 = centre[0] + 1j * centre[1]
    expected = z0 + u0 * (np.exp(1j * rate * t) - 1.0) / (1j * rate)
    assert np.max(np.abs(z_centre - expected)) < 1e-9
    assert np.allclose(run.omega, xi0[0], atol=1e-11)  # no torque about the centre: omega constant
    assert run.energy_drift < 1e-11


def test_equilibria_are_the_shifted_line_with_eigenvalue_minus_s_E_over_D(rng):
    sleigh = random_model(rng)
    I = sleigh.inertia
    for s in (-0.7, 0.0, 1.3):
        omega, v1 = sleigh.equilibrium_line(s)
        assert abs(I.L1 * omega + I.Z * v1 - sleigh.chi) < 1e-12 * (1 + abs(sleigh.chi))
        assert np.allclose(sleigh.reduced_rhs(omega, v1), 0.0, atol=1e-12)
        h = 1e-6  # central-difference Jacobian, independent of linearization()
        jac = np.empty((2, 2))
        for j, (dw, dv) in enumerate(((h, 0.0), (0.0, h))):
            plus = np.array(sleigh.reduced_rhs(omega + dw, v1 + dv))
            minus = np.array(sleigh.reduced_rhs(omega - dw, v1 - dv))
            jac[:, j] = (plus - minus) / (2 * h)
        assert np.allclose(jac, sleigh.linearization(s), atol=1e-8)
        eig = np.linalg.eigvals(jac)
        assert np.min(np.abs(eig - sleigh.equilibrium_eigenvalue(s))) < 1e-7
    # the tangent point has the critical energy, the minimum of H on the line
    omega_t, v1_t = sleigh.equilibrium_line(0.0)
    assert np.isclose(sleigh.energy(omega_t, v1_t), sleigh.critical_energy, rtol=1e-12)
    s = np.linspace(-2, 2, 201)
    assert np.all(sleigh.energy(*sleigh.equilibrium_line(s)) >= sleigh.critical_energy * (1 - 1e-12))


@pytest.mark.parametrize(
    ("field", "kwargs"),
    [("circulation", {"circulation": float("nan")}), ("density", {"density": -1.0}),
     ("conformal_center", {"conformal_center": (1.0,)}), ("conformal_center", {"conformal_center": (1.0, np.inf)})],
)
def test_bad_input_names_the_field(field, kwargs):
    with pytest.raises(HydrosleighError, match=field):
        CirculationSleigh(np.diag([1.0, 2.0, 3.0]), **kwargs)
