"""The momenta and the reaction of the blade along the explicit solution, in closed form (section 3 of [1]_).

With the blade constraint ``v2 = 0`` the momenta ``(k, p1, p2) = I (omega, v1, 0)`` are
``k = J omega - L2 v1``, ``p1 = M v1 - L2 omega``, ``p2 = L1 omega + Z v1``, and the last equation of
eq. (14) of [1]_, ``p2' = -omega p1 + lambda``, gives the multiplier

.. math:: \\lambda = \\dot p_2 + \\omega p_1 = L_1\\dot\\omega + Z\\dot v_1 + \\omega(Mv_1 - L_2\\omega).

Along the explicit solution (eq. (20) of [1]_, ``T = A t + tau0``) the line coordinate is exact:
``L1 omega + Z v1 = A sigma sqrt(D) sech T`` (``L1 alpha + Z beta = 0`` and ``L1 c1 + Z c2 = sqrt D`` by
eq. (21)), and eq. (16) gives ``L1 omega' + Z v1' = (L1 omega + Z v1)(omega (L1 L2 + Z J) - v1 (M L1 + Z L2))
/ D = -A^2 sigma sqrt(D) sech T tanh T`` (the bracket is ``-A D tanh T``, its ``sech`` part cancels by
eq. (21)). Hence, with ``omega = A u_omega``, ``v1 = A u_v1`` (:func:`~hydrosleigh.kernels.sleigh.unit_velocities`),

.. math:: p_2 = A\\sigma\\sqrt D\\,\\operatorname{sech}T, \\qquad
          \\lambda = A^2\\big(u_\\omega(Mu_{v_1} - L_2u_\\omega) - \\sigma\\sqrt D\\,\\mathrm{sech}\\,T\\tanh T\\big)
          = \\omega p_1 - A p_2 \\tanh T,

free of the cancellation of ``L1 omega + Z v1`` near the line of equilibria. On uniform motions
(``omega, v1`` constant, on the line or with ``L1 = Z = 0``) the same formulas hold with ``A = 1``,
``u = (omega, v1)`` and ``sech T = 0``. ``J, L1, L2, M, Z, sqrt D`` are those of the tensor the momenta are
wanted in (the multiplier scales with it). Checked against the generic EPS engine
(:meth:`hydrosleigh.eps.EPSSystem.multipliers`) in ``tests/sleigh/test_fast_paths.py``.

References
----------
.. [1] Yu. N. Fedorov and L. C. Garcia-Naranjo, "The hydrodynamic Chaplygin sleigh",
   J. Phys. A: Math. Theor. 43 (2010) 434013, arXiv:1004.4484.
"""

from __future__ import annotations

from ._jit import jit

__all__ = ["blade_fields", "blade_momenta", "blade_reaction"]


@jit
def blade_fields(J, L2, M, A, sigma, root_D, omega, v1, sech, tanh):
    """``(k, p1, p2, lambda)`` at the velocities ``(omega, v1) = A (u_omega, u_v1)`` of the explicit solution
    at ``T`` (``sech T``, ``tanh T``): ``I (omega, v1, 0)`` with ``p2`` in closed form, and the multiplier of
    the blade constraint ``v2 = 0`` as ``omega p1 - A p2 tanh T`` (eq. (14) of [1]_, module docstring). The one
    source of both; on arrays it takes eleven passes over the data (the two forms below took seventeen)."""
    k, p1, p2 = J * omega - L2 * v1, M * v1 - L2 * omega, A * sigma * root_D * sech
    return k, p1, p2, omega * p1 - A * (p2 * tanh)


@jit
def blade_momenta(J, L2, M, A, sigma, root_D, u_omega, u_v1, sech):
    """``(k, p1, p2)`` at ``(omega, v1) = A (u_omega, u_v1)`` (:func:`blade_fields`)."""
    return blade_fields(J, L2, M, A, sigma, root_D, A * u_omega, A * u_v1, sech, 0.0)[:3]


@jit
def blade_reaction(L2, M, A, sigma, root_D, u_omega, u_v1, tanh, sech):
    """The multiplier ``lambda`` at ``(omega, v1) = A (u_omega, u_v1)`` (:func:`blade_fields`)."""
    return blade_fields(0.0, L2, M, A, sigma, root_D, A * u_omega, A * u_v1, sech, tanh)[3]
