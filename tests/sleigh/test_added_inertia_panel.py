"""An independent check of the ellipse's added inertia: a plain constant-source panel method.

This is deliberately crude (first-order panels, O(h^2)) and independent of the library's solvers; it only
has to tell the literature's rotational entry rho pi (A^2 - B^2)^2 / 8 from the reference paper's /4.
"""

import numpy as np
import pytest

from hydrosleigh import EllipticSleigh
from hydrosleigh.inertia.added import ellipse_added_inertia

GAUSS_X, GAUSS_W = np.polynomial.legendre.leggauss(6)


def panel_added_inertia(points: np.ndarray, density: float = 1.0) -> np.ndarray:
    """3x3 added inertia about the origin of a closed counterclockwise polygon, (omega, v1, v2) order.

    Sources sigma_k on straight panels, Neumann data dphi_i/dn = n_i (n out of the body, n_3 = x n_y - y n_x),
    m_ij = -rho * sum_k phi_i(mid_k) n_j(mid_k) len_k.
    """
    start, end = points, np.roll(points, -1, axis=0)
    tangent = end - start
    length = np.hypot(*tangent.T)
    unit = tangent / length[:, None]
    normal = np.stack([unit[:, 1], -unit[:, 0]], axis=1)  # outward for counterclockwise order
    mid = 0.5 * (start + end)
    # Gauss points on every panel
    s = 0.5 * (GAUSS_X + 1.0)
    quad = start[:, None, :] + s[None, :, None] * tangent[:, None, :]  # (panel, gauss, 2)
    weight = 0.5 * GAUSS_W[None, :] * length[:, None]
    diff = mid[:, None, None, :] - quad[None, :, :, :]  # (target, panel, gauss, 2)
    r2 = np.sum(diff**2, axis=-1)
    np.fill_diagonal(r2[:, :, 0], 1.0)  # placeholder, diagonal handled analytically below
    potential = np.einsum("tpg,pg->tp", 0.5 * np.log(r2), weight) / (2 * np.pi)
    normal_derivative = np.einsum("tpg,pg->tp", np.einsum("tpgd,td->tpg", diff, normal) / r2, weight) / (2 * np.pi)
    diagonal = np.arange(len(points))
    potential[diagonal, diagonal] = length / (2 * np.pi) * (np.log(length / 2) - 1.0)
    normal_derivative[diagonal, diagonal] = 0.5
    modes = np.stack([mid[:, 0] * normal[:, 1] - mid[:, 1] * normal[:, 0], normal[:, 0], normal[:, 1]], axis=1)
    sigma = np.linalg.solve(normal_derivative, modes)
    phi = potential @ sigma
    tensor = -density * np.einsum("ki,kj,k->ij", phi, modes, length)
    return 0.5 * (tensor + tensor.T)


def ellipse_points(A, B, n, centre=(0.0, 0.0), orientation=0.0):
    t = np.linspace(0, 2 * np.pi, n, endpoint=False)
    c, s = np.cos(orientation), np.sin(orientation)
    local = np.stack([A * np.cos(t), B * np.sin(t)], axis=1)
    return local @ np.array([[c, s], [-s, c]]) + np.asarray(centre)


def test_panel_method_on_the_circle():
    """rho pi R^2 in translation, no rotational term (relative 5e-3 with 600 first-order panels)."""
    tensor = panel_added_inertia(ellipse_points(1.5, 1.5, 600))
    assert np.allclose(np.diag(tensor)[1:], np.pi * 1.5**2, rtol=5e-3)
    assert abs(tensor[0, 0]) < 1e-3


def test_panel_method_confirms_one_eighth_not_one_quarter():
    """The ellipse's rotational entry: panel value within 0.5% of rho pi (A^2-B^2)^2/8, far from /4."""
    A, B = 2.0, 1.0
    tensor = panel_added_inertia(ellipse_points(A, B, 800))
    eighth = np.pi * (A**2 - B**2) ** 2 / 8
    assert tensor[0, 0] == pytest.approx(eighth, rel=5e-3)
    assert abs(tensor[0, 0] - 2 * eighth) > 0.4 * eighth


@pytest.mark.parametrize("theta,centre", [(0.6, (0.0, 0.0)), (-1.1, (0.7, -0.4))])
def test_panel_method_matches_the_rotated_off_centre_closed_form(theta, centre):
    """Every entry, rotated (blade angle theta) and off-centre (transport), to 1% of the largest entry."""
    A, B, rho = 2.0, 1.0, 1.3
    closed = ellipse_added_inertia((A, B), rho, centre, -theta)
    panel = panel_added_inertia(ellipse_points(A, B, 800, centre, -theta), rho)
    assert np.allclose(panel, closed, atol=1e-2 * np.max(np.abs(closed)))
    sleigh = EllipticSleigh(semi_axes=(A, B), mass=1.0, inertia=1.0, blade_angle=theta, center=centre, density=rho)
    # the sleigh's own added inertia against the panel solve, not against the function it calls
    assert np.allclose(sleigh.added_inertia(), panel, atol=1e-2 * np.max(np.abs(closed)))
