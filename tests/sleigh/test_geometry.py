"""Inertia from geometry: rigid body, ellipse added inertia, transport."""

import numpy as np
import pytest

from hydrosleigh import EllipticSleigh, RigidSleigh
from hydrosleigh.errors import HydrosleighError, ShapeError
from hydrosleigh.inertia import planar_rigid_inertia, transport_planar

from hydro_testing import random_spd


def test_rigid_body_tensor_of_the_paper():
    """eq. (7) of the reference paper: [[I + m(a^2+b^2), -mb, ma], [-mb, m, 0], [ma, 0, m]] (exact)."""
    m, inertia, a, b = 3.0, 1.5, 0.5, 0.3
    expected = np.array([[inertia + m * (a * a + b * b), -m * b, m * a], [-m * b, m, 0], [m * a, 0, m]])
    assert np.allclose(planar_rigid_inertia(m, inertia, (a, b)), expected, atol=1e-15)


def test_transport_preserves_kinetic_energy(rng):
    """1/2 xi_O^T I_O xi_O = 1/2 xi_P^T I_P xi_P with xi_O the velocity of O in its own axes (1e-12)."""
    tensor = random_spd(rng, 3)
    offset, rotation = rng.normal(size=2), rng.uniform(-3, 3)
    moved = transport_planar(tensor, offset, rotation)
    omega, v1, v2 = rng.normal(size=3)
    velocity_o = np.array([v1 - omega * offset[1], v2 + omega * offset[0]])
    c, s = np.cos(rotation), np.sin(rotation)
    xi_o = np.r_[omega, np.array([[c, s], [-s, c]]) @ velocity_o]
    xi_p = np.array([omega, v1, v2])
    assert np.isclose(xi_o @ tensor @ xi_o, xi_p @ moved @ xi_p, rtol=1e-12)


def test_transport_composes_and_inverts(rng):
    tensor = random_spd(rng, 3)
    there = transport_planar(tensor, (1.0, -2.0))
    back = transport_planar(there, (-1.0, 2.0))
    assert np.allclose(back, tensor, atol=1e-12)


def test_elliptic_sleigh_total_tensor_matches_paper_up_to_rotational_entry():
    """Total tensor of section 3 with the corrected rotational entry rho pi (A^2-B^2)^2/8 (1e-13)."""
    A, B, m, I, a, b, theta, rho = 2.0, 1.0, 3.0, 1.5, 0.5, 0.3, 0.6, 1.2
    body = EllipticSleigh(semi_axes=(A, B), mass=m, inertia=I, center_of_mass=(a, b), blade_angle=theta, density=rho)
    c, s = np.cos(theta), np.sin(theta)
    paper = np.array([
        [I + m * (a * a + b * b) + rho * np.pi * (A**2 - B**2) ** 2 / 8, -m * b, m * a],
        [-m * b, m + rho * np.pi * (B**2 * c**2 + A**2 * s**2), rho * np.pi * (A**2 - B**2) / 2 * np.sin(2 * theta)],
        [m * a, rho * np.pi * (A**2 - B**2) / 2 * np.sin(2 * theta), m + rho * np.pi * (A**2 * c**2 + B**2 * s**2)],
    ])
    assert np.allclose(body.total_inertia().matrix, paper, rtol=1e-13, atol=1e-13)


def test_off_centre_ellipse_has_coupling_terms():
    """P off the ellipse centre: (I_F)_13 and (I_F)_23 become nonzero (section 3, Fig. 1b)."""
    body = EllipticSleigh(semi_axes=(2.0, 1.0), mass=1.0, inertia=1.0, blade_angle=0.4, center=(0.7, 0.2))
    fluid = body.added_inertia()
    assert abs(fluid[0, 2]) > 1e-3 and abs(fluid[0, 1]) > 1e-3


def test_no_fluid_rigid_sleigh_is_classical():
    body = RigidSleigh(mass=2.0, inertia=0.5, center_of_mass=(1.0, 0.3), shape=None)
    inertia = body.total_inertia()
    assert inertia.Z == 0.0 and inertia.M == inertia.N == 2.0 and inertia.L1 == 2.0 and np.isclose(inertia.L2, 0.6)


@pytest.mark.parametrize("kwargs,match", [
    (dict(semi_axes=(1.0, 2.0)), "A >= B"),
    (dict(semi_axes=(2.0, 0.0)), "positive"),
    (dict(semi_axes=(2.0, 1.0), mass=-1.0), "mass"),
    (dict(semi_axes=(2.0, 1.0), inertia=0.0), "inertia"),
    (dict(semi_axes=(2.0, np.nan)), "finite"),
    (dict(semi_axes=(2.0, 1.0), density=-1.0), "density"),
])
def test_elliptic_sleigh_bad_input(kwargs, match):
    args = dict(semi_axes=(2.0, 1.0), mass=1.0, inertia=1.0) | kwargs
    with pytest.raises((ShapeError, HydrosleighError), match=match):
        EllipticSleigh(**args)
