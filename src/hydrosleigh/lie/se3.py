"""se(3): body velocities ``xi = (omega, V)``, momenta ``mu = (k, p)``, both in R^6.

The bracket is that of section 2 of [1]_, ``[(w, V), (e, U)] = (w x e, w x U - e x V)``, the matrix
commutator of :func:`hat`. The coadjoint action gives the Kirchhoff equations, eq. (6) of [1]_,
``k' = k x omega + p x V``, ``p' = p x omega``.

References
----------
.. [1] Yu. N. Fedorov and L. C. Garcia-Naranjo, "The hydrodynamic Chaplygin sleigh",
   J. Phys. A: Math. Theor. 43 (2010) 434013, arXiv:1004.4484.
"""

from __future__ import annotations

import numpy as np

from ..errors import HydrosleighError

__all__ = ["DIM", "cross", "skew", "hat", "vee", "bracket", "ad", "ad_star", "trace_form", "reconstruction_rhs",
           "nearest_rotation", "ROTATION_DEFECT_LIMIT"]

DIM = 6


def cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``a x b`` over the last axis; a plain formula, several times faster than ``np.cross`` on small arrays
    (the vector field of the EPS engine calls it three times per evaluation)."""
    a1, a2, a3 = a[..., 0], a[..., 1], a[..., 2]
    b1, b2, b3 = b[..., 0], b[..., 1], b[..., 2]
    return np.stack([a2 * b3 - a3 * b2, a3 * b1 - a1 * b3, a1 * b2 - a2 * b1], axis=-1)


def skew(w: np.ndarray) -> np.ndarray:
    """The 3x3 skew matrix with ``skew(w) @ u == cross(w, u)``."""
    w = np.asarray(w, dtype=np.float64)
    out = np.zeros(w.shape[:-1] + (3, 3))
    out[..., 0, 1] = -w[..., 2]
    out[..., 0, 2] = w[..., 1]
    out[..., 1, 0] = w[..., 2]
    out[..., 1, 2] = -w[..., 0]
    out[..., 2, 0] = -w[..., 1]
    out[..., 2, 1] = w[..., 0]
    return out


def hat(xi: np.ndarray) -> np.ndarray:
    """The 4x4 matrix of ``xi = (omega, V)``."""
    xi = np.asarray(xi, dtype=np.float64)
    out = np.zeros(xi.shape[:-1] + (4, 4))
    out[..., :3, :3] = skew(xi[..., :3])
    out[..., :3, 3] = xi[..., 3:]
    return out


def vee(matrix: np.ndarray) -> np.ndarray:
    """Inverse of :func:`hat`."""
    matrix = np.asarray(matrix, dtype=np.float64)
    w = np.stack([matrix[..., 2, 1], matrix[..., 0, 2], matrix[..., 1, 0]], axis=-1)
    return np.concatenate([w, matrix[..., :3, 3]], axis=-1)


def bracket(xi: np.ndarray, eta: np.ndarray) -> np.ndarray:
    """``[(w, V), (e, U)] = (w x e, w x U - e x V)``."""
    xi = np.asarray(xi, dtype=np.float64)
    eta = np.asarray(eta, dtype=np.float64)
    w, v = xi[..., :3], xi[..., 3:]
    e, u = eta[..., :3], eta[..., 3:]
    return np.concatenate([cross(w, e), cross(w, u) - cross(e, v)], axis=-1)


def ad(xi: np.ndarray) -> np.ndarray:
    """Matrix of ``ad_xi`` acting on column vectors."""
    xi = np.asarray(xi, dtype=np.float64)
    out = np.zeros((6, 6))
    out[:3, :3] = skew(xi[:3])
    out[3:, 3:] = skew(xi[:3])
    out[3:, :3] = skew(xi[3:])
    return out


def ad_star(xi: np.ndarray, mu: np.ndarray) -> np.ndarray:
    """``ad*_xi mu = (k x omega + p x V, p x omega)`` (eq. (6) of [1]_)."""
    xi = np.asarray(xi, dtype=np.float64)
    mu = np.asarray(mu, dtype=np.float64)
    w, v = xi[..., :3], xi[..., 3:]
    k, p = mu[..., :3], mu[..., 3:]
    return np.concatenate([cross(k, w) + cross(p, v), cross(p, w)], axis=-1)


def trace_form(xi: np.ndarray) -> float:
    """``trace(ad_xi)``; zero because SE(3) is unimodular."""
    return float(np.trace(ad(xi)))


def reconstruction_rhs(rotation: np.ndarray, xi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``R' = R hat(omega)``, ``x' = R V`` (eq. (1) of [1]_), batched over leading axes."""
    xi = np.asarray(xi, dtype=np.float64)
    return rotation @ skew(xi[..., :3]), np.einsum("...ij,...j->...i", rotation, xi[..., 3:])


ROTATION_DEFECT_LIMIT = 0.5
_NEWTON_SCHULZ_SWITCH = 1e-8
_NEWTON_SCHULZ_MAX = 8


def nearest_rotation(R: np.ndarray) -> np.ndarray:
    """The rotation nearest to a nearly orthogonal ``R`` (batched over leading axes): its orthogonal polar
    factor ``U V^T`` (``R = U S V^T``), by the Newton--Schulz iteration [1]_ [2]_

    .. math:: X_{k+1} = \\tfrac12 X_k\\,(3 - X_k^T X_k), \\qquad X_0 = R,

    which maps each singular value ``1 + d`` to ``1 - 3 d^2 / 2 + O(d^3)``. It runs until
    ``max |X^T X - 1| <= 1e-8`` and then once more, which leaves rounding error only; from the defects an
    integrator step leaves (1e-16..1e-6) that is one or two iterations of matrix products, vectorised
    over the batch with no LAPACK call per matrix.

    Raises
    ------
    HydrosleighError
        If ``max |R^T R - 1| >= 0.5``: such a matrix is no perturbed rotation (the iteration converges for
        singular values in ``(0, sqrt 3)``, but its limit would not be a meaningful correction).

    References
    ----------
    .. [1] A. Bjorck and C. Bowie, "An iterative algorithm for computing the best estimate of an orthogonal
       matrix", SIAM J. Numer. Anal. 8 (1971) 358-364.
    .. [2] N. J. Higham, Functions of Matrices: Theory and Computation, SIAM 2008, section 8.3.
    """
    X = np.array(R, dtype=np.float64)
    identity = np.eye(3)
    for _ in range(_NEWTON_SCHULZ_MAX):
        gram = np.einsum("...ki,...kj->...ij", X, X)
        defect = float(np.max(np.abs(gram - identity), initial=0.0))
        if not defect < ROTATION_DEFECT_LIMIT:
            raise HydrosleighError(f"rotation: not a perturbed rotation matrix (max |R^T R - 1| = {defect:.3g})")
        X = 0.5 * np.einsum("...ik,...kj->...ij", X, 3.0 * identity - gram)
        if defect <= _NEWTON_SCHULZ_SWITCH:
            return X
    return X
