"""Moving an inertia tensor to another reference point and axes.

A tensor ``I_O`` is known about a point O with body coordinates ``o`` (in the body frame at P) and in axes
turned by ``rotation`` from the body axes. The velocity of O in its own axes is ``xi_O = T xi_P`` with
``T`` the se(2) (se(3)) adjoint of the frame change; equating kinetic energies
``1/2 xi_O^T I_O xi_O = 1/2 xi_P^T I_P xi_P`` gives

.. math:: \\mathbb I_P = T^T\\, \\mathbb I_O\\, T .

The same map moves the body's and the fluid's parts: applied to ``diag(I, m, m)`` at the centre of mass
``(a, b)`` it gives the rigid-body tensor of eq. (7) of [1].

References
----------
.. [1] Yu. N. Fedorov and L. C. Garcia-Naranjo, "The hydrodynamic Chaplygin sleigh",
   J. Phys. A: Math. Theor. 43 (2010) 434013, arXiv:1004.4484.
"""

from __future__ import annotations

import numpy as np

from ..lie.se3 import skew

__all__ = ["planar_transport_matrix", "transport_planar", "spatial_transport_matrix", "transport_spatial"]


def _rotation_2d(angle: float) -> np.ndarray:
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, -s], [s, c]])


def planar_transport_matrix(offset, rotation: float = 0.0) -> np.ndarray:
    """The matrix ``T`` with ``xi_O = T xi_P`` in the (omega, v1, v2) order.

    Parameters
    ----------
    offset : (2,) array
        Body coordinates of O, the point about which the tensor is known.
    rotation : float
        Angle, counterclockwise, from the body axis E1 to the first axis of the tensor's frame.
    """
    ox, oy = np.asarray(offset, dtype=np.float64)
    r_t = _rotation_2d(rotation).T
    t = np.zeros((3, 3))
    t[0, 0] = 1.0
    # velocity of O in body axes: V + omega e3 x o = (v1 - omega oy, v2 + omega ox)
    t[1:, 0] = r_t @ np.array([-oy, ox])
    t[1:, 1:] = r_t
    return t


def transport_planar(tensor, offset, rotation: float = 0.0) -> np.ndarray:
    """The 3x3 tensor about the body origin P in body axes, from one about ``offset`` in turned axes."""
    t = planar_transport_matrix(offset, rotation)
    return t.T @ np.asarray(tensor, dtype=np.float64) @ t


def spatial_transport_matrix(offset, rotation=None) -> np.ndarray:
    """The 6x6 ``T`` with ``xi_O = T xi_P`` in the (omega, V) order.

    ``rotation`` is a 3x3 matrix whose columns are the tensor's axes in body coordinates (identity if
    omitted).
    """
    o = np.asarray(offset, dtype=np.float64)
    r = np.eye(3) if rotation is None else np.asarray(rotation, dtype=np.float64)
    t = np.zeros((6, 6))
    t[:3, :3] = r.T
    t[3:, 3:] = r.T
    # V_O = V + omega x o = V - o x omega
    t[3:, :3] = -r.T @ skew(o)
    return t


def transport_spatial(tensor, offset, rotation=None) -> np.ndarray:
    """The 6x6 tensor about the body origin in body axes, from one about ``offset`` in axes ``rotation``."""
    t = spatial_transport_matrix(offset, rotation)
    return t.T @ np.asarray(tensor, dtype=np.float64) @ t
