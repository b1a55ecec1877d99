"""Closed forms of the blade's realisations: anisotropic friction and large normal inertia.

The planar body has the total tensor ``[[J, -L2, L1], [-L2, M, Z], [L1, Z, N]]`` (section 3 of [1]) and
the Kirchhoff equations ``k' = v2 p1 - v1 p2``, ``p1' = omega p2``, ``p2' = -omega p1 + f2`` with
``mu = (k, p1, p2) = I xi``. The nonholonomic sleigh is ``v2 = 0`` with ``f2 = lambda`` the blade
reaction; the friction realisation is ``f2 = -chi v2`` with no constraint; the vakonomic one is the limit
``N -> infinity`` with ``f2 = 0``. Every function broadcasts over NumPy arrays; none validates its input.

Derivations (checked in ``tests/realisation``):

* **Reaction.** On ``v2 = 0``, ``p2 = L1 omega + Z v1`` and ``lambda = p2' + omega p1``; with eq. (16)
  of [1] for ``(omega', v1')`` this is :func:`blade_reaction`.
* **Slow manifold.** The friction force acts on ``p2`` only, so ``(k, p1)`` are slow variables with no
  ``1/chi`` term, and ``v2`` relaxes at the rate ``chi / N_eff``, ``N_eff = det I / D``. Balancing
  ``-chi v2 = p2' + omega p1`` on the slow manifold gives ``v2 = -lambda / chi + O(chi^-2)``; the reduced
  equations of ``(k, p1)`` with this ``v2`` (:func:`slow_momentum_rhs`) have an ``O(chi^-2)`` vector
  field error. From data with ``v2(0) = 0`` the initial layer is ``v2 += (lambda_0 / chi)
  exp(-chi t / N_eff)`` (:func:`initial_layer`); ``(k, p1)`` are continuous through it.
* **Limit circles with friction** (``Z != 0``). On the line of equilibria ``(omega, v1) = s (-Z, L1)``
  of the ideal sleigh ``p2 = 0`` and ``lambda = omega p1 = -K s^2`` with ``K = Z (L2 Z + M L1)``. The
  energy is ``H = E s^2 / 2`` and ``dH/dt = -chi v2^2 = -K^2 s^4 / chi``, so (:func:`circle_amplitude`)

  .. math:: s(t) = \\frac{s_0}{\\sqrt{1 + 2K^2 s_0^2 t / (\\chi E)}},\\qquad
            H(t) = \\frac{H_0}{1 + t/\\tau},\\quad \\tau = \\frac{\\chi E^2}{4K^2H_0}.

  The quasi-steady balance of the three momentum equations gives ``v2 = K s^2 / chi`` and
  ``p2 = K^3 s^2 / (chi E Z^2)``, hence the radius of the circle (:func:`circle_radius`)
  ``r = |L1/Z + Q s / (chi Z^2)|`` with ``Q = K^3 / (E Z^2) - N K``.
* **Classical limit** (``Z = 0``, ``L1 != 0``). The limits are straight lines ``omega = 0``; with
  ``lambda = ((L1^2 - D) / L1) omega'`` the energy lost is ``chi^-1 int lambda^2 dt``, integrated in
  closed form along the energy ellipse (:func:`straight_line_energy_loss`).
* **Vakonomic limit.** ``I^-1`` is analytic in ``1/N`` and tends to ``diag(A^-1, 0)`` with
  ``A = [[J, -L2], [-L2, M]]``: the Kirchhoff equations tend to ``v2 = 0``, ``(omega, v1) = A^-1 (k, p1)``,
  ``k' = -v1 p2``, ``p1' = omega p2``, ``p2' = -omega p1`` (:func:`vakonomic_rhs`), with ``p2`` a free
  variable: ``p2 - (L1 omega + Z v1)`` is the vakonomic multiplier (Kozlov [2]).

References
----------
.. [1] Yu. N. Fedorov and L. C. Garcia-Naranjo, "The hydrodynamic Chaplygin sleigh",
   J. Phys. A: Math. Theor. 43 (2010) 434013, arXiv:1004.4484.
.. [2] V. V. Kozlov, "Realization of nonintegrable constraints in classical mechanics",
   Sov. Phys. Dokl. 28 (1983) 735-737.
.. [3] J. Eldering, "Realizing nonholonomic dynamics as limit of friction forces",
   Regul. Chaotic Dyn. 21 (2016) 390-409, arXiv:1603.00369.
"""

from __future__ import annotations

import numpy as np

from .sleigh import line_energy, reduced_determinant

__all__ = [
    "blade_reaction",
    "effective_normal_inertia",
    "slow_momentum_rhs",
    "slow_velocities",
    "initial_layer",
    "circle_constants",
    "circle_amplitude",
    "circle_radius",
    "straight_line_energy_loss",
    "vakonomic_rhs",
]


def blade_reaction(J, L1, L2, M, Z, omega, v1):
    """The blade reaction ``lambda`` of the ideal sleigh at ``(omega, v1)`` (``p2' = -omega p1 + lambda``).

    .. math:: \\lambda = \\frac{(L_1\\omega + Zv_1)(Zk - L_1p_1)}{D} + \\omega p_1,\\qquad
              k = J\\omega - L_2v_1,\\; p_1 = Mv_1 - L_2\\omega,

    i.e. ``d/dt (L1 omega + Z v1) + omega p1`` with eq. (16) of [1].
    """
    D = reduced_determinant(J, L2, M)
    k = J * omega - L2 * v1
    p1 = M * v1 - L2 * omega
    return (L1 * omega + Z * v1) * (Z * k - L1 * p1) / D + omega * p1


def effective_normal_inertia(J, L1, L2, M, N, Z):
    """``N_eff = det I / D = 1 / (I^-1)_33``: the inertia met by the normal velocity ``v2``.

    ``v2`` relaxes at the rate ``chi / N_eff`` under the friction ``-chi v2``.
    """
    D = reduced_determinant(J, L2, M)
    det = N * D - line_energy(J, L1, L2, M, Z)
    return det / D


def slow_velocities(J, L1, L2, M, N, Z, k, p1, v2):
    """``(omega, v1, p2)`` from ``(k, p1)`` and ``v2``: rows 1, 2 of ``mu = I xi`` solved for (omega, v1)."""
    D = reduced_determinant(J, L2, M)
    a, b = k - L1 * v2, p1 - Z * v2
    omega = (M * a + L2 * b) / D
    v1 = (L2 * a + J * b) / D
    return omega, v1, L1 * omega + Z * v1 + N * v2


def slow_momentum_rhs(J, L1, L2, M, N, Z, chi, k, p1):
    """The first-order slow-manifold equations of the friction sleigh in the slow momenta ``(k, p1)``.

    With ``(omega0, v10) = A^-1 (k, p1)``, ``v2 = -lambda(omega0, v10) / chi``, and ``(omega, v1, p2)``
    from ``(k, p1, v2)``:

    .. math:: \\dot k = v_2p_1 - v_1p_2,\\qquad \\dot p_1 = \\omega p_2 .

    Returns ``(k', p1', omega, v1, v2)``. The vector field is that of the friction sleigh on its slow
    manifold up to ``O(chi^-2)``.
    """
    D = reduced_determinant(J, L2, M)
    omega0 = (M * k + L2 * p1) / D
    v10 = (L2 * k + J * p1) / D
    v2 = -blade_reaction(J, L1, L2, M, Z, omega0, v10) / chi
    omega, v1, p2 = slow_velocities(J, L1, L2, M, N, Z, k, p1, v2)
    return v2 * p1 - v1 * p2, omega * p2, omega, v1, v2


def initial_layer(J, L1, L2, M, N, Z, chi, reaction0, t):
    """The leading initial-layer term of ``v2`` from data with ``v2(0) = 0``:
    ``(lambda_0 / chi) exp(-chi t / N_eff)`` (it cancels the slow-manifold value ``-lambda_0/chi`` at 0)."""
    rate = chi / effective_normal_inertia(J, L1, L2, M, N, Z)
    return reaction0 / chi * np.exp(-rate * np.maximum(t, 0.0))


def circle_constants(J, L1, L2, M, N, Z):
    """``(E, K, Q)`` of the friction sleigh near its limit circles (module docstring).

    ``E = J Z^2 + 2 L1 L2 Z + M L1^2`` (eq. (19) of [1]), ``K = Z (L2 Z + M L1)`` (the reaction on the
    circle is ``-K s^2``), ``Q = K^3 / (E Z^2) - N K`` (the first-order change of the radius).
    """
    E = line_energy(J, L1, L2, M, Z)
    K = Z * (L2 * Z + M * L1)
    return E, K, K**3 / (E * Z * Z) - N * K


def circle_amplitude(E, K, chi, s0, t):
    """``s(t) = s0 / sqrt(1 + 2 K^2 s0^2 t / (chi E))`` on the drifting circle ``(omega, v1) ~ s (-Z, L1)``.

    The energy is ``E s^2 / 2``; ``H(t) t -> chi E^2 / (4 K^2)`` whatever the initial data.
    """
    return s0 / np.sqrt(1.0 + 2.0 * K * K * s0 * s0 * t / (chi * E))


def circle_radius(L1, Z, Q, chi, s):
    """Radius of the quasi-steady circle at amplitude ``s``: ``|L1/Z + Q s / (chi Z^2)| + O(chi^-2)``."""
    return np.abs(L1 / Z + Q * s / (chi * Z * Z))


def straight_line_energy_loss(J, L1, L2, M, chi, omega0, v10):
    """Energy lost by the friction sleigh with ``Z = 0`` on its way to a straight line, to ``O(chi^-1)``.

    .. math:: \\Delta H = \\frac{(L_1^2 - D)^2}{3\\chi |L_1| D^2}
              \\Big[(2HM)^{3/2} - \\sigma (2HM - D\\omega_0^2)^{3/2}\\Big]

    with ``H`` the energy and ``sigma = +1`` when ``|omega|`` decreases at ``t = 0``
    (``L1 (L2 omega0 - M v10) < 0``), ``-1`` when it first rises to ``sqrt(2HM/D)``. It is
    ``chi^-1 int_0^inf lambda^2 dt`` with ``lambda = ((L1^2 - D)/L1) omega'`` and
    ``|omega'| = (|L1|/D) |omega| sqrt(2HM - D omega^2)`` on the energy ellipse. ``omega0 = 0`` is an
    equilibrium (no loss).
    """
    D = reduced_determinant(J, L2, M)
    H = 0.5 * (J * omega0 * omega0 + M * v10 * v10 - 2.0 * L2 * omega0 * v10)
    top = (2.0 * H * M) ** 1.5
    rest = np.maximum(2.0 * H * M - D * omega0 * omega0, 0.0) ** 1.5
    sigma = np.where(L1 * (L2 * omega0 - M * v10) < 0.0, 1.0, -1.0)
    loss = (L1 * L1 - D) ** 2 / (3.0 * chi * np.abs(L1) * D * D) * (top - sigma * rest)
    return np.where(omega0 == 0.0, 0.0, loss)


def vakonomic_rhs(J, L2, M, k, p1, p2):
    """The vakonomic sleigh (limit ``N -> infinity`` of the Kirchhoff equations with ``p2`` finite):

    .. math:: \\dot k = -v_1p_2,\\qquad \\dot p_1 = \\omega p_2,\\qquad \\dot p_2 = -\\omega p_1,\\qquad
              (\\omega, v_1) = A^{-1}(k, p_1),\\; v_2 = 0.

    Returns ``(k', p1', p2', omega, v1)``.
    """
    D = reduced_determinant(J, L2, M)
    omega = (M * k + L2 * p1) / D
    v1 = (L2 * k + J * p1) / D
    return -v1 * p2, omega * p2, -omega * p1, omega, v1
