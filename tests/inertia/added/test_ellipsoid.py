"""Lamb's ellipsoid against independent evaluations: quadrature, spheroid log/arcsin forms, sphere and disk."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import quad
from scipy.spatial.transform import Rotation

from hydrosleigh.inertia.added import added_inertia
from hydrosleigh.inertia.added.ellipsoid import (
    ellipsoid_added_inertia,
    ellipsoid_added_inertia_principal,
    ellipsoid_coefficients,
)
from hydrosleigh.inertia.transport import transport_spatial
from hydrosleigh.shapes import Ellipsoid

axis = st.floats(min_value=0.05, max_value=20.0)


def lamb_alpha_by_quadrature(a, b, c):
    """alpha_0 = abc int_0^inf dl / ((a^2 + l) Delta), by adaptive quadrature (Lamb § 114)."""
    def integrand(lam):
        return 1.0 / ((a * a + lam) * np.sqrt((a * a + lam) * (b * b + lam) * (c * c + lam)))

    return a * b * c * quad(integrand, 0.0, np.inf, epsabs=0.0, epsrel=1e-13, limit=400)[0]


def lamb_rotation_uncancelled(density, s, alpha):
    """Lamb's I_x = rho V/5 (b^2-c^2)^2 (g0-b0) / (2(b^2-c^2) + (b^2+c^2)(b0-g0)), as printed."""
    a, b, c = s
    volume = 4.0 / 3.0 * np.pi * a * b * c
    return density * volume / 5.0 * (b * b - c * c) ** 2 * (alpha[2] - alpha[1]) / (
        2.0 * (b * b - c * c) + (b * b + c * c) * (alpha[1] - alpha[2]))


@settings(max_examples=40, deadline=None)
@given(axis, axis, axis)
def test_coefficients_sum_to_two(a, b, c):
    assert ellipsoid_coefficients((a, b, c)).sum() == pytest.approx(2.0, abs=1e-13)  # tolerance: round-off


@pytest.mark.parametrize("axes", [(1.0, 2.0, 3.0), (3.0, 1.0, 0.2), (0.5, 0.5, 4.0)])
def test_carlson_form_matches_quadrature_and_lambs_printed_formula(axes):
    alpha = ellipsoid_coefficients(axes)
    for i in range(3):
        rolled = np.roll(axes, -i)
        assert alpha[i] == pytest.approx(lamb_alpha_by_quadrature(*rolled), rel=1e-11)  # tolerance: quad
    diagonal = np.diag(ellipsoid_added_inertia_principal(axes, 1.3))
    volume = 4.0 / 3.0 * np.pi * np.prod(axes)
    np.testing.assert_allclose(diagonal[3:], 1.3 * volume * alpha / (2.0 - alpha), rtol=1e-12)
    if len(set(axes)) == 3:
        for i in range(3):
            order = [i, (i + 1) % 3, (i + 2) % 3]
            expected = lamb_rotation_uncancelled(1.3, np.array(axes)[order], alpha[order])
            assert diagonal[i] == pytest.approx(expected, rel=1e-10)  # tolerance: cancellation in the printed form


def test_sphere_is_half_the_displaced_mass_with_no_rotational_term():
    radius, density = 1.7, 0.9
    diagonal = np.diag(added_inertia(Ellipsoid((radius,) * 3), density).matrix)
    half_mass = 0.5 * density * 4.0 / 3.0 * np.pi * radius**3
    np.testing.assert_allclose(diagonal[3:], half_mass, rtol=1e-14)  # tolerance: round-off
    np.testing.assert_array_equal(diagonal[:3], 0.0)


def test_prolate_spheroid_closed_forms():
    # a > b = c, e^2 = 1 - b^2/a^2 (Lamb § 115; Newman table 4.3)
    a, b = 3.0, 1.0
    e = np.sqrt(1.0 - b * b / (a * a))
    log = np.log((1.0 + e) / (1.0 - e))
    alpha0 = 2.0 * (1.0 - e * e) / e**3 * (0.5 * log - e)
    beta0 = 1.0 / (e * e) - (1.0 - e * e) / (2.0 * e**3) * log
    np.testing.assert_allclose(ellipsoid_coefficients((a, b, b)), [alpha0, beta0, beta0], rtol=1e-13)
    diagonal = np.diag(ellipsoid_added_inertia_principal((a, b, b)))
    volume = 4.0 / 3.0 * np.pi * a * b * b
    transverse_rotation = volume / 5.0 * (b * b - a * a) ** 2 * (alpha0 - beta0) / (
        2.0 * (b * b - a * a) + (b * b + a * a) * (beta0 - alpha0))
    # tolerance: 1e-12 relative
    np.testing.assert_allclose(diagonal, [0.0, transverse_rotation, transverse_rotation,
                                          volume * alpha0 / (2 - alpha0), volume * beta0 / (2 - beta0),
                                          volume * beta0 / (2 - beta0)], rtol=1e-12, atol=1e-15)


def test_oblate_spheroid_closed_forms():
    # a = b > c, e^2 = 1 - c^2/a^2: gamma0 = 2/e^2 (1 - sqrt(1 - e^2) arcsin(e) / e)
    a, c = 2.0, 0.5
    e = np.sqrt(1.0 - c * c / (a * a))
    gamma0 = 2.0 / (e * e) * (1.0 - np.sqrt(1.0 - e * e) * np.arcsin(e) / e)
    alpha0 = 0.5 * (2.0 - gamma0)
    np.testing.assert_allclose(ellipsoid_coefficients((a, a, c)), [alpha0, alpha0, gamma0], rtol=1e-13)
    assert ellipsoid_added_inertia_principal((a, a, c))[2, 2] == 0.0  # no added inertia about the axis


def test_disk_limit_is_exact_and_continuous():
    radius, density = 1.5, 2.0
    disk = np.diag(added_inertia(Ellipsoid((radius, radius, 0.0)), density).matrix)
    # Lamb § 108: m_z = 8/3 rho R^3, I_x = I_y = 16/45 rho R^5; tolerance: round-off
    np.testing.assert_allclose(disk, density * np.array([16 / 45 * radius**5, 16 / 45 * radius**5, 0.0, 0.0, 0.0,
                                                         8 / 3 * radius**3]), rtol=1e-13, atol=1e-15)
    thin = np.diag(ellipsoid_added_inertia_principal((radius, radius, 1e-7 * radius), density))
    # tolerance: thickness effect O(c/R) = 1e-7 relative
    np.testing.assert_allclose(thin, disk, rtol=1e-6, atol=1e-6 * disk.max())


def test_rotation_by_a_permutation_matches_permuted_semi_axes():
    # columns of the rotation are the (a, b, c) axes in body coordinates: a along y, b along z, c along x
    rotation = np.array([[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
    turned = added_inertia(Ellipsoid((1.0, 2.0, 3.0), rotation=rotation)).matrix
    direct = added_inertia(Ellipsoid((3.0, 1.0, 2.0))).matrix
    np.testing.assert_allclose(turned, direct, atol=1e-13)  # tolerance: round-off


def test_rotated_offset_ellipsoid_and_about():
    rotation = Rotation.from_euler("xyz", [0.3, -0.2, 0.5])
    center = np.array([0.3, -0.2, 0.1])
    result = added_inertia(Ellipsoid((2.0, 1.0, 0.5), center, rotation), 1.2)
    principal = ellipsoid_added_inertia_principal((2.0, 1.0, 0.5), 1.2)
    # tolerance: round-off
    np.testing.assert_allclose(result.about(center, rotation.as_matrix()), principal, atol=1e-13)
    np.testing.assert_allclose(result.matrix, transport_spatial(principal, center, rotation.as_matrix()),
                               atol=1e-13)
    assert result.labels == ("omega1", "omega2", "omega3", "v1", "v2", "v3")
    np.testing.assert_allclose(ellipsoid_added_inertia((2.0, 1.0, 0.5), 1.2, center, rotation.as_matrix()),
                               result.matrix, atol=1e-14)
