"""Added inertia of an ellipsoid in an unbounded ideal fluid: Lamb's closed forms.

For the ellipsoid ``x^2/a^2 + y^2/b^2 + z^2/c^2 = 1`` (Lamb, *Hydrodynamics*, 6th ed., 1932, §§ 114-115;
Newman, *Marine Hydrodynamics*, § 4.15; Korotkin, *Added Masses of Ship Structures*, § 3.1)

.. math::
    \\alpha_0 = abc\\int_0^\\infty\\frac{d\\lambda}{(a^2+\\lambda)\\Delta}
              = \\tfrac23\\,abc\\,R_D(b^2, c^2, a^2), \\qquad
    \\Delta = \\sqrt{(a^2+\\lambda)(b^2+\\lambda)(c^2+\\lambda)},

and cyclically ``beta_0``, ``gamma_0``, with ``alpha_0 + beta_0 + gamma_0 = 2`` (``R_D`` is Carlson's
symmetric integral, :func:`scipy.special.elliprd`). About the centre, in the principal axes,

.. math::
    m_{x} = \\frac{\\alpha_0}{2-\\alpha_0}\\,\\rho V, \\qquad
    I_{x} = \\frac{\\rho V}{5}\\,\\frac{(b^2-c^2)^2(\\gamma_0-\\beta_0)}{2(b^2-c^2)+(b^2+c^2)(\\beta_0-\\gamma_0)},
    \\qquad V = \\tfrac43\\pi abc,

and cyclically. Writing ``alpha_0 = abc q_a`` (``q_a = 2/3 R_D(b^2, c^2, a^2)``), dividing out ``abc``
and using ``alpha_0 + beta_0 + gamma_0 = 2`` gives forms that stay finite and free of cancellation in
the limits:

.. math::
    m_x = \\tfrac43\\pi\\rho\\,\\frac{\\alpha_0}{q_b + q_c}, \\qquad
    I_x = \\tfrac4{15}\\pi\\rho\\,\\frac{(b^2-c^2)^2(\\gamma_0-\\beta_0)}
              {(b^2-c^2)\\,q_a + 2b^2 q_b - 2c^2 q_c},

exact for the sphere (``m = rho V / 2``, ``I = 0``), spheroids (``I = 0`` about the axis of symmetry) and
the elliptic disk ``c = 0`` (``gamma_0 = 2``, ``c^2 q_c = 0``; the circular disk of radius R has
``m_z = 8 rho R^3 / 3`` and ``I_x = I_y = 16 rho R^5 / 45``, Lamb § 108).
"""

from __future__ import annotations

import numpy as np

from ..transport import transport_spatial

__all__ = ["ellipsoid_coefficients", "ellipsoid_added_inertia_principal", "ellipsoid_added_inertia"]


def _reduced_coefficients(semi_axes) -> np.ndarray:
    """``q_i = alpha_i / (abc)`` for each axis (``inf`` for a zero semi-axis)."""
    from scipy.special import elliprd  # lazily: scipy.special costs a tenth of a second at import

    squares = np.asarray(semi_axes, dtype=np.float64) ** 2
    q = np.full(3, np.inf)
    for i in range(3):
        if squares[i] > 0.0:
            j, k = (i + 1) % 3, (i + 2) % 3
            q[i] = 2.0 / 3.0 * elliprd(squares[j], squares[k], squares[i])
    return q


def ellipsoid_coefficients(semi_axes) -> np.ndarray:
    """Lamb's ``(alpha_0, beta_0, gamma_0)``; they sum to 2 (a zero semi-axis takes the whole 2)."""
    a, b, c = (float(s) for s in semi_axes)
    q = _reduced_coefficients(semi_axes)
    if np.all(np.isfinite(q)):
        return a * b * c * q
    return np.where(np.isfinite(q), 0.0, 2.0)


def ellipsoid_added_inertia_principal(semi_axes, density: float = 1.0) -> np.ndarray:
    """The 6x6 added inertia about the centre, in the principal axes, (omega, V) order (Lamb § 115)."""
    s = np.asarray(semi_axes, dtype=np.float64)
    squares = s**2
    q = _reduced_coefficients(s)
    alpha = ellipsoid_coefficients(s)
    s2q = np.where(squares > 0.0, squares * np.where(np.isfinite(q), q, 0.0), 0.0)  # s^2 q, 0 at s = 0
    translation, rotation = np.zeros(3), np.zeros(3)
    for i in range(3):
        j, k = (i + 1) % 3, (i + 2) % 3
        translation[i] = 4.0 / 3.0 * np.pi * density * alpha[i] / (q[j] + q[k])
        split = squares[j] - squares[k]
        if split != 0.0 and np.isfinite(q[i]):
            denominator = split * q[i] + 2.0 * s2q[j] - 2.0 * s2q[k]
            rotation[i] = 4.0 / 15.0 * np.pi * density * split**2 * (alpha[k] - alpha[j]) / denominator
    return np.diag(np.concatenate([rotation, translation]))


def ellipsoid_added_inertia(semi_axes, density: float = 1.0, center=(0.0, 0.0, 0.0), rotation=None):
    """The 6x6 added inertia about the body origin in body axes, (omega, V) order.

    Parameters
    ----------
    semi_axes : (a, b, c)
        Non-negative, at most one zero.
    density : float
        Fluid density.
    center : (3,)
        Body coordinates of the centre.
    rotation : (3, 3), optional
        Columns: the ``a, b, c`` axes in body coordinates.
    """
    return transport_spatial(ellipsoid_added_inertia_principal(semi_axes, density), center, rotation)
