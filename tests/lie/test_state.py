"""State packing shared by the two integrators, and the one re-orthogonalisation of rotations."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from hydrosleigh.errors import HydrosleighError
from hydrosleigh.lie import se3
from hydrosleigh.lie.state import StateLayout


def _defect(R):
    return float(np.max(np.abs(np.einsum("...ki,...kj->...ij", R, R) - np.eye(3))))


@pytest.mark.parametrize("size", [1e-14, 1e-9, 1e-5, 1e-2, 0.05])
def test_nearest_rotation_is_the_polar_factor(size):
    """Against the SVD's U V^T (an independent computation): equal to 1e-14, in SO(3) to 1e-15."""
    rng = np.random.default_rng(3)
    rotations = Rotation.random(50, random_state=rng).as_matrix()
    perturbed = rotations + size * rng.normal(size=rotations.shape)
    u, _, vt = np.linalg.svd(perturbed)
    result = se3.nearest_rotation(perturbed)
    np.testing.assert_allclose(result, u @ vt, rtol=0, atol=1e-14)
    assert _defect(result) <= 1e-15
    assert np.all(np.linalg.det(result) > 0.0)


def test_nearest_rotation_refuses_far_matrices():
    with pytest.raises(HydrosleighError, match="rotation"):
        se3.nearest_rotation(2.0 * np.eye(3))
    with pytest.raises(HydrosleighError, match="rotation"):
        se3.nearest_rotation(np.full((3, 3), np.nan))


@pytest.mark.parametrize("algebra,config", [("se2", 3), ("se3", 12)])
def test_pack_unpack_roundtrip(algebra, config):
    rng = np.random.default_rng(1)
    layout = StateLayout(algebra)
    dim = 3 if algebra == "se2" else 6
    mu = rng.normal(size=(4, 5, dim))
    orientation = rng.normal(size=(4, 5)) if algebra == "se2" else Rotation.random(20, random_state=1).as_matrix()
    orientation = orientation.reshape((4, 5) + (() if algebra == "se2" else (3, 3)))
    position = rng.normal(size=(4, 5, 2 if algebra == "se2" else 3))
    y = layout.pack(mu, orientation, position)
    assert y.shape == (4, 5, dim + config) and layout.size == dim + config
    for got, want in zip(layout.unpack(y), (mu, orientation, position), strict=True):
        np.testing.assert_array_equal(got, want)


def test_configuration_rhs_matches_group_derivative():
    """R' = R hat(omega), x' = R V against the matrix form g' = g hat(xi) in SE(3) (1e-14)."""
    rng = np.random.default_rng(2)
    layout = StateLayout("se3")
    xi = rng.normal(size=(3, 6))
    R = Rotation.random(3, random_state=2).as_matrix()
    y = layout.pack(np.zeros((3, 6)), R, rng.normal(size=(3, 3)))
    rate = layout.configuration_rhs(y, xi)
    g = np.zeros((3, 4, 4))
    g[:, :3, :3], g[:, 3, 3] = R, 1.0
    expected = g @ se3.hat(xi)
    np.testing.assert_allclose(rate[:, :9].reshape(3, 3, 3), expected[:, :3, :3], atol=1e-14)
    np.testing.assert_allclose(rate[:, 9:], expected[:, :3, 3], atol=1e-14)


def test_with_momentum_puts_rotation_back_on_so3():
    layout = StateLayout("se3")
    R = Rotation.random(7, random_state=4).as_matrix() * (1.0 + 1e-6)
    y = layout.pack(np.zeros((7, 6)), R, np.zeros((7, 3)))
    out = layout.with_momentum(y, np.ones((7, 6)))
    assert _defect(layout.unpack(out)[1]) <= 1e-15
    np.testing.assert_array_equal(out[:, :6], 1.0)
