"""Asymptotic data of the hydrodynamic Chaplygin sleigh (sections 3 and 4 of the reference paper)."""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

from .explicit import solution_constants
from .planar_inertia import PlanarInertia
from .special import cosh_minus_cos_over_sinh


def limit_radius(inertia: PlanarInertia) -> float | None:
    """Radius of both limit circles, ``r = |L1 / Z|`` (eq. rad); ``None`` for ``Z = 0`` (straight lines).

    It is ``|lim v1 / lim omega|`` along the line of equilibria ``L1 omega + Z v1 = 0``.
    """
    return abs(inertia.L1 / inertia.Z) if inertia.Z != 0.0 else None


def center_distance(inertia: PlanarInertia) -> float | None:
    """Distance between the centres of the two limit circles (Theorem 4.2, eq. E:distance_sqd).

    .. math::
        d^2 = \\frac{2\\pi D}{Z^2}\\,\\frac{\\alpha}{c_1^2+\\alpha^2}\\,
              \\frac{\\cosh(\\alpha\\pi) - \\cos(c_1\\pi)}{\\sinh(\\alpha\\pi)}

    evaluated without overflow for large ``|alpha|`` (see
    :func:`~hydrosleigh.sleigh.special.cosh_minus_cos_over_sinh`). Verified independently against the
    numerical limit positions of the point C (``tests/sleigh/test_asymptotics.py``). ``None`` when
    ``Z = 0``: the limit motions are then straight lines.
    """
    if inertia.Z == 0.0:
        return None
    k = solution_constants(inertia)
    alpha, c1 = k["alpha"], k["c1"]
    ratio = cosh_minus_cos_over_sinh(np.pi * alpha, np.pi * c1)  # same sign as alpha
    # divide by |Z| after the square root: Z**2 underflows for |Z| < 1e-154 while d ~ 1/|Z| is representable
    return float(np.sqrt(2.0 * np.pi * inertia.D * (alpha * ratio) / (c1**2 + alpha**2)) / abs(inertia.Z))


def has_invariant_measure(inertia: PlanarInertia) -> bool:
    """Smooth invariant measure of the reduced equations iff ``L1 = Z = 0`` (Proposition in section 3)."""
    return inertia.L1 == 0.0 and inertia.Z == 0.0


def rotation_name(omega: float) -> str | None:
    if omega > 0.0:
        return "counterclockwise"
    if omega < 0.0:
        return "clockwise"
    return None


@dataclass(frozen=True)
class Asymptotics:
    """The JSON contract of ``hydrosleigh asymptotics`` (DESIGN.md), as a frozen dataclass.

    Quantities that are undefined are ``None``: ``alpha..c2`` when ``L1 = Z = 0``; ``radius``,
    ``center_distance``, ``center_point`` when ``Z = 0``; ``turning_angle`` and ``loops`` unless ``Z = 0``
    and ``L1 != 0``. ``limit_rotation`` / ``past_rotation`` are the senses of rotation on the limit
    circles for ``t -> +inf`` / ``t -> -inf`` ("clockwise", "counterclockwise", or None for straight
    lines). ``stability_rate`` is ``E/D``: on the line of equilibria ``(omega, v1) = s (-Z, L1)`` the
    nonzero eigenvalue of the linearisation is ``-s E / D``. ``turning_angle`` is signed
    (``sigma c1 pi``) when initial data are given, otherwise its magnitude ``|c1| pi``.
    """

    J: float
    L1: float
    L2: float
    M: float
    N: float
    Z: float
    D: float
    E: float
    alpha: float | None
    beta: float | None
    c1: float | None
    c2: float | None
    radius: float | None
    center_point: tuple | None
    center_distance: float | None
    turning_angle: float | None
    loops: int | None
    limit_rotation: str | None
    past_rotation: str | None
    stability_rate: float | None
    has_invariant_measure: bool
    energy: float | None = None
    A: float | None = None
    sigma: int | None = None
    time_shift: float | None = None
    regime: str | None = None
    limit_centers: tuple | None = None

    def as_dict(self) -> dict:
        data = asdict(self)
        for key in ("center_point", "limit_centers"):
            if data[key] is not None:
                data[key] = np.asarray(data[key]).tolist()
        return data


def asymptotic_data(inertia: PlanarInertia) -> dict:
    """The initial-data-free fields of :class:`Asymptotics`."""
    k = solution_constants(inertia)
    Z, L1 = inertia.Z, inertia.L1
    none4 = {"alpha": None, "beta": None, "c1": None, "c2": None}
    turning = loops = None
    if Z == 0.0 and L1 != 0.0:
        turning = abs(k["c1"]) * np.pi
        loops = int(np.floor(turning / (2.0 * np.pi)))
    return dict(
        **inertia.as_dict(),
        D=inertia.D,
        E=inertia.E,
        **(k if k is not None else none4),
        radius=limit_radius(inertia),
        center_point=(0.0, -L1 / Z) if Z != 0.0 else None,
        center_distance=center_distance(inertia),
        turning_angle=turning,
        loops=loops,
        limit_rotation=rotation_name(-Z),  # lim omega = A alpha with alpha = -D Z / E
        past_rotation=rotation_name(Z),
        stability_rate=inertia.E / inertia.D if k is not None else None,
        has_invariant_measure=has_invariant_measure(inertia),
    )
