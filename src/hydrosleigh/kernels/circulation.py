"""Closed forms of the planar hydrodynamic Chaplygin sleigh with circulation (broadcasting, no validation).

Notation: the total tensor ``J, L1, L2, M, N, Z`` about the contact point P in blade axes (section 3 of
[1]), ``D = M J - L2^2``, ``E = J Z^2 + 2 L1 L2 Z + M L1^2``, ``kappa = rho Gamma`` and ``(c_1, c_2)`` the
conformal centre C of the profile relative to P in blade axes.

**Force.** The Kutta--Joukowski force ``kappa e3 x V_C`` at C, ``V_C = (v1 - omega c2, v2 + omega c1)``,
has torque ``kappa (c1 v1 + c2 v2)`` about P: a gyroscopic covector ``f = S xi``,

.. math:: S = \\kappa\\begin{pmatrix} 0 & c_1 & c_2\\\\ -c_1 & 0 & -1\\\\ -c_2 & 1 & 0\\end{pmatrix},
          \\qquad \\langle S\\xi, \\xi\\rangle = 0 .

**Reduced equations.** With ``v2 = 0`` the momenta are ``k = J omega - L2 v1``, ``p1 = M v1 - L2 omega``
and the first two EPS equations read ``k' = -v1 (p2 - chi)``, ``p1' = omega (p2 - chi)`` with
``p2 = L1 omega + Z v1`` and ``chi = kappa c1`` (``c2`` only enters the reaction of the blade). Solving
for the velocities,

.. math::
    \\dot\\omega = \\tfrac1D W\\,(L_2\\omega - Mv_1), \\qquad
    \\dot v_1 = \\tfrac1D W\\,(J\\omega - L_2v_1), \\qquad W = L_1\\omega + Zv_1 - \\chi ,

eq. (16) of [1] with its factor ``L1 omega + Z v1`` shifted by ``chi``. The energy
``H = (J omega^2 - 2 L2 omega v1 + M v1^2)/2`` is conserved (``H' = omega k' + v1 p1' = 0``), and so is
nothing else in general: the field is ``x' = (W/D) Omega K x`` with ``K`` the 2x2 energy matrix and
``Omega`` the rotation by +90 degrees. Equilibria: the *shifted line* ``W = 0`` and the origin.

**Explicit motion.** A ``K``-orthonormal basis ``e1, e2`` with ``Omega K e1 = -sqrt(D) e2`` and
``n . e1 = 0`` (``n = (L1, Z)``) is ``e1 = (-Z, L1)/sqrt(E)``,
``e2 = (Z L2 + M L1, L1 L2 + Z J)/sqrt(D E)`` (for ``E = 0``: ``e1 = (1, 0)/sqrt(J)``,
``e2 = -(L2, J)/sqrt(J D)``). On the energy ellipse ``x = sqrt(2H)(e1 cos theta + e2 sin theta)`` the
reduced equations become Adler's equation

.. math:: \\dot\\theta = \\nu - A\\sin\\theta, \\qquad \\nu = \\frac{\\chi}{\\sqrt D}, \\qquad
          A = \\frac{\\sqrt{2HE}}{D}

(``A`` is the amplitude of eq. (20) of [1]). Hence three regimes, separated by the critical energy
``H_c = D chi^2 / (2E)`` at which the shifted line touches the ellipse (``A = |nu|``):

* ``A < |nu|`` (periodic): ``Omega_p = sqrt(nu^2 - A^2)``, ``psi = Omega_p (t - t0)``, period
  ``2 pi / Omega_p``, ``theta = s (pi/2 - eta)`` with ``s = sign nu``, ``mu = |nu|`` and
  ``cos eta = (A + mu cos psi)/(mu + A cos psi)``, ``sin eta = -Omega_p sin psi/(mu + A cos psi)``;
* ``A > |nu|`` (asymptotic): ``lambda = sqrt(A^2 - nu^2)``, ``psi = lambda (t - t0)``, arc
  ``sigma = sign W``, ``theta = sigma (pi/2 - eta)`` with
  ``cos eta = (A sech psi + sigma nu)/(A + sigma nu sech psi)``,
  ``sin eta = lambda tanh psi/(A + sigma nu sech psi)``; ``theta`` runs from ``pi - asin(nu/A)`` to
  ``asin(nu/A)``, the two equilibria of the ellipse on the shifted line;
* ``A = |nu|`` (critical): ``psi = A (t - t0)``, ``theta = s(-pi/2 + 2 arctan psi)``, a homoclinic loop
  from the point of tangency back to it, approached like ``1/t``.

The heading follows from two quadratures done exactly: ``int sin theta dt = (nu t - Delta theta)/A``
and, since ``d/dt log theta' = -A cos theta``, ``int cos theta dt = -(1/A) log(theta'(t)/theta'(0))``.
With ``chi = 0`` they reduce to eqs. (20)-(22) of [1].

References
----------
.. [1] Yu. N. Fedorov and L. C. Garcia-Naranjo, "The hydrodynamic Chaplygin sleigh",
   J. Phys. A: Math. Theor. 43 (2010) 434013, arXiv:1004.4484.
.. [2] Yu. N. Fedorov, L. C. Garcia-Naranjo and J. Vankerschaver, "The motion of the 2D hydrodynamic
   Chaplygin sleigh in the presence of circulation", Discrete Contin. Dyn. Syst. A 33 (2013) 4017-4040,
   arXiv:1201.5054.
.. [3] J. Vankerschaver, E. Kanso and J. E. Marsden, "The dynamics of a rigid body in potential flow
   with circulation", Regul. Chaotic Dyn. 15 (2010) 606-629, arXiv:1003.0080.
"""

from __future__ import annotations

import numpy as np

__all__ = [
    "gyroscopic_matrix",
    "reduced_rhs",
    "energy",
    "critical_energy",
    "tangent_point",
]


def gyroscopic_matrix(kappa, c1, c2):
    """The matrix ``S`` of the Kutta--Joukowski force ``f = S xi`` (module docstring), ``(..., 3, 3)``.

    .. math:: S = \\kappa\\begin{pmatrix} 0 & c_1 & c_2\\\\ -c_1 & 0 & -1\\\\ -c_2 & 1 & 0\\end{pmatrix}
    """
    kappa, c1, c2 = np.broadcast_arrays(*(np.asarray(a, dtype=np.float64) for a in (kappa, c1, c2)))
    out = np.zeros(kappa.shape + (3, 3))
    out[..., 0, 1], out[..., 0, 2] = kappa * c1, kappa * c2
    out[..., 1, 0], out[..., 2, 0] = -kappa * c1, -kappa * c2
    out[..., 1, 2], out[..., 2, 1] = -kappa, kappa
    return out


def reduced_rhs(J, L1, L2, M, Z, chi, omega, v1):
    """``(omega', v1')`` of the reduced equations with circulation (module docstring).

    .. math:: \\dot\\omega = \\tfrac1D W(L_2\\omega - Mv_1),\\quad \\dot v_1 = \\tfrac1D W(J\\omega - L_2v_1),
              \\quad W = L_1\\omega + Zv_1 - \\kappa c_1
    """
    D = M * J - L2 * L2
    factor = (L1 * omega + Z * v1 - chi) / D
    return factor * (L2 * omega - M * v1), factor * (J * omega - L2 * v1)


def energy(J, L2, M, omega, v1):
    """``H = (J omega^2 - 2 L2 omega v1 + M v1^2) / 2``."""
    return 0.5 * (J * omega * omega + M * v1 * v1 - 2.0 * L2 * omega * v1)


def critical_energy(J, L1, L2, M, Z, chi):
    """``H_c = D chi^2 / (2E)``: the minimum of ``H`` on the shifted line ``L1 omega + Z v1 = chi``.

    Below it the motion is periodic, above it asymptotic; ``inf`` when ``E = 0`` and ``chi != 0`` (every
    motion periodic), ``0`` when ``chi = 0`` (every motion asymptotic, as without circulation).
    """
    D = M * J - L2 * L2
    E = J * Z * Z + 2.0 * L1 * L2 * Z + M * L1 * L1
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(chi == 0.0, 0.0, np.where(E > 0.0, 0.5 * D * chi * chi / np.where(E > 0, E, 1.0), np.inf))


def tangent_point(J, L1, L2, M, Z, chi):
    """The point of the shifted line closest to the origin in the energy metric, where it touches the
    critical ellipse: ``(omega, v1) = (chi / E) (M L1 + L2 Z, L1 L2 + J Z)`` (requires ``E > 0``).

    The shifted line is ``tangent_point + s (-Z, L1)``; at that point the nonzero eigenvalue of the
    linearisation is ``-s E / D``, as without circulation.
    """
    E = J * Z * Z + 2.0 * L1 * L2 * Z + M * L1 * L1
    return chi * (M * L1 + L2 * Z) / E, chi * (L1 * L2 + J * Z) / E
