"""se(2): body velocities ``xi = (omega, v1, v2)``, momenta ``mu = (k, p1, p2)``.

The bracket is the matrix commutator of :func:`hat`; in components (the planar case of the paper's
se(3) bracket) ``[(w, V), (e, U)] = (0, w J U - e J V)`` with ``J`` the rotation by +90 degrees.

References
----------
.. [1] Yu. N. Fedorov and L. C. Garcia-Naranjo, "The hydrodynamic Chaplygin sleigh",
   J. Phys. A: Math. Theor. 43 (2010) 434013, arXiv:1004.4484.
"""

from __future__ import annotations

import numpy as np

__all__ = ["DIM", "hat", "vee", "bracket", "ad", "ad_star", "trace_form", "reconstruction_rhs", "group_matrix"]

DIM = 3


def hat(xi: np.ndarray) -> np.ndarray:
    """The 3x3 matrix of ``xi = (omega, v1, v2)`` in se(2) (batched over leading axes)."""
    xi = np.asarray(xi, dtype=np.float64)
    out = np.zeros(xi.shape[:-1] + (3, 3))
    out[..., 0, 1] = -xi[..., 0]
    out[..., 1, 0] = xi[..., 0]
    out[..., 0, 2] = xi[..., 1]
    out[..., 1, 2] = xi[..., 2]
    return out


def vee(matrix: np.ndarray) -> np.ndarray:
    """Inverse of :func:`hat`."""
    matrix = np.asarray(matrix, dtype=np.float64)
    return np.stack([matrix[..., 1, 0], matrix[..., 0, 2], matrix[..., 1, 2]], axis=-1)


def bracket(xi: np.ndarray, eta: np.ndarray) -> np.ndarray:
    """Lie bracket ``[xi, eta] = vee(hat(xi) hat(eta) - hat(eta) hat(xi))``."""
    xi = np.asarray(xi, dtype=np.float64)
    eta = np.asarray(eta, dtype=np.float64)
    w, v1, v2 = xi[..., 0], xi[..., 1], xi[..., 2]
    e, u1, u2 = eta[..., 0], eta[..., 1], eta[..., 2]
    return np.stack([np.zeros_like(w), -w * u2 + e * v2, w * u1 - e * v1], axis=-1)


def ad(xi: np.ndarray) -> np.ndarray:
    """Matrix of ``ad_xi = [xi, .]`` acting on column vectors."""
    w, v1, v2 = np.asarray(xi, dtype=np.float64)
    return np.array([[0.0, 0.0, 0.0], [v2, 0.0, -w], [-v1, w, 0.0]])


def ad_star(xi: np.ndarray, mu: np.ndarray) -> np.ndarray:
    """``ad*_xi mu`` with ``<ad*_xi mu, eta> = <mu, [xi, eta]>``.

    .. math:: \\dot k = v_2 p_1 - v_1 p_2, \\quad \\dot p_1 = \\omega p_2, \\quad \\dot p_2 = -\\omega p_1

    which is the planar Lie--Poisson system of section 2 of [1]_.
    """
    xi = np.asarray(xi, dtype=np.float64)
    mu = np.asarray(mu, dtype=np.float64)
    w, v1, v2 = xi[..., 0], xi[..., 1], xi[..., 2]
    p1, p2 = mu[..., 1], mu[..., 2]
    return np.stack([v2 * p1 - v1 * p2, w * p2, -w * p1], axis=-1)


def trace_form(xi: np.ndarray) -> float:
    """``trace(ad_xi)``; zero because SE(2) is unimodular."""
    return float(np.trace(ad(xi)))


def reconstruction_rhs(config: np.ndarray, xi: np.ndarray) -> np.ndarray:
    """Right-hand side of ``g^-1 g' = hat(xi)`` for ``g = (phi, x, y)`` (eq. (8) of [1]_).

    .. math:: \\dot\\phi = \\omega, \\quad \\dot x = v_1\\cos\\phi - v_2\\sin\\phi, \\quad
              \\dot y = v_1\\sin\\phi + v_2\\cos\\phi
    """
    phi = config[..., 0]
    w, v1, v2 = xi[..., 0], xi[..., 1], xi[..., 2]
    c, s = np.cos(phi), np.sin(phi)
    return np.stack([w, v1 * c - v2 * s, v1 * s + v2 * c], axis=-1)


def group_matrix(config: np.ndarray) -> np.ndarray:
    """The 3x3 homogeneous matrix of ``g = (phi, x, y)``."""
    phi, x, y = np.asarray(config, dtype=np.float64)
    c, s = np.cos(phi), np.sin(phi)
    return np.array([[c, -s, x], [s, c, y], [0.0, 0.0, 1.0]])
