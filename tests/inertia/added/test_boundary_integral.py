"""The 2D boundary-integral solver against closed forms, literature values and its own convergence.

Independent references: the ellipse's closed form (Lamb § 72), the square's translational added mass from
its Schwarz-Christoffel map and Sedov's formula, literature values (Korotkin 2009, table 2.1; Newman 1977,
table 4.2), the flat-plate limit, and the transport law.
"""


import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from scipy.special import beta

from hydrosleigh.inertia.added import added_inertia, ellipse_added_inertia
from hydrosleigh.inertia.added.boundary_integral import (
    BoundaryIntegralError,
    ConvergenceError,
    boundary_integral_added_inertia,
    discretize,
    kress_log_weights,
    solve_added_inertia,
)
from hydrosleigh.inertia.transport import transport_planar
from hydrosleigh.shapes import (
    Circle,
    Ellipse,
    FourierCurve,
    Naca4,
    Points,
    Polygon,
    SmoothBoundary,
    Superellipse,
    lamina_inertia,
)
from hydrosleigh.shapes.boundary import _placed, _polar

SQUARE = Polygon([(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)])


def relative_error(matrix, reference):
    return float(np.max(np.abs(np.asarray(matrix) - reference)) / np.max(np.abs(reference)))


def square_translational_exact(a=1.0, density=1.0):
    """m11 of the square of side 2a: Sedov's m11 = rho (2 pi |c|^2 - area - 2 pi Re(c c1)) for the exterior map
    z = c zeta + c1 / zeta + ...; for the square c1 = 0 and 2a = c sqrt(2)/2 B(3/4, 1/2) (Schwarz-Christoffel)."""
    c = 2.0 * a / (np.sqrt(2.0) / 2.0 * beta(0.75, 0.5))
    return density * (2.0 * np.pi * c**2 - 4.0 * a**2)


def test_kress_weights_integrate_the_logarithm_exactly():
    # int_0^2pi log(4 sin^2(s/2)) cos(m s) ds = -2 pi / m (m >= 1), 0 for m = 0: exact for |m| < n
    total = 32
    s = 2.0 * np.pi * np.arange(total) / total
    weights = kress_log_weights(total)
    for m in range(0, 16):
        expected = 0.0 if m == 0 else -2.0 * np.pi / m
        assert weights @ np.cos(m * s) == pytest.approx(expected, abs=1e-13)  # tolerance: round-off


@pytest.mark.parametrize("center", [(0.0, 0.0), (0.7, -1.3)])
def test_circle_has_rho_pi_r2_both_ways_and_no_rotational_term(center):
    radius, density = 0.8, 1.7
    result = added_inertia(Circle(radius, center), density, method="boundary-integral")
    about_center = result.about(center)
    expected = density * np.pi * radius**2
    # tolerance: 1e-12 relative (spectral convergence, round-off level)
    np.testing.assert_allclose(np.diag(about_center)[1:], [expected, expected], rtol=1e-12)
    assert abs(about_center[0, 0]) < 1e-12 * expected
    assert np.max(np.abs(about_center - np.diag(np.diag(about_center)))) < 1e-12 * expected
    closed = added_inertia(Circle(radius, center), density)
    assert closed.method == "closed-form"
    assert relative_error(result.matrix, closed.matrix) < 1e-12


ELLIPSE_CASES = [
    ((2.0, 1.0), (0.0, 0.0), 0.0),
    ((2.0, 1.0), (0.0, 0.0), 0.6),  # rotated
    ((3.0, 0.5), (0.4, -0.2), 0.0),  # off-centre
    ((1.5, 1.0), (-0.9, 1.4), -2.3),  # rotated and off-centre
    ((1.0, 2.0), (0.3, 0.3), 1.0),  # second semi-axis the larger
]


@pytest.mark.parametrize(("semi_axes", "center", "orientation"), ELLIPSE_CASES)
def test_every_ellipse_entry_matches_the_closed_form(semi_axes, center, orientation):
    density = 1.3
    numeric = added_inertia(Ellipse(semi_axes, center, orientation), density, method="boundary-integral")
    closed = ellipse_added_inertia(semi_axes, density, center, orientation)
    # tolerance: every entry within 1e-10 of the largest entry (the accuracy target)
    assert np.max(np.abs(numeric.matrix - closed)) < 1e-10 * np.max(np.abs(closed))


def test_the_rotational_entry_is_rho_pi_over_8_not_the_papers_over_4():
    """Verdict on eq. (15) of the reference paper (Fedorov & Garcia-Naranjo 2010): its
    rho pi (A^2-B^2)^2/4 is twice too large; the paper's translational and coupling entries M, N, Z are right."""
    a, b, theta, density = 2.0, 1.0, 0.6, 1.0
    numeric = added_inertia(Ellipse((a, b), orientation=-theta), density, method="boundary-integral").matrix
    lamb = density * np.pi * (a**2 - b**2) ** 2 / 8.0
    paper = density * np.pi * (a**2 - b**2) ** 2 / 4.0
    assert numeric[0, 0] == pytest.approx(lamb, rel=1e-12)  # tolerance: spectral accuracy
    assert numeric[0, 0] / paper == pytest.approx(0.5, rel=1e-12)
    paper_m = density * np.pi * (b**2 * np.cos(theta) ** 2 + a**2 * np.sin(theta) ** 2)
    paper_n = density * np.pi * (a**2 * np.cos(theta) ** 2 + b**2 * np.sin(theta) ** 2)
    paper_z = density * np.pi * (a**2 - b**2) / 2.0 * np.sin(2.0 * theta)
    np.testing.assert_allclose([numeric[1, 1], numeric[2, 2], numeric[1, 2]], [paper_m, paper_n, paper_z],
                               rtol=1e-12)  # tolerance: spectral accuracy


def test_ellipse_reaches_1e_10_with_the_default_nodes():
    """Accuracy only: the time it takes is measured in benchmarks/bench_added_inertia.py, not asserted here."""
    shape, reference = Ellipse((2.0, 1.0), (0.3, -0.5), 0.7), ellipse_added_inertia((2.0, 1.0), 1.0, (0.3, -0.5),
                                                                                     0.7)
    result = added_inertia(shape, method="boundary-integral")
    assert relative_error(result.matrix, reference) < 1e-10  # tolerance: the target


def test_flat_plate_limit():
    # a thin ellipse B = A/100 tends to the plate of length 2A: rho pi A^2 normal, 0 tangential, rho pi A^4/8
    a, b = 1.0, 0.01
    numeric = added_inertia(Ellipse((a, b)), method="boundary-integral", nodes=2048).matrix
    plate = added_inertia(Ellipse((a, 0.0))).matrix
    np.testing.assert_allclose(np.diag(plate), [np.pi * a**4 / 8.0, 0.0, np.pi * a**2], atol=1e-15)
    # tolerance: the thin ellipse differs from the plate by O(B/A)^2 relative, i.e. 2e-4 of the largest entry
    assert relative_error(numeric, plate) < 2.1e-4
    assert relative_error(numeric, ellipse_added_inertia((a, b))) < 1e-10  # and matches its own closed form


def test_square_against_schwarz_christoffel_and_the_literature():
    result = added_inertia(SQUARE, method="boundary-integral")
    exact = square_translational_exact()
    # tolerance: 1e-9 relative against the exact Schwarz-Christoffel value 4.7537584609...
    np.testing.assert_allclose(np.diag(result.matrix)[1:], [exact, exact], rtol=1e-9)
    # tolerance: the literature's three decimals (m11 ~ 4.754 rho a^2, m66 ~ 0.725 rho a^4)
    assert result.matrix[1, 1] == pytest.approx(4.754, abs=5e-4)
    assert result.matrix[0, 0] == pytest.approx(0.725, abs=5e-4)
    # tolerance: 1e-9 relative against a finer solve (the rotational value is 0.72457573911)
    finer = added_inertia(SQUARE, method="boundary-integral", nodes=2048).matrix
    assert result.matrix[0, 0] == pytest.approx(finer[0, 0], rel=1e-9)
    assert result.matrix[0, 0] == pytest.approx(0.72457573911, rel=1e-10)


def test_square_scales_with_side_and_density():
    a, density = 2.5, 0.4
    square = Polygon([(-a, -a), (a, -a), (a, a), (-a, a)])
    result = added_inertia(square, density).matrix
    unit = added_inertia(SQUARE).matrix
    # tolerance: 1e-8 relative (both solves converged to ~1e-10)
    np.testing.assert_allclose(np.diag(result), density * np.diag(unit) * [a**4, a**2, a**2], rtol=1e-8)


@pytest.mark.parametrize("shape", [
    FourierCurve((1.0, 0.2, 0.1), (0.0, 0.15)),
    Polygon([(0.0, 0.0), (2.0, 0.0), (2.5, 1.0), (0.3, 1.4)]),
])
def test_translation_and_rotation_invariance_and_the_transport_law(shape):
    shift, angle = np.array([1.3, -0.7]), 0.9
    turn = np.array([[np.cos(angle), -np.sin(angle)], [np.sin(angle), np.cos(angle)]])
    if isinstance(shape, Polygon):
        moved = Polygon(np.array(shape.vertices) @ turn.T + shift)
    else:
        moved = FourierCurve(shape.cosine, shape.sine, tuple(shift), angle)
    original = added_inertia(shape).matrix
    result = added_inertia(moved)
    # the moved body seen from the moved origin in the moved axes is the original body
    tolerance = 1e-10 if isinstance(shape, FourierCurve) else 1e-8  # smooth: spectral; corners: ~1e-10 + rtol
    assert relative_error(result.about(shift, angle), original) < tolerance
    # and the transport law I_P = T^T I_O T takes the original (known about `shift`, axes at `angle`) to P
    assert relative_error(transport_planar(original, shift, angle), result.matrix) < tolerance


def test_about_round_trip():
    result = added_inertia(Ellipse((2.0, 1.0), (0.5, 0.2), 0.3))
    point = np.array([-1.0, 2.0])
    there = result.about(point)
    # tolerance: round-off
    np.testing.assert_allclose(transport_planar(there, point), result.matrix, atol=1e-12)
    np.testing.assert_allclose(result.about((0.0, 0.0)), result.matrix, atol=1e-14)


def _errors(shape, reference, counts, grading=8):
    return np.array([relative_error(solve_added_inertia(discretize(shape.boundary(), n, grading)), reference)
                     for n in counts])


def test_smooth_convergence_is_geometric_at_the_predicted_rate():
    # for the ellipse the trapezoidal error decays like q^N, q = (A - B)/(A + B) (the ellipse's image under
    # the Joukowski map lies inside the annulus of analyticity); measured 0.34 per node for A/B = 2
    semi_axes = (2.0, 1.0)
    counts = np.array([8, 12, 16, 20, 24])
    errors = _errors(Ellipse(semi_axes), ellipse_added_inertia(semi_axes), counts)
    rate = np.exp(np.polyfit(counts, np.log(errors), 1)[0])
    assert rate == pytest.approx(1.0 / 3.0, rel=0.1)  # tolerance: 10% on the measured rate


@pytest.mark.parametrize(("grading", "minimum_order"), [(3, 3.8), (4, 4.5), (8, 8.0)])
def test_corner_convergence_order_on_the_square(grading, minimum_order):
    # measured orders (N = 128..1024): p = 3 -> 4.0, p = 4 -> 5.0, p = 8 -> 10 or more
    counts = np.array([128, 256, 512])
    errors = np.array([abs(solve_added_inertia(discretize(SQUARE.boundary(), n, grading))[1, 1]
                           - square_translational_exact()) for n in counts])
    order = -np.polyfit(np.log(counts), np.log(errors), 1)[0]
    assert order > minimum_order  # tolerance: the measured order less a margin


@pytest.mark.slow
def test_naca_foil_converges_with_the_graded_mesh():
    # the sharp trailing edge and the thin section need ~2000 nodes for 1e-7; measured successive changes
    # 1.9e-3 (512), 1.9e-5 (1024), 7e-8 (2048)
    foil = Naca4("0012")
    coarse, medium, fine = (solve_added_inertia(discretize(foil.boundary(), n)) for n in (512, 1024, 2048))
    assert relative_error(medium, fine) < 1e-4  # tolerance: measured 1.9e-5
    assert relative_error(coarse, fine) / relative_error(medium, fine) > 30.0  # order > 5 at these N
    # a symmetric foil along E1: no coupling between v1 and (omega, v2); rotation about mid-chord
    assert abs(fine[0, 1]) < 1e-8 and abs(fine[1, 2]) < 1e-8


def test_naca_foil_default_run():
    foil = Naca4("2412", chord=2.0, center=(0.3, 0.1), orientation=0.4)
    result = added_inertia(foil)
    assert result.method == "boundary-integral" and result.error_estimate < 1e-6  # default rtol for corners
    assert np.all(np.linalg.eigvalsh(result.matrix) > 0.0)
    # tolerance: thin foil normal added mass close to the flat plate's rho pi (c/2)^2 (within 15%)
    normal = result.about((0.3, 0.1), 0.4)[2, 2]
    assert normal == pytest.approx(np.pi, rel=0.15)


def test_superellipse_with_exponent_2_is_the_ellipse_and_spectral_for_even_exponents():
    lame = added_inertia(Superellipse((2.0, 1.0), 2.0, (0.1, 0.2), 0.3)).matrix
    # tolerance: spectral accuracy
    assert relative_error(lame, ellipse_added_inertia((2.0, 1.0), 1.0, (0.1, 0.2), 0.3)) < 1e-10
    quartic = added_inertia(Superellipse((1.0, 0.5), 4.0))
    assert quartic.error_estimate < 1e-12 and quartic.nodes <= 256


def test_points_spline_through_an_ellipse_approaches_the_ellipse():
    t = np.linspace(0.0, 2.0 * np.pi, 80, endpoint=False)
    spline = Points(np.column_stack([2.0 * np.cos(t), np.sin(t)]))
    # tolerance: the cubic spline through 80 points differs from the ellipse by ~1e-5 relative
    assert relative_error(added_inertia(spline).matrix, ellipse_added_inertia((2.0, 1.0))) < 1e-4


def test_clockwise_polygon_gives_the_same_tensor():
    vertices = [(0.0, 0.0), (2.0, 0.0), (2.5, 1.0), (0.3, 1.4)]
    ccw, cw = added_inertia(Polygon(vertices)).matrix, added_inertia(Polygon(vertices[::-1])).matrix
    assert relative_error(cw, ccw) < 1e-13  # tolerance: identical after normalisation


def test_density_scales_linearly_and_tensor_is_positive_definite():
    shape = Polygon([(0.0, 0.0), (2.0, 0.0), (1.0, 1.5)])
    one, three = added_inertia(shape, 1.0).matrix, added_inertia(shape, 3.0).matrix
    np.testing.assert_allclose(three, 3.0 * one, rtol=1e-14)  # tolerance: round-off
    assert np.all(np.linalg.eigvalsh(one) > 0.0)
    np.testing.assert_array_equal(one, one.T)


def test_fixed_node_count_and_bad_arguments():
    boundary = Ellipse((2.0, 1.0)).boundary()
    result = boundary_integral_added_inertia(boundary, nodes=64)
    assert result.nodes == 64 and result.error_estimate < 1e-13
    with pytest.raises(ValueError, match="nodes"):
        boundary_integral_added_inertia(boundary, nodes=15)
    with pytest.raises(ValueError, match="boundary"):
        boundary_integral_added_inertia("not a boundary")


def test_unconverged_refinement_raises_by_default_and_warns_only_when_asked():
    with pytest.raises(ConvergenceError, match="max_nodes"):
        boundary_integral_added_inertia(Ellipse((1.0, 0.02)).boundary(), max_nodes=128)
    with pytest.warns(RuntimeWarning, match="max_nodes"):
        result = boundary_integral_added_inertia(Ellipse((1.0, 0.02)).boundary(), max_nodes=128,
                                                 on_unconverged="warn")
    assert not result.converged


@settings(max_examples=25, deadline=None)
@given(st.floats(0.3, 3.0), st.floats(0.3, 3.0), st.floats(-2.0, 2.0), st.floats(-2.0, 2.0),
       st.floats(-np.pi, np.pi), st.floats(0.1, 10.0))
def test_random_ellipses_match_the_closed_form(a, b, x, y, orientation, density):
    numeric = added_inertia(Ellipse((a, b), (x, y), orientation), density, method="boundary-integral").matrix
    closed = ellipse_added_inertia((a, b), density, (x, y), orientation)
    assert relative_error(numeric, closed) < 1e-10  # tolerance: the solver's 1e-12 target, with margin


@settings(max_examples=10, deadline=None)
@given(st.lists(st.floats(0.0, 2.0 * np.pi), min_size=3, max_size=7, unique=True), st.floats(-1.0, 1.0))
def test_random_inscribed_polygons_obey_kelvins_minimum_energy_bound(angles, shift):
    angles = np.sort(np.array(angles))
    gaps = np.diff(np.concatenate([angles, [angles[0] + 2.0 * np.pi]]))
    assume(np.min(gaps) > 0.3)  # well-separated vertices
    # and no corner sharper than 20 degrees (interior angle pi - (g_{i-1} + g_i) / 2): 256 nodes do not resolve
    # a sharper one, and the solver says so (measured on 300 random inscribed polygons: the estimated error at
    # 256 nodes is <= 5e-3 from 20 degrees, 0.05-4 below 15; a 10-degree triangle needs 4096 nodes for 1e-6)
    assume(np.min(np.pi - 0.5 * (gaps + np.roll(gaps, 1))) >= np.radians(20.0))
    vertices = np.column_stack([np.cos(angles), np.sin(angles)]) + shift
    ccw = added_inertia(Polygon(vertices), nodes=256)
    cw = added_inertia(Polygon(vertices[::-1]), nodes=256)
    assert np.all(np.linalg.eigvalsh(ccw.matrix) > 0.0)
    assert relative_error(cw.matrix, ccw.matrix) < 1e-12  # tolerance: the same polygon after normalisation
    # Kelvin's minimum-energy theorem (Lamb § 45): the virtual mass m_dd + rho A grows with the body, so a
    # polygon inscribed in the unit circle stays below the circle's 2 rho pi in every direction
    translational = ccw.about((shift, shift))[1:, 1:] + lamina_inertia(Polygon(vertices)).area * np.eye(2)
    assert np.all(np.linalg.eigvalsh(translational) < 2.0 * np.pi)


@pytest.mark.parametrize(("aspect", "coefficient"), [
    (5.0, 1.21), (2.0, 1.36), (0.5, 1.70), (0.2, 1.98),
    pytest.param(10.0, 1.14, marks=pytest.mark.slow), pytest.param(0.1, 2.23, marks=pytest.mark.slow),
])
def test_rectangles_against_the_literature_table(aspect, coefficient):
    # Newman (1977) table 4.2: m = C rho pi a^2 for a rectangle of half-width a across the motion and
    # half-length b = a / aspect along it; tolerance 0.01 on C (the table's rounding and its sources)
    half_length = 1.0 / aspect
    rectangle = Polygon([(-half_length, -1.0), (half_length, -1.0), (half_length, 1.0), (-half_length, 1.0)])
    assert added_inertia(rectangle).matrix[1, 1] / np.pi == pytest.approx(coefficient, abs=0.01)


def test_l_shape_is_symmetric_about_its_diagonal():
    # reflection in y = x swaps v1 and v2 and reverses the rotation: m11 = m22, m_omega1 = -m_omega2
    l_shape = added_inertia(Polygon([(0, 0), (2, 0), (2, 1), (1, 1), (1, 2), (0, 2)])).matrix
    assert l_shape[1, 1] == pytest.approx(l_shape[2, 2], rel=1e-8)  # tolerance: corner-solver accuracy
    assert l_shape[0, 1] == pytest.approx(-l_shape[0, 2], rel=1e-8)


def test_translations_of_a_conformal_image_match_sedovs_formula():
    # the exterior of |zeta| = 1 mapped by z = c zeta + sum a_k zeta^-k (univalent: sum k |a_k| < c) has
    # m11 = rho (2 pi c^2 - A - 2 pi Re(c a1)), m22 = rho (2 pi c^2 - A + 2 pi Re(c a1)),
    # m12 = -2 pi rho Im(c a1), A = pi (c^2 - sum k |a_k|^2) (Sedov 1965, ch. 1; Korotkin 2009, § 1.5)
    c, coefficients = 1.0, {1: 0.2 + 0.1j, 2: 0.1, 3: -0.05j}

    def evaluate(t):
        e = np.exp(1j * t)
        terms = [(k, a * e ** (-k)) for k, a in coefficients.items()]
        return (c * e + sum(v for _, v in terms), 1j * c * e - sum(1j * k * v for k, v in terms),
                -c * e - sum(k * k * v for k, v in terms))

    matrix = boundary_integral_added_inertia(SmoothBoundary(evaluate)).matrix
    area = np.pi * (c * c - sum(k * abs(a) ** 2 for k, a in coefficients.items()))
    a1 = coefficients[1]
    expected = [2 * np.pi * c * c - area - 2 * np.pi * (c * a1).real, 2 * np.pi * c * c - area + 2 * np.pi * (
        c * a1).real, -2 * np.pi * (c * a1).imag]
    # tolerance: spectral accuracy (measured 1e-15)
    np.testing.assert_allclose([matrix[1, 1], matrix[2, 2], matrix[1, 2]], expected, rtol=1e-12)


def test_superellipse_with_an_odd_exponent_converges_fast_on_graded_arcs():
    # |cos t|^3 is not smooth at the axis points: one periodic parametrisation converges like N^-3 (4e-9 at
    # 2048 nodes), four graded arcs reach ~1e-12 by 256 nodes
    shape = Superellipse((1.0, 0.5), 3.0, (0.2, 0.1), 0.3)
    result = added_inertia(shape)
    assert result.nodes <= 512 and result.error_estimate < 1e-6
    periodic = SmoothBoundary(_placed(_polar(shape._radius), shape.center, shape.orientation), smoothness=3)
    uniform = boundary_integral_added_inertia(periodic, nodes=2048).matrix
    assert relative_error(result.matrix, uniform) < 1e-7  # tolerance: the uniform solve's own error, 4e-9


def test_a_fixed_node_solve_that_gives_a_negative_mass_is_refused():
    # found by the Kelvin-bound property test: this obtuse triangle's double-layer system is nearly
    # singular at exactly 256 nodes (smallest singular value 5e-6 against 1e-2 at 248 or 264 nodes), and the
    # solve gave eigenvalue -1.07 with an error estimate of 0.85, which the estimate-scaled check let through
    angles = np.array([0.0, 1.0, 1.65625])
    triangle = Polygon(np.column_stack([np.cos(angles), np.sin(angles)]))
    with pytest.raises(BoundaryIntegralError, match="not positive semidefinite"):
        added_inertia(triangle, nodes=256)
    converged = added_inertia(triangle)  # the refinement does not meet that count: converged and definite
    assert np.all(np.linalg.eigvalsh(converged.matrix) > 0.0) and converged.error_estimate < 1e-6
