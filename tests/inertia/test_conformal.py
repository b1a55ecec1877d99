"""The exterior conformal map, conformal centre and capacity against closed forms and independent solves.

References: the ellipse and Joukowski maps (closed forms, derived in the docstrings below), the square's
Schwarz-Christoffel map ``z' = C (1 - w^-4)^(1/2)`` (capacity ``C = 2a / (sqrt(2)/2 B(3/4, 1/2))`` for the
side ``2a``, expansion ``C (w + w^-3 / 6 + ...)``), Sedov's added-mass formula (an independent Neumann
solve), the shapes' symmetries, and the covariance of the map under moving, turning and scaling.
"""

import numpy as np
import pytest
from scipy.special import beta

from hydrosleigh.errors import HydrosleighError
from hydrosleigh.inertia.added import added_inertia
from hydrosleigh.inertia.conformal import (
    ExteriorMap,
    capacity,
    conformal_center,
    ellipse_exterior_map,
    exterior_map,
)
from hydrosleigh.shapes import Circle, Ellipse, FourierCurve, Naca4, Polygon, SmoothBoundary, lamina_inertia

JOUKOWSKI = (-0.1 + 0.05j, 1.0, 1.15)  # circle centre zeta0, lambda, radius R: |zeta0 +- lambda| < R, smooth


def joukowski_boundary(zeta0, lam, radius, shift=0.0):
    """z = zeta + lambda^2 / zeta on the circle zeta = zeta0 + R e^{it}: an analytic profile whose exterior
    map is f(w) = zeta0 + R w + lambda^2 / (zeta0 + R w), i.e. C = R, c0 = zeta0 and, expanding in 1/w,
    c_k = (lambda^2 / R) (-zeta0 / R)^(k-1)."""

    def evaluate(t):
        w = np.exp(1j * t)
        zeta = zeta0 + radius * w
        dzeta, d2zeta = 1j * radius * w, -radius * w
        return (shift + zeta + lam**2 / zeta, dzeta * (1.0 - lam**2 / zeta**2),
                d2zeta * (1.0 - lam**2 / zeta**2) + 2.0 * lam**2 * dzeta**2 / zeta**3)

    return SmoothBoundary(evaluate)


def test_ellipse_closed_form_and_the_numerical_solve_agree():
    shape = Ellipse((2.0, 0.7), (0.3, -0.4), 0.5)
    exact = ellipse_exterior_map(shape.semi_axes, shape.center, shape.orientation)
    assert exact.C == 1.35 and exact.c0 == 0.3 - 0.4j
    assert exact.coefficients[0] == pytest.approx(np.exp(1j) * 0.65, abs=1e-15)
    numeric = exterior_map(shape.boundary(), terms=4)  # the boundary, not the shape: no closed form
    # tolerance: the 1e-10 target on smooth shapes (measured 3e-16)
    assert abs(numeric.C - exact.C) < 1e-10 and abs(numeric.c0 - exact.c0) < 1e-10
    np.testing.assert_allclose(numeric.coefficients, [exact.coefficients[0], 0.0, 0.0, 0.0], atol=1e-10)
    assert exterior_map(shape).nodes is None  # the shape itself takes the closed form


def test_circle_and_the_paper_ellipse_have_their_centre_as_conformal_centre():
    np.testing.assert_array_equal(conformal_center(Circle(0.8, (0.4, -1.0))), [0.4, -1.0])
    assert capacity(Circle(0.8)) == 0.8
    # the reference paper's ellipse sleigh: the ellipse's centre (body coordinates), exactly
    np.testing.assert_array_equal(conformal_center(Ellipse((2.0, 1.0), (-0.5, 0.25), 0.3)), [-0.5, 0.25])


def test_joukowski_profile_coefficients():
    zeta0, lam, radius = JOUKOWSKI
    result = exterior_map(joukowski_boundary(zeta0, lam, radius), terms=8)
    expected = [(lam**2 / radius) * (-zeta0 / radius) ** (k - 1) for k in range(1, 9)]
    # tolerance: 1e-10 (measured 6e-16)
    assert abs(result.C - radius) < 1e-10 and abs(result.c0 - zeta0) < 1e-10
    np.testing.assert_allclose(result.coefficients, expected, atol=1e-10)
    assert result.error_estimate < 1e-12


def test_the_map_reproduces_the_boundary_and_inverts():
    zeta0, lam, radius = JOUKOWSKI
    boundary = joukowski_boundary(zeta0, lam, radius)
    result = exterior_map(boundary, terms=60)
    t = np.linspace(0.0, 2.0 * np.pi, 200, endpoint=False)
    exact_map = zeta0 + radius * np.exp(1j * t) + lam**2 / (zeta0 + radius * np.exp(1j * t))
    # on |w| = 1 the truncated series converges like |zeta0 / R|^60 (tolerance 1e-10)
    assert np.max(np.abs(result(np.exp(1j * t)) - exact_map)) < 1e-10
    w = np.concatenate([1.5 * np.exp(1j * t[:20]), 3.0 * np.exp(1j * t[20:40])])
    np.testing.assert_allclose(result.inverse(result(w)), w, atol=1e-12)  # tolerance: Newton to 1e-13
    with pytest.raises(HydrosleighError, match="outside the profile"):
        result.inverse(np.array([zeta0]))


def test_square_against_schwarz_christoffel():
    square = Polygon([(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)])
    result = exterior_map(square, terms=4, rtol=1e-9)
    c = 2.0 / (np.sqrt(2.0) / 2.0 * beta(0.75, 0.5))
    # vertices at 45 degrees turn the SC coefficient C/6 of w^-3 by e^{4 i pi/4} = -1
    # tolerance: 1e-9 relative (graded corners, algebraic convergence; measured 2e-13 on C)
    assert result.C == pytest.approx(c, rel=1e-9)
    np.testing.assert_allclose(result.coefficients, [0.0, 0.0, -c / 6.0, 0.0], atol=1e-9)
    assert abs(result.c0) < 1e-12


def test_sedov_formula_links_the_map_to_the_added_mass():
    # m11 = rho (2 pi C^2 - A - 2 pi Re(C c1)), m22 = rho (2 pi C^2 - A + 2 pi Re(C c1)),
    # m12 = -2 pi rho Im(C c1) about any point (Sedov 1965, ch. 1): a Neumann solve against the single layer
    shape = FourierCurve((1.0, 0.15, 0.1, 0.05), (0.1, -0.08), center=(0.2, -0.3), orientation=0.4)
    result = exterior_map(shape, terms=1)
    area = lamina_inertia(shape).area
    product = result.C * result.coefficients[0]
    sedov = [2 * np.pi * result.C**2 - area - 2 * np.pi * product.real,
             2 * np.pi * result.C**2 - area + 2 * np.pi * product.real, -2 * np.pi * product.imag]
    tensor = added_inertia(shape).matrix
    # tolerance: 1e-10 relative (both solves spectral)
    np.testing.assert_allclose([tensor[1, 1], tensor[2, 2], tensor[1, 2]], sedov, rtol=1e-10, atol=1e-10)


@pytest.mark.parametrize("orientation", [0.7])
def test_a_symmetric_foil_has_its_conformal_centre_on_the_chord(orientation):
    center = np.array([0.3, -0.2])
    foil = Naca4("0012", chord=2.0, center=tuple(center), orientation=orientation)
    c0 = conformal_center(foil, rtol=1e-8)
    along = np.array([np.cos(orientation), np.sin(orientation)])
    offset = c0 - center
    # tolerance: 1e-9 of the chord (the trailing edge converges algebraically)
    assert abs(offset[0] * along[1] - offset[1] * along[0]) < 2e-9
    assert -0.1 < offset @ along < 0.0  # slightly ahead of mid-chord, towards the blunt leading edge


def test_symmetric_polygons_have_their_conformal_centre_on_the_axis():
    trapezoid = Polygon([(-2.0, 0.0), (2.0, 0.0), (1.0, 1.5), (-1.0, 1.5)])
    assert abs(conformal_center(trapezoid)[0]) < 1e-9  # tolerance: the default rtol for corners, 1e-8
    l_shape = conformal_center(Polygon([(0, 0), (2, 0), (2, 1), (1, 1), (1, 2), (0, 2)]))
    assert l_shape[0] == pytest.approx(l_shape[1], abs=1e-8)
    # a fine polygon (1000 vertices on an ellipse, second order): its centre, C and c1 near the ellipse's
    t = np.linspace(0.0, 2.0 * np.pi, 1000, endpoint=False)
    fine = exterior_map(Polygon(np.column_stack([2.0 * np.cos(t) + 0.3, np.sin(t) - 0.2])), terms=1)
    assert abs(fine.c0 - (0.3 - 0.2j)) < 1e-6  # tolerance: the default rtol 1e-6 (symmetric: measured 1e-16)
    # tolerance: the inscribed polygon lies inside the ellipse by up to pi^2 / (2 n^2) = 5e-6 of its size
    assert fine.C == pytest.approx(1.5, rel=2e-5) and fine.coefficients[0] == pytest.approx(0.5, rel=2e-5)


def test_translation_rotation_and_scaling_covariance():
    cosine, sine = (1.0, 0.2, 0.1), (0.0, 0.15)
    base = exterior_map(FourierCurve(cosine, sine), terms=5)
    shift, angle, size = 1.3 - 0.7j, 0.9, 1e-30
    moved = exterior_map(FourierCurve(cosine, sine, (shift.real, shift.imag), angle), terms=5)
    # z -> e^{i a} z + b: C unchanged, c0 -> e^{i a} c0 + b, c_k -> e^{i (k+1) a} c_k (tolerance 1e-10)
    assert moved.C == pytest.approx(base.C, rel=1e-12)
    assert abs(moved.c0 - (np.exp(1j * angle) * base.c0 + shift)) < 1e-10
    k = np.arange(1, 6)
    np.testing.assert_allclose(moved.coefficients, np.exp(1j * (k + 1) * angle) * base.coefficients, atol=1e-10)
    scaled = exterior_map(FourierCurve(tuple(size * np.array(cosine)), tuple(size * np.array(sine))), terms=5)
    assert scaled.C == pytest.approx(size * base.C, rel=1e-12)
    np.testing.assert_allclose(scaled.coefficients / size, base.coefficients, atol=1e-12)


def test_bad_arguments():
    with pytest.raises(HydrosleighError, match="terms must be an integer from 0 to 256"):
        exterior_map(Circle(1.0), terms=300)
    with pytest.raises(HydrosleighError, match="rtol"):
        exterior_map(Circle(1.0), rtol=0.0)
    with pytest.raises(HydrosleighError, match="shape must be a planar shape"):
        conformal_center("circle")
    with pytest.raises(HydrosleighError, match="finite"):
        ExteriorMap(float("nan"), 0.0, np.zeros(1))
