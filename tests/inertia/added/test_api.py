"""The added_inertia entry point: method choice, the result object, errors."""

import numpy as np
import pytest

from hydrosleigh.errors import HydrosleighError, ShapeError
from hydrosleigh.inertia.added import AddedInertia, added_inertia
from hydrosleigh.shapes import Circle, Ellipse, Ellipsoid, Mesh, Polygon

TRIANGLE = Polygon([(0.0, 0.0), (2.0, 0.0), (1.0, 1.5)])


@pytest.mark.parametrize(("shape", "method"), [
    (Ellipse((2.0, 1.0)), "closed-form"), (Circle(1.0), "closed-form"), (Ellipsoid((1.0, 2.0, 3.0)), "closed-form"),
    (TRIANGLE, "boundary-integral"),
])
def test_auto_takes_the_closed_form_where_there_is_one(shape, method):
    result = added_inertia(shape)
    assert isinstance(result, AddedInertia) and result.method == method
    size = 6 if isinstance(shape, Ellipsoid) else 3
    assert result.matrix.shape == (size, size) and result.matrix.dtype == np.float64
    assert len(result.labels) == size and result.labels[0].startswith("omega")


def test_result_is_frozen_and_read_only():
    result = added_inertia(TRIANGLE)
    with pytest.raises(ValueError, match="read-only"):
        result.matrix[0, 0] = 1.0
    with pytest.raises(AttributeError):
        result.method = "other"


@pytest.mark.parametrize(("shape", "method", "message"), [
    (TRIANGLE, "closed-form", "closed-form.*Polygon"),
    (Ellipsoid((1.0, 2.0, 3.0)), "boundary-integral", "planar shapes"),
    (TRIANGLE, "capytaine", "Ellipsoid and Mesh"),
    (TRIANGLE, "magic", "method must be one of"),
    (Ellipse((1.0, 0.0)), "boundary-integral", "flat plate"),
])
def test_bad_method_choices(shape, method, message):
    with pytest.raises(HydrosleighError, match=message):
        added_inertia(shape, method=method)


def test_bad_shape_density_and_point():
    with pytest.raises(ShapeError, match="shape must be one of"):
        added_inertia("circle")
    with pytest.raises(HydrosleighError, match="density"):
        added_inertia(TRIANGLE, density=float("nan"))
    with pytest.raises(HydrosleighError, match="point must be 2 finite numbers"):
        added_inertia(TRIANGLE).about((1.0, 2.0, 3.0))


def test_zero_density_gives_zero():
    assert np.all(added_inertia(Ellipse((2.0, 1.0)), density=0.0).matrix == 0.0)


def test_mesh_auto_uses_capytaine():
    pytest.importorskip("capytaine", reason="Capytaine (the [bem3d] extra) is not installed")
    mesh = Ellipsoid((1.0, 1.0, 1.0)).to_mesh((8, 16))
    result = added_inertia(Mesh(mesh.vertices, mesh.faces), density=2.0)
    assert result.method == "capytaine" and result.nodes == 128 and result.error_estimate is None
    # a coarse 128-panel sphere: translational terms within 5% of rho V / 2 (tolerance: mesh error O(h^2))
    np.testing.assert_allclose(np.diag(result.matrix)[3:], 2.0 * 2.0 * np.pi / 3.0, rtol=0.05)
