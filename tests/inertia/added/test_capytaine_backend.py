"""The Capytaine backend against Lamb's ellipsoid, and its behaviour without Capytaine."""

import sys

import numpy as np
import pytest

from hydrosleigh.errors import OptionalDependencyError
from hydrosleigh.inertia.added import added_inertia
from hydrosleigh.inertia.added.capytaine_backend import capytaine_added_inertia, import_capytaine
from hydrosleigh.inertia.transport import transport_spatial
from hydrosleigh.shapes import Ellipsoid


def test_missing_capytaine_gives_the_install_command(monkeypatch):
    monkeypatch.setitem(sys.modules, "capytaine", None)  # makes `import capytaine` raise ImportError
    with pytest.raises(OptionalDependencyError, match=r'pip install "hydrosleigh\[bem3d\]"'):
        import_capytaine()
    with pytest.raises(OptionalDependencyError):
        added_inertia(Ellipsoid((2.0, 1.0, 0.5)), method="capytaine")


def test_capytaine_matches_lamb_within_half_a_percent():
    pytest.importorskip("capytaine", reason="Capytaine (the [bem3d] extra) is not installed")
    shape = Ellipsoid((2.0, 1.0, 0.5))
    # mesh: 40 polar x 80 azimuthal divisions = 3200 panels (quads, triangles at the poles), inscribed;
    # measured errors -0.40 -0.31 -0.33 % (rotations), -0.02 -0.06 -0.12 % (translations); ~10 s
    numeric = added_inertia(shape, method="capytaine", mesh_resolution=(40, 80))
    lamb = added_inertia(shape).matrix
    assert numeric.method == "capytaine" and numeric.nodes == 3200
    np.testing.assert_allclose(np.diag(numeric.matrix), np.diag(lamb), rtol=5e-3)  # tolerance: 0.5%
    off_diagonal = numeric.matrix - np.diag(np.diag(numeric.matrix))
    assert np.max(np.abs(off_diagonal)) < 1e-4 * np.max(np.abs(lamb))  # tolerance: mesh symmetry
    np.testing.assert_array_equal(numeric.matrix, numeric.matrix.T)


def test_capytaine_result_transports_with_the_body():
    pytest.importorskip("capytaine", reason="Capytaine (the [bem3d] extra) is not installed")
    rotation = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]) @ np.array(
        [[1.0, 0.0, 0.0], [0.0, np.cos(0.4), -np.sin(0.4)], [0.0, np.sin(0.4), np.cos(0.4)]])
    center = np.array([0.5, -0.3, 0.2])
    principal = Ellipsoid((1.5, 1.0, 0.6)).to_mesh((10, 20))
    moved = Ellipsoid((1.5, 1.0, 0.6), center, rotation).to_mesh((10, 20))
    about_centre = capytaine_added_inertia(principal.vertices, principal.faces)
    at_origin = capytaine_added_inertia(moved.vertices, moved.faces, rotation_center=(0.0, 0.0, 0.0))
    # the same panels turned and moved: the (omega, V) reordering and the transport must agree to 1e-6
    expected = transport_spatial(about_centre, center, rotation)
    assert np.max(np.abs(at_origin - expected)) < 1e-6 * np.max(np.abs(expected))
