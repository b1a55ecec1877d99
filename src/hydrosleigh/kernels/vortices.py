"""A circular cylinder and N point vortices in an ideal fluid: the equations and their integrals, once.

Complex notation: the cylinder's centre ``Z``, its velocity ``V`` (both ``x + i y``), the vortices at
``z_k`` with strengths ``Gamma_k`` (counterclockwise positive), the body's own circulation ``Gamma_0``,
radius ``a``, fluid density ``rho``, ``m`` the body's mass per unit length and ``m_t = m + rho pi a^2``
(body plus added mass). With ``zeta_k = z_k - Z`` and the inverse points
``z_k^* = Z + a^2 / conj(zeta_k)``, the complex potential (fluid at rest at infinity) is, by Milne-Thomson's
circle theorem,

.. math::
    w(z) = -\\frac{a^2 V}{z - Z} + \\frac{\\Gamma_0}{2\\pi i}\\log(z - Z)
         + \\sum_k \\frac{\\Gamma_k}{2\\pi i}\\Big[\\log(z - z_k) - \\log(z - z_k^*) + \\log(z - Z)\\Big],

so each vortex moves with the flow less its own singular part (Helmholtz),
``conj(dz_j/dt) = d/dz [w - Gamma_j/(2 pi i) log(z - z_j)]`` at ``z_j``, and the body obeys the
conservation of the total linear impulse (Lamb, *Hydrodynamics*, art. 152; Saffman, *Vortex Dynamics*,
sect. 3.2: the impulse of a point vortex is ``-i rho Gamma z``; the translating cylinder's fluid impulse
is its added mass times ``V``)

.. math::
    P = m_t V - i\\rho\\Big[\\Gamma_0 Z + \\sum_k \\Gamma_k (z_k - z_k^* + Z)\\Big] = \\text{const},

which, with ``dz_k^*/dt = V - a^2 conj(dz_k/dt - V) / conj(zeta_k)^2``, is the explicit equation

.. math::
    m_t \\dot V = i\\rho\\Big[\\Gamma_0 V + \\sum_k \\Gamma_k\\Big(\\dot z_k
        + \\frac{a^2\\,\\overline{(\\dot z_k - V)}}{\\bar\\zeta_k^{\\,2}}\\Big)\\Big].

The term ``i rho Gamma_0 V`` is the Kutta--Joukowski force of the body's circulation. These are the
equations of Borisov, Mamaev and Ramodanov, "Motion of a circular cylinder and n point vortices in a
perfect fluid", Regul. Chaotic Dyn. 8 (2003) 449-462, and of Shashikanth, Marsden, Burdick and Kelly,
Phys. Fluids 14 (2002) 1214, written in the laboratory frame.

The energy is derived separately, from the fluid's kinetic energy: the body's ``m_t |V|^2 / 2`` plus the
Kirchhoff--Routh function of the vortices outside the circle, with the Green's function of the exterior
(with the circulation about the circle fixed) ``G = log|zeta_j - zeta_k| - log|zeta_j conj(zeta_k) - a^2|
+ log|zeta_j| + log|zeta_k|`` and its regular part ``R = 2 log|zeta| - log(|zeta|^2 - a^2)``. That the
equations above conserve it (to 1e-13 in the tests) is the independent check of both.

The angular impulse about the origin,

.. math::
    A = m_t\\,\\operatorname{Im}(\\bar Z V) - \\frac\\rho2\\Big[\\Gamma_0|Z|^2 + \\sum_k\\Gamma_k|z_k|^2\\Big]
        + \\rho a^2 \\sum_k \\Gamma_k \\operatorname{Re}\\frac{\\bar Z}{\\bar\\zeta_k},

is the invariant of the rotational symmetry; it reduces to the body's angular momentum plus the classical
vortex angular impulse as ``a -> 0``. Its form was identified by fitting invariant combinations along a
run and is then checked on independent runs (other densities, radii, masses and vortex numbers).

Every function takes the real state vector ``y = (X, Y, Vx, Vy, x_1..x_N, y_1..y_N)`` and the parameter
vector ``(a, m_t, rho, Gamma_0)`` with the strengths ``gammas``; nothing here validates input.
"""

from __future__ import annotations

import numpy as np

__all__ = [
    "unpack",
    "complex_potential",
    "vortex_velocities",
    "fluid_force",
    "cylinder_vortex_field",
    "bladed_velocity",
    "bladed_field",
    "bladed_energy",
    "cylinder_vortex_energy",
    "linear_impulse",
    "angular_impulse",
    "kirchhoff_field",
    "corotating_pair_rate",
    "thomson_polygon_rate",
]

_C = 1.0 / (2j * np.pi)


def unpack(y: np.ndarray, n: int):
    """``Z, V, z`` (complex) from the real state vector."""
    return y[0] + 1j * y[1], y[2] + 1j * y[3], y[4:4 + n] + 1j * y[4 + n:4 + 2 * n]


def _pair_sum(values_over_pairs: np.ndarray) -> np.ndarray:
    """Row sums of an (N, N) array without its diagonal."""
    out = values_over_pairs.copy()
    np.fill_diagonal(out, 0.0)
    return out.sum(axis=1)


def complex_potential(points, Z, V, z, radius, gamma0, gammas) -> np.ndarray:
    """``w`` of the module docstring at ``points`` (complex, outside the body); its imaginary part is the
    stream function, whose level lines are the streamlines of the flow at that instant."""
    points = np.asarray(points, dtype=complex)
    zeta = points - Z
    images = Z + radius * radius / np.conj(z - Z)
    w = -radius * radius * V / zeta + gamma0 * _C * np.log(zeta)
    for position, image, gamma in zip(z, images, gammas, strict=True):
        w = w + gamma * _C * (np.log(points - position) - np.log(points - image) + np.log(zeta))
    return w


def vortex_velocities(Z, V, z, radius, gamma0, gammas) -> np.ndarray:
    """``dz_j/dt`` of every vortex (complex): the flow of ``w`` at ``z_j`` less the vortex's own term."""
    zeta = z - Z
    images = Z + radius * radius / np.conj(zeta)
    separation = z[:, None] - z[None, :]
    np.fill_diagonal(separation, 1.0)  # masked below: a vortex does not move itself
    mutual = _pair_sum(gammas[None, :] * _C / separation)
    image_terms = (gammas[None, :] * _C * (1.0 / zeta[:, None] - 1.0 / (z[:, None] - images[None, :]))).sum(axis=1)
    conj_velocity = radius * radius * V / zeta**2 + gamma0 * _C / zeta + mutual + image_terms
    return np.conj(conj_velocity)


def fluid_force(Z, V, z, dz, radius, density, gamma0, gammas) -> complex:
    """The fluid's force on the cylinder beyond its added mass,
    ``i rho [Gamma_0 V + sum_k Gamma_k (dz_k/dt + a^2 conj(dz_k/dt - V) / conj(zeta_k)^2)]``: minus the rate
    of change of the vortex part of the impulse ``P`` (the module docstring)."""
    image_rate = gammas * (dz + radius * radius * np.conj(dz - V) / np.conj(z - Z) ** 2)
    return complex(1j * density * (gamma0 * V + image_rate.sum()))


def cylinder_vortex_field(y, radius, total_mass, density, gamma0, gammas) -> np.ndarray:
    """The right-hand side ``dy/dt`` of the cylinder and its vortices (see the module docstring)."""
    n = gammas.size
    Z, V, z = unpack(y, n)
    dz = vortex_velocities(Z, V, z, radius, gamma0, gammas)
    dV = fluid_force(Z, V, z, dz, radius, density, gamma0, gammas) / total_mass
    return np.concatenate([[V.real, V.imag, dV.real, dV.imag], dz.real, dz.imag])


def bladed_velocity(phi, u, omega, p1):
    """The centre's velocity ``V = u E1 - omega p1 E2`` of a bladed cylinder: the blade's contact point at
    body coordinates ``p = (p1, p2)`` from the centre (blade axes) then has no velocity across the blade."""
    e1 = np.exp(1j * phi)
    return u * e1 - omega * p1 * 1j * e1


def bladed_field(y, radius, total_mass, density, gamma0, gammas, body_inertia, p1) -> np.ndarray:
    """``dy/dt`` of the bladed cylinder among vortices, ``y = (X, Y, phi, u, omega, x_k, y_k)``.

    Lagrange--d'Alembert with the blade's reaction ``lambda E2`` at P (``E1 = e^{i phi}`` along the blade,
    ``u = V . E1``, ``V . E2 = -omega p1`` by the constraint, ``I`` the body's moment of inertia about its
    centre, which is also its centre of mass): ``m_t dV/dt = F + lambda E2`` and ``I omega' = lambda p1``
    (a circle feels no fluid torque about its centre) give

    .. math::
        \\dot u = \\frac{F\\cdot E_1}{m_t} - p_1\\omega^2, \\qquad
        \\dot\\omega = \\frac{p_1 (m_t u \\omega - F\\cdot E_2)}{I + m_t p_1^2},

    with ``F`` the :func:`fluid_force`. Without vortices and circulation this is the classical sleigh
    (``Z = 0``) with the total inertia of the body plus its added mass about P.
    """
    n = gammas.size
    phi, u, omega = y[2], y[3], y[4]
    Z = y[0] + 1j * y[1]
    z = y[5:5 + n] + 1j * y[5 + n:5 + 2 * n]
    e1 = np.exp(1j * phi)
    V = bladed_velocity(phi, u, omega, p1)
    dz = vortex_velocities(Z, V, z, radius, gamma0, gammas) if n else np.zeros(0, dtype=complex)
    force = fluid_force(Z, V, z, dz, radius, density, gamma0, gammas) if n else 1j * density * gamma0 * V
    along = (force * np.conj(e1)).real
    across = (force * np.conj(1j * e1)).real
    du = along / total_mass - p1 * omega * omega
    domega = p1 * (total_mass * u * omega - across) / (body_inertia + total_mass * p1 * p1)
    return np.concatenate([[V.real, V.imag, omega, du, domega], dz.real, dz.imag])


def bladed_energy(y, radius, total_mass, density, gamma0, gammas, body_inertia, p1) -> float:
    """``m_t |V|^2/2 + I omega^2/2`` plus the Kirchhoff--Routh function (conserved: the reaction does no work)."""
    n = gammas.size
    V = bladed_velocity(y[2], y[3], y[4], p1)
    cylinder_state = np.concatenate([y[0:2], [V.real, V.imag], y[5:5 + 2 * n]])
    spin = 0.5 * body_inertia * y[4] ** 2
    return cylinder_vortex_energy(cylinder_state, radius, total_mass, density, gamma0, gammas) + spin


def cylinder_vortex_energy(y, radius, total_mass, density, gamma0, gammas) -> float:
    """``m_t |V|^2 / 2`` plus the Kirchhoff--Routh function of the vortices outside the circle."""
    n = gammas.size
    Z, V, z = unpack(y, n)
    zeta = z - Z
    log_r = np.log(np.abs(zeta))
    distance = np.abs(zeta[:, None] - zeta[None, :])
    np.fill_diagonal(distance, 1.0)
    green = (np.log(distance) - np.log(np.abs(zeta[:, None] * np.conj(zeta)[None, :] - radius * radius))
             + log_r[:, None] + log_r[None, :])
    pairs = gammas[:, None] * gammas[None, :] * green
    np.fill_diagonal(pairs, 0.0)
    regular = 2.0 * log_r - np.log(np.abs(zeta) ** 2 - radius * radius)
    routh = -density / (4.0 * np.pi) * (pairs.sum() + (gammas**2 * regular).sum())
    routh -= density / (2.0 * np.pi) * gamma0 * (gammas * log_r).sum()
    return float(0.5 * total_mass * abs(V) ** 2 + routh)


def linear_impulse(y, radius, total_mass, density, gamma0, gammas) -> complex:
    """``P = m_t V - i rho [Gamma_0 Z + sum_k Gamma_k (z_k - z_k^* + Z)]`` (conserved)."""
    Z, V, z = unpack(y, gammas.size)
    images = Z + radius * radius / np.conj(z - Z)
    return complex(total_mass * V - 1j * density * (gamma0 * Z + (gammas * (z - images + Z)).sum()))


def angular_impulse(y, radius, total_mass, density, gamma0, gammas) -> float:
    """The angular impulse ``A`` of the module docstring (conserved)."""
    Z, V, z = unpack(y, gammas.size)
    zeta = z - Z
    body = total_mass * (np.conj(Z) * V).imag
    vortices = -0.5 * density * (gamma0 * abs(Z) ** 2 + (gammas * np.abs(z) ** 2).sum())
    images = density * radius * radius * (gammas * (np.conj(Z) / np.conj(zeta)).real).sum()
    return float(body + vortices + images)


def kirchhoff_field(z: np.ndarray, gammas: np.ndarray) -> np.ndarray:
    """The classical N-vortex system in the unbounded plane: ``conj(dz_j/dt) = sum_k Gamma_k/(2 pi i (z_j - z_k))``
    (Kirchhoff 1876; Saffman, *Vortex Dynamics*, sect. 7.1)."""
    separation = z[:, None] - z[None, :]
    np.fill_diagonal(separation, 1.0)
    return np.conj(_pair_sum(gammas[None, :] * _C / separation))


def corotating_pair_rate(gamma1, gamma2, distance):
    """Angular velocity ``(Gamma_1 + Gamma_2) / (2 pi d^2)`` of two vortices a distance ``d`` apart."""
    return (gamma1 + gamma2) / (2.0 * np.pi * distance**2)


def thomson_polygon_rate(gamma, count, circumradius):
    """Angular velocity ``Gamma (N - 1) / (4 pi R^2)`` of N equal vortices on a regular polygon (Thomson 1883)."""
    return gamma * (count - 1) / (4.0 * np.pi * circumradius**2)
