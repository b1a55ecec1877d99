"""Rigid-body inertia tensors about the body frame's origin.

References
----------
.. [1] Yu. N. Fedorov and L. C. Garcia-Naranjo, "The hydrodynamic Chaplygin sleigh",
   J. Phys. A: Math. Theor. 43 (2010) 434013, arXiv:1004.4484.
"""

from __future__ import annotations

import numpy as np

from .transport import transport_planar, transport_spatial

__all__ = ["planar_rigid_inertia", "spatial_rigid_inertia"]


def planar_rigid_inertia(mass: float, inertia: float, center_of_mass) -> np.ndarray:
    """The body tensor of eq. (7) of [1].

    .. math::
        \\mathbb I_B = \\begin{pmatrix} \\mathcal I + m(a^2+b^2) & -mb & ma \\\\ -mb & m & 0 \\\\
        ma & 0 & m \\end{pmatrix}

    computed as the transport of ``diag(I, m, m)`` from the centre of mass ``(a, b)``.
    """
    return transport_planar(np.diag([inertia, mass, mass]), center_of_mass)


def spatial_rigid_inertia(mass: float, inertia_tensor, center_of_mass) -> np.ndarray:
    """The 6x6 ``[[I_B, K_B], [K_B^T, m 1]]`` of eq. (2) of [1].

    ``inertia_tensor`` is the 3x3 tensor about the centre of mass in body axes.
    """
    tensor = np.zeros((6, 6))
    tensor[:3, :3] = np.asarray(inertia_tensor, dtype=np.float64)
    tensor[3:, 3:] = mass * np.eye(3)
    return transport_spatial(tensor, center_of_mass)
