"""Added inertia of an ellipse in an unbounded two-dimensional ideal fluid.

About its centre and in its principal axes (major axis first) the ellipse with semi-axes ``A >= B`` has

.. math::
    \\mathbb I_F = \\rho\\pi\\,\\operatorname{diag}\\left(\\tfrac{(A^2-B^2)^2}{8},\\; B^2,\\; A^2\\right)

in the (omega, v_major, v_minor) order (H. Lamb, *Hydrodynamics*, 6th ed., Cambridge University Press,
1932, § 72; J. N. Newman, *Marine Hydrodynamics*, MIT Press, 1977, table 4.2; A. I. Korotkin, *Added
Masses of Ship Structures*, Springer, 2009, § 2.1).

.. note:: **Discrepancy with the reference paper.** Eq. (15) of [1] gives the
   rotational entry as ``rho pi (A^2 - B^2)^2 / 4``, twice the value above. The value 1/8 is confirmed
   independently by a plain panel solve (``tests/sleigh/test_added_inertia_panel.py``, within 0.5%), by the
   spectral boundary-integral solver (``tests/inertia/added/test_boundary_integral.py``, to 1e-10) and by
   the flat-plate limit ``rho pi A^4 / 8``. The paper's translational and coupling entries
   are right.

References
----------
.. [1] Yu. N. Fedorov and L. C. Garcia-Naranjo, "The hydrodynamic Chaplygin sleigh",
   J. Phys. A: Math. Theor. 43 (2010) 434013, arXiv:1004.4484.
"""

from __future__ import annotations

import numpy as np

from ..transport import transport_planar

__all__ = ["ellipse_added_inertia_principal", "ellipse_added_inertia"]


def ellipse_added_inertia_principal(semi_axes, density: float = 1.0) -> np.ndarray:
    """The added inertia about the centre in the principal axes (major axis first)."""
    major, minor = float(semi_axes[0]), float(semi_axes[1])
    rho_pi = density * np.pi
    return np.diag([rho_pi * (major**2 - minor**2) ** 2 / 8.0, rho_pi * minor**2, rho_pi * major**2])


def ellipse_added_inertia(semi_axes, density: float = 1.0, center=(0.0, 0.0), orientation: float = 0.0):
    """The added inertia of an ellipse about the body origin, in body axes.

    Parameters
    ----------
    semi_axes : (A, B)
        Semi-axes, the first along the major axis (``A >= B > 0``).
    density : float
        Fluid density (per unit area).
    center : (2,) array
        Body coordinates of the ellipse's centre.
    orientation : float
        Angle, counterclockwise, from the body axis E1 to the major axis. A sleigh's blade angle
        ``theta`` (from the major axis to E1) is ``-orientation``.

    With the centre at the origin this is eq. (15) of [1] with the rotational entry corrected (see the
    module note): for ``theta = -orientation``,
    ``M = rho pi (B^2 cos^2 theta + A^2 sin^2 theta)``, ``Z = rho pi (A^2 - B^2) sin(2 theta) / 2``,
    ``N = rho pi (A^2 cos^2 theta + B^2 sin^2 theta)``.
    """
    return transport_planar(ellipse_added_inertia_principal(semi_axes, density), center, orientation)
