"""Polygons with many vertices: regular n-gons against their exact added mass, collinear vertices, scale
covariance, and loud failures instead of silent wrong tensors (issue 10, item 1).

Independent reference: the exterior Schwarz-Christoffel map of the regular n-gon of circumradius R,
``z'(w) = C (1 - w^-n)^(2/n)``, whose expansion ``z = C (w + 2 w^(1-n) / (n (n - 1)) + ...)`` has no
``1/w`` term, so Sedov's formula (Sedov, *Two-Dimensional Problems in Hydrodynamics and Aerodynamics*,
1965, ch. 1; Korotkin, *Added Masses of Ship Structures*, 2009, § 1.5) gives the translational added mass
``m = rho (2 pi C^2 - A)`` with ``A = n R^2 sin(2 pi / n) / 2`` and
``C = R Gamma(1 + 1/n) / (Gamma(1 - 1/n) Gamma(1 + 2/n))`` (``R = |z(1)|``, integrating ``z'`` from
infinity; for the square this is the ``C`` of ``test_boundary_integral.py``). As ``n`` grows it tends to
the circle's ``rho pi R^2``.
"""

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from scipy.special import gamma

from hydrosleigh.errors import HydrosleighError, ShapeError
from hydrosleigh.inertia.added import added_inertia
from hydrosleigh.inertia.added.boundary_integral import (
    BoundaryIntegralError,
    ConvergenceError,
    _checked,
    _prepare,
)
from hydrosleigh.inertia.added.polygon import polygon_outline
from hydrosleigh.shapes import Ellipse, Polygon


def regular_polygon(n, radius=1.0, center=(0.0, 0.0), phase=0.0):
    angles = phase + 2.0 * np.pi * np.arange(n) / n
    return np.column_stack([radius * np.cos(angles), radius * np.sin(angles)]) + np.asarray(center)


def regular_polygon_added_mass(n, radius=1.0):
    capacity = radius * gamma(1.0 + 1.0 / n) / (gamma(1.0 - 1.0 / n) * gamma(1.0 + 2.0 / n))
    return 2.0 * np.pi * capacity**2 - 0.5 * n * radius**2 * np.sin(2.0 * np.pi / n)


def test_the_schwarz_christoffel_reference_reproduces_the_square():
    # the square of side 2 has circumradius sqrt 2 and m = 4.7537584609... (test_boundary_integral.py)
    assert regular_polygon_added_mass(4, np.sqrt(2.0)) == pytest.approx(4.75375846, rel=1e-8)


@pytest.mark.parametrize("n", [5, 300, 2000])
def test_regular_polygons_match_their_exact_added_mass_and_tend_to_the_circle(n):
    radius, center = 1.3, (0.4, -0.2)
    result = added_inertia(Polygon(regular_polygon(n, radius, center, phase=0.1)))
    exact = regular_polygon_added_mass(n, radius)
    about_center = result.about(center)
    assert result.error_estimate <= 1e-6
    # tolerance: the solver's own error estimate (measured errors are 0.01 to 0.5 of it)
    np.testing.assert_allclose(np.diag(about_center)[1:], exact, rtol=result.error_estimate, atol=0.0)
    # symmetry of the n-gon about its centre: no coupling (tolerance: the estimate, relative to m)
    assert np.max(np.abs(about_center[[0, 0, 1], [1, 2, 2]])) <= result.error_estimate * exact
    # convergence to the circle: within the polygon's own distance from it plus the solver's error
    circle = np.pi * radius**2
    assert abs(about_center[1, 1] - circle) <= abs(exact - circle) + result.error_estimate * exact
    assert np.all(np.linalg.eigvalsh(result.matrix) > 0.0)


def test_fine_polygons_are_fast_and_coarse_ones_are_graded():
    fine = added_inertia(Polygon(regular_polygon(2000)))
    assert fine.nodes <= 512  # a 2000-gon is smooth on the scale of the nodes: a few hundred suffice
    few = polygon_outline(regular_polygon(12))
    assert few.corners.size == 12  # few vertices: every one is graded
    many = polygon_outline(regular_polygon(300))
    assert many.corners.size == 0  # 1.2 degrees of turning: ungraded


def rectangle_with_collinear_vertices(per_side, half=(2.0, 0.7), shift=(0.3, -0.1)):
    a, b = half
    corners = np.array([(-a, -b), (a, -b), (a, b), (-a, b)]) + np.asarray(shift)
    steps = np.linspace(0.0, 1.0, per_side + 1)[:-1]
    return np.concatenate([corners[k] + np.outer(steps, corners[(k + 1) % 4] - corners[k]) for k in range(4)])


@pytest.mark.parametrize("per_side", [2, 48, 500])
def test_collinear_vertices_change_nothing(per_side):
    plain = added_inertia(Polygon(rectangle_with_collinear_vertices(1)), nodes=256).matrix
    dense = added_inertia(Polygon(rectangle_with_collinear_vertices(per_side)), nodes=256)
    # tolerance: the same polygon after merging, to round-off
    assert np.max(np.abs(dense.matrix - plain)) <= 1e-12 * np.max(np.abs(plain))
    assert polygon_outline(rectangle_with_collinear_vertices(per_side)).vertices.size == 4


def test_a_polygon_with_too_many_sharp_corners_fails_loudly():
    rng = np.random.default_rng(1)
    angles = np.sort(rng.uniform(0.0, 2.0 * np.pi, 400))
    radii = 1.0 + 0.3 * rng.uniform(size=400)
    jagged = Polygon(np.column_stack([radii * np.cos(angles), radii * np.sin(angles)]))
    with pytest.raises(BoundaryIntegralError, match="max_nodes=2048 is too small.*graded corners"):
        added_inertia(jagged)


def test_an_unconverged_solve_raises_instead_of_warning():
    with pytest.raises(ConvergenceError, match="max_nodes=128.*rtol"):
        added_inertia(Ellipse((1.0, 0.02)), method="boundary-integral", max_nodes=128)


@pytest.mark.parametrize(("options", "message"), [
    ({"nodes": 10**9}, "nodes must be at most 16384 .*GiB"),
    ({"max_nodes": 10**7}, "max_nodes must be at most 16384"),
    ({"nodes": 64.0}, "nodes must be an integer"),
    ({"nodes": 62}, "nodes must be an even number >= 64"),
    ({"rtol": -1e-3}, "rtol must be in"),
    ({"rtol": float("nan")}, "rtol must be in"),
])
def test_bad_solver_arguments_name_the_argument(options, message):
    with pytest.raises(HydrosleighError, match=message):
        added_inertia(Polygon(regular_polygon(200)), method="boundary-integral", **options)


@pytest.mark.parametrize("tensor", [np.diag([1.0, -0.1, 1.0]), np.diag([1.0, np.nan, 1.0]), np.zeros((3, 3))])
def test_a_non_finite_or_indefinite_tensor_is_never_returned(tensor):
    curve = _prepare(polygon_outline(regular_polygon(5)), 8)
    with pytest.raises(BoundaryIntegralError, match="non-finite|not positive semidefinite"):
        _checked(tensor, 1e-8, curve)


def test_sizes_whose_tensor_float64_cannot_hold_raise():
    with pytest.raises(BoundaryIntegralError, match="too small"):
        added_inertia(Polygon(regular_polygon(5, radius=1e-100)))


@st.composite
def outlines(draw):
    """Star-shaped outlines: a few vertices (all corners) or a dense sampling of a smooth random curve (an
    image contour), with runs of collinear vertices inserted on some edges."""
    dense = draw(st.booleans())
    n = draw(st.integers(200, 1500) if dense else st.integers(3, 12))
    seed = draw(st.integers(0, 2**32 - 1))
    rng = np.random.default_rng(seed)
    angles = 2.0 * np.pi * (np.arange(n) + (0.0 if dense else rng.uniform(-0.3, 0.3, n))) / n
    modes = np.arange(1, 5)
    radius = 1.0 + (rng.uniform(-0.08, 0.08, 4) / modes) @ np.cos(np.outer(modes, angles) + rng.uniform(0, 6, (4, 1)))
    points = np.column_stack([radius * np.cos(angles), radius * np.sin(angles)])
    pieces = []
    for k in range(n):  # split some edges into collinear runs, up to 2000 vertices in all
        parts = draw(st.sampled_from([1, 1, 1, 3])) if n < 1800 else 1
        steps = np.linspace(0.0, 1.0, parts + 1)[:-1]
        pieces.append(points[k] + np.outer(steps, points[(k + 1) % n] - points[k]))
    return np.concatenate(pieces)[:2000]


@settings(max_examples=6, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(outlines(), st.floats(-150.0, 150.0), st.floats(-1.0, 1.0), st.floats(-1.0, 1.0))
def test_random_polygons_are_finite_symmetric_definite_and_scale_covariant(vertices, exponent, dx, dy):
    # derandomized: CI sees the same examples every run. Some fine outlines (e.g. 548 near-flat vertices)
    # do not reach rtol within max_nodes: that must be the loud failure, never a returned tensor
    try:
        unit = added_inertia(Polygon(vertices), rtol=1e-5)
    except ConvergenceError as error:
        assert "max_nodes" in str(error)
        return
    matrix = unit.matrix
    assert np.all(np.isfinite(matrix)) and np.array_equal(matrix, matrix.T)
    assert np.all(np.linalg.eigvalsh(matrix) > 0.0)
    scale = 10.0**exponent
    shift = np.array([dx, dy]) * scale
    try:
        shape = Polygon(vertices * scale + shift)
    except ShapeError:  # coordinates beyond the shapes' 1e50 limit
        assert scale > 1e49
        return
    try:
        scaled = added_inertia(shape, rtol=1e-5)
    except BoundaryIntegralError as error:  # rho L^4 underflows: float64 cannot hold the tensor
        assert "too small" in str(error) and scale**4 < 1e-280
        return
    factors = np.array([scale**2, scale, scale])
    back = scaled.about(shift) / np.outer(factors, factors)
    # tolerance: the two solves differ by round-off, or by one doubling more or less near rtol
    assert np.max(np.abs(back - matrix)) <= 10.0 * 1e-5 * np.max(np.abs(matrix))
    # and through the sleigh: the polygon's fluid plus a body (mass 1 at the centroid, blade at the origin),
    # about P; the limit radius is a length, so it scales with the outline when the tensor is scaled alike
    from hydrosleigh import PlanarInertia, PlanarSleigh
    from hydrosleigh.inertia.rigid import planar_rigid_inertia

    body = planar_rigid_inertia(1.0, 0.3, (0.4, 0.2))
    fluid_at_p = unit.matrix
    sleigh = PlanarSleigh(PlanarInertia.from_matrix(fluid_at_p + body))
    data = sleigh.asymptotics()
    assert all(np.isfinite(getattr(data, name)) for name in ("D", "E", "alpha", "c1"))
    if scale**4 > 1e-200 and scale < 1e40:
        scaled_body = body * np.outer(factors, factors)
        tensor = PlanarInertia.from_matrix(fluid_at_p * np.outer(factors, factors) + scaled_body)
        scaled_data = PlanarSleigh(tensor).asymptotics()
        if data.radius is not None:
            assert scaled_data.radius == pytest.approx(scale * data.radius, rel=1e-9)
        assert scaled_data.alpha == pytest.approx(data.alpha, rel=1e-9)
