"""Closed forms of the driven planar sleigh (rotor torque, losses, external forces), written once.

The body momentum of the sleigh with a rotor about the vertical is ``mu = I' xi + sigma e_omega``
(:mod:`hydrosleigh.models.rotor`). With the blade constraint ``v2 = 0`` and ``K = L1 omega + Z v1``
(the momentum ``p2``), the omega- and v1-rows of the forced EPS equations (eq. (10) of [1]; planar
``ad*``: ``k' = -v1 p2``, ``p1' = omega p2``) read

.. math::
    J_e\\dot\\omega - L_2\\dot v_1 = -v_1 K + f_\\omega - u, \\qquad
    -L_2\\dot\\omega + M\\dot v_1 = \\omega K + f_1 ,

where ``u`` is the reaction of the rotor on the body: ``u = tau`` (the motor torque) and ``J_e = J - J_r``
when the torque is the input, ``u = J_r theta''`` and ``J_e = J`` when the rotor's angle is prescribed
(``J`` is the locked inertia). Solving with ``D_e = J_e M - L_2^2``:

.. math::
    \\dot\\omega = \\frac{K(L_2\\omega - Mv_1) + M(f_\\omega - u) + L_2 f_1}{D_e}, \\qquad
    \\dot v_1 = \\frac{K(J_e\\omega - L_2 v_1) + L_2(f_\\omega - u) + J_e f_1}{D_e},

which are eq. (16) of [1] when ``u = f = 0``. The third row fixes the multiplier. On any orbit of period
``T`` the averages ``<.>`` of the two rows and of the energy ``H_e = 1/2(J_e omega^2 + M v1^2 -
2 L2 omega v1)`` (whose rate is ``omega f_omega + v1 f_1 - u omega``) vanish:

.. math::
    L_1\\langle\\omega^2\\rangle + Z\\langle\\omega v_1\\rangle + \\langle f_1\\rangle = 0, \\qquad
    L_1\\langle\\omega v_1\\rangle + Z\\langle v_1^2\\rangle - \\langle f_\\omega\\rangle + \\langle u\\rangle = 0,

.. math::
    \\langle f_\\omega\\omega + f_1 v_1\\rangle - \\langle u\\omega\\rangle = 0 .

With diagonal losses ``f = -(c_omega omega, c_1 v1)`` and no other force the first gives the mean speed
``<v1> = (L1 <omega^2> + Z <omega v1>) / c_1`` and the third ``-<u omega> = c_omega <omega^2> + c_1 <v1^2>``
(the power the rotor feeds the body equals the losses).

References
----------
.. [1] Yu. N. Fedorov and L. C. Garcia-Naranjo, "The hydrodynamic Chaplygin sleigh",
   J. Phys. A: Math. Theor. 43 (2010) 434013, arXiv:1004.4484.
"""

from __future__ import annotations

from ._jit import jit
from .sleigh import reduced_determinant

__all__ = ["driven_sleigh_rhs", "driven_sleigh_jacobian", "driven_sleigh_energy", "balance_residuals"]


@jit
def driven_sleigh_rhs(omega, v1, u, f_omega, f_1, J, L1, L2, M, Z):
    """``(omega', v1')`` of the driven sleigh (module docstring; ``J`` is the effective ``J_e``)."""
    D = reduced_determinant(J, L2, M)
    K = L1 * omega + Z * v1
    d_omega = (K * (L2 * omega - M * v1) + M * (f_omega - u) + L2 * f_1) / D
    d_v1 = (K * (J * omega - L2 * v1) + L2 * (f_omega - u) + J * f_1) / D
    return d_omega, d_v1


@jit
def driven_sleigh_jacobian(omega, v1, dfw_dw, dfw_dv, df1_dw, df1_dv, J, L1, L2, M, Z):
    """The Jacobian of :func:`driven_sleigh_rhs` in ``(omega, v1)``, given the force's Jacobian entries.

    Returns ``(a11, a12, a21, a22)`` with ``a12 = d omega' / d v1`` and so on.
    """
    D = reduced_determinant(J, L2, M)
    K = L1 * omega + Z * v1
    g1 = L2 * omega - M * v1
    g2 = J * omega - L2 * v1
    a11 = (L1 * g1 + K * L2 + M * dfw_dw + L2 * df1_dw) / D
    a12 = (Z * g1 - K * M + M * dfw_dv + L2 * df1_dv) / D
    a21 = (L1 * g2 + K * J + L2 * dfw_dw + J * df1_dw) / D
    a22 = (Z * g2 - K * L2 + L2 * dfw_dv + J * df1_dv) / D
    return a11, a12, a21, a22


@jit
def driven_sleigh_energy(omega, v1, J, L2, M):
    """``H_e = 1/2 (J_e omega^2 + M v1^2 - 2 L2 omega v1)``, the body and fluid energy without the rotor's spin."""
    return 0.5 * (J * omega * omega + M * v1 * v1 - 2.0 * L2 * omega * v1)


def balance_residuals(means: dict, L1: float, Z: float) -> dict:
    """The three balance laws on a periodic orbit (module docstring), from the orbit's averages.

    ``means`` holds the averages ``omega2, omega_v1, v1_2, u, u_omega, f_omega, f_1, f_power``
    (``f_power = <f_omega omega + f_1 v1>``). Returns the residuals, each zero on an exact orbit, under the
    keys ``longitudinal``, ``angular`` and ``power``.
    """
    return {
        "longitudinal": L1 * means["omega2"] + Z * means["omega_v1"] + means["f_1"],
        "angular": L1 * means["omega_v1"] + Z * means["v1_2"] - means["f_omega"] + means["u"],
        "power": means["f_power"] - means["u_omega"],
    }
