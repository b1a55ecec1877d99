"""Lie-algebra identities of se(2) and se(3) as hypothesis properties (tolerance 1e-9 relative)."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from hydrosleigh.lie import se2, se3

finite = st.floats(-10.0, 10.0, allow_nan=False, allow_infinity=False)
vec3 = arrays(np.float64, 3, elements=finite)
vec6 = arrays(np.float64, 6, elements=finite)
ALGEBRAS = [(se2, vec3), (se3, vec6)]
TOL = 1e-9


def close(a, b, scale=1.0):
    return np.allclose(a, b, rtol=0.0, atol=TOL * max(1.0, scale))


@pytest.mark.parametrize("module,vectors", ALGEBRAS, ids=["se2", "se3"])
def test_identities(module, vectors):
    @settings(max_examples=60, deadline=None)
    @given(vectors, vectors, vectors, vectors)
    def check(xi, eta, zeta, mu):
        scale = 1e3
        assert close(module.vee(module.hat(xi)), xi)
        # the bracket is the matrix commutator of hats
        commutator = module.hat(xi) @ module.hat(eta) - module.hat(eta) @ module.hat(xi)
        assert close(module.hat(module.bracket(xi, eta)), commutator, scale)
        assert close(module.bracket(xi, eta), -module.bracket(eta, xi), scale)
        jacobi = (module.bracket(xi, module.bracket(eta, zeta)) + module.bracket(eta, module.bracket(zeta, xi))
                  + module.bracket(zeta, module.bracket(xi, eta)))
        assert close(jacobi, 0.0, 1e4)
        assert close(module.ad(xi) @ eta, module.bracket(xi, eta), scale)
        # <ad*_xi mu, eta> = <mu, [xi, eta]> with the paper's pairing k.omega + p.V
        assert np.isclose(module.ad_star(xi, mu) @ eta, mu @ module.bracket(xi, eta), rtol=0, atol=TOL * 1e4)
        assert module.trace_form(xi) == 0.0  # unimodular

    check()


def test_kirchhoff_components_se3():
    """ad* reproduces eq. (6) of the reference paper: k' = k x w + p x V, p' = p x w."""
    rng = np.random.default_rng(1)
    w, v, k, p = rng.normal(size=(4, 3))
    out = se3.ad_star(np.r_[w, v], np.r_[k, p])
    assert np.allclose(out[:3], np.cross(k, w) + np.cross(p, v), atol=1e-14)
    assert np.allclose(out[3:], np.cross(p, w), atol=1e-14)


def test_planar_components_se2():
    """The planar Lie--Poisson system of section 2: k' = v2 p1 - v1 p2, p1' = w p2, p2' = -w p1."""
    w, v1, v2, k, p1, p2 = 0.3, -1.2, 0.7, 2.0, 0.5, -0.4
    assert np.allclose(se2.ad_star([w, v1, v2], [k, p1, p2]), [v2 * p1 - v1 * p2, w * p2, -w * p1])


def test_reconstruction_se2_matches_group_derivative():
    """g^-1 g' = hat(xi) for g(phi, x, y): finite-difference check (tolerance 1e-7)."""
    config = np.array([0.4, 1.0, -2.0])
    xi = np.array([0.7, 1.3, -0.2])
    rate = se2.reconstruction_rhs(config, xi)
    h = 1e-6
    g = se2.group_matrix(config)
    dg = (se2.group_matrix(config + h * rate) - se2.group_matrix(config - h * rate)) / (2 * h)
    assert np.allclose(np.linalg.inv(g) @ dg, se2.hat(xi), atol=1e-7)


def test_reconstruction_se3():
    rng = np.random.default_rng(2)
    q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    xi = rng.normal(size=6)
    d_rotation, d_position = se3.reconstruction_rhs(q, xi)
    assert np.allclose(q.T @ d_rotation, se3.skew(xi[:3]))
    assert np.allclose(q.T @ d_position, xi[3:])
