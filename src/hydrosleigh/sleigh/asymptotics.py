"""Asymptotic data of the hydrodynamic Chaplygin sleigh (sections 3 and 4 of [1]_).

Every quantity is a kernel of :mod:`hydrosleigh.kernels.sleigh`
(:func:`~hydrosleigh.kernels.sleigh.asymptotic_fields`), evaluated on the tensor divided by a power of two
near its largest entry: the scale-free quantities are then those of the tensor at any scale, and ``D``,
``E`` and the stability rate are scaled back (:func:`check_scale` refuses scales at which they are not
representable).

References
----------
.. [1] Yu. N. Fedorov and L. C. Garcia-Naranjo, "The hydrodynamic Chaplygin sleigh",
   J. Phys. A: Math. Theor. 43 (2010) 434013, arXiv:1004.4484.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np

from ..errors import InertiaError
from ..kernels import sleigh as ks
from .planar_inertia import PlanarInertia, check_line_energy

__all__ = ["ASYMPTOTIC_NAMES", "Asymptotics", "asymptotic_data", "center_distance", "check_scale",
           "has_invariant_measure", "limit_radius", "rotation_name"]

# the order of hydrosleigh.kernels.sleigh.asymptotic_fields
ASYMPTOTIC_NAMES = ("D", "E", "alpha", "beta", "c1", "c2", "radius", "center_y", "center_distance",
                    "turning_angle", "loops", "limit_rotation", "stability_rate", "has_invariant_measure")


def _fields(inertia: PlanarInertia) -> dict:
    n = inertia.normalised
    # as hydrosleigh.sleigh.engine.evaluate: the branches a kernel's where discards may divide by zero or
    # overflow (Theorem 4.2's c1^2 for Z = 0 and |L1| ~ 1e-154, where the distance is NaN)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        values = ks.asymptotic_fields(*(np.float64(v) for v in (n.J, n.L1, n.L2, n.M, n.Z)))
    return dict(zip(ASYMPTOTIC_NAMES, values, strict=True))


def _none(value) -> float | None:
    return None if math.isnan(value) else float(value)


def limit_radius(inertia: PlanarInertia) -> float | None:
    """Radius of both limit circles, ``r = |L1 / Z|`` (eq. (18) of [1]_); ``None`` for ``Z = 0`` (straight
    lines). It is ``|lim v1 / lim omega|`` along the line of equilibria ``L1 omega + Z v1 = 0``."""
    return _none(_fields(inertia)["radius"])


def center_distance(inertia: PlanarInertia) -> float | None:
    """Distance between the centres of the two limit circles (Theorem 4.2, eq. (25) of [1]_).

    .. math::
        d^2 = \\frac{2\\pi D}{Z^2}\\,\\frac{\\alpha}{c_1^2+\\alpha^2}\\,
              \\frac{\\cosh(\\alpha\\pi) - \\cos(c_1\\pi)}{\\sinh(\\alpha\\pi)}

    (:func:`~hydrosleigh.kernels.sleigh.center_distance`), without overflow for large ``|alpha|`` and with
    ``|Z|`` dividing after the root. Verified independently against the numerical limit positions of the
    point C (``tests/sleigh/test_asymptotics.py``). ``None`` when ``Z = 0``: the limit motions are then
    straight lines.
    """
    return _none(_fields(inertia)["center_distance"])


def has_invariant_measure(inertia: PlanarInertia) -> bool:
    """Smooth invariant measure of the reduced equations iff ``L1 = Z = 0`` (Proposition in section 3 of [1]_)."""
    return bool(ks.has_invariant_measure(inertia.L1, inertia.Z))


def check_scale(D, E, scale, name: str = "inertia") -> None:
    """Refuse tensors at whose scale ``D ~ scale^2`` or ``E ~ scale^3`` is not representable in float64
    (the motion is scale-free, these two numbers are not); ``D, E`` are those of the normalised tensor,
    scalars or arrays.

    Raises
    ------
    InertiaError
        Naming ``name`` (with the index for arrays) and the scale.
    """
    D, E, scale = (np.asarray(v, dtype=np.float64) for v in (D, E, scale))
    with np.errstate(over="ignore", under="ignore", invalid="ignore"):
        big_D, big_E = D * scale * scale, E * scale * scale * scale
        tiny = np.finfo(np.float64).tiny
        bad = ~np.isfinite(big_D) | ~np.isfinite(big_E) | (big_D < tiny) | ((E != 0.0) & (np.abs(big_E) < tiny))
    if np.any(bad):
        i = int(np.argmax(np.ravel(bad)))
        where = f"{name}[{i}]" if np.ndim(bad) else name
        raise InertiaError(f"{where}: at the scale {float(np.ravel(scale)[i]):.3g} of its entries D (~ scale^2) or "
                           "E (~ scale^3) of section 3 is not representable in float64; the motion does not depend "
                           "on the scale: divide the tensor by a constant")


def rotation_name(code) -> str | None:
    """``"counterclockwise"`` for ``+1``, ``"clockwise"`` for ``-1``, ``None`` (straight lines) for 0."""
    if code > 0.0:
        return "counterclockwise"
    if code < 0.0:
        return "clockwise"
    return None


@dataclass(frozen=True)
class Asymptotics:
    """The JSON contract of ``hydrosleigh asymptotics``, as a frozen dataclass.

    Quantities that are undefined are ``None``: ``alpha..c2`` when ``L1 = Z = 0``; ``radius``,
    ``center_distance``, ``center_point`` when ``Z = 0``; ``turning_angle`` and ``loops`` unless ``Z = 0``
    and ``L1 != 0``. ``limit_rotation`` / ``past_rotation`` are the senses of rotation on the limit
    circles for ``t -> +inf`` / ``t -> -inf`` ("clockwise", "counterclockwise", or None for straight
    lines). ``stability_rate`` is ``E/D``: on the line of equilibria ``(omega, v1) = s (-Z, L1)`` the
    nonzero eigenvalue of the linearisation is ``-s E / D``. ``turning_angle`` is signed
    (``sigma c1 pi``) when initial data are given, otherwise its magnitude ``|c1| pi``.

    With circulation (``PlanarSleigh(..., circulation=...)``): ``motion`` ("periodic", "asymptotic",
    "critical", "equilibrium", "rest", "all-equilibria"), ``critical_energy`` ``D (kappa c1)^2/(2E)``,
    ``period``, ``rotation_per_period``, ``drift_center`` (the point a periodic path turns about) or
    ``drift_velocity`` (its mean velocity when the rotation per period is a multiple of ``2 pi``),
    ``past_radius`` and ``future_radius`` (:func:`hydrosleigh.kernels.circulation_paths.asymptotic_fields`).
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
    # with circulation (issue 11; hydrosleigh.kernels.circulation_paths.asymptotic_fields)
    motion: str | None = None
    critical_energy: float | None = None
    period: float | None = None
    rotation_per_period: float | None = None
    drift_center: tuple | None = None
    drift_velocity: tuple | None = None
    past_radius: float | None = None
    future_radius: float | None = None

    def as_dict(self) -> dict:
        data = asdict(self)
        for key in ("center_point", "limit_centers", "drift_center", "drift_velocity"):
            if data[key] is not None:
                data[key] = np.asarray(data[key]).tolist()
        return data


def asymptotic_data(inertia: PlanarInertia) -> dict:
    """The initial-data-free fields of :class:`Asymptotics`.

    Raises
    ------
    InertiaError
        When ``D`` or ``E`` is not representable at the tensor's scale (:func:`check_scale`).
    """
    f = _fields(inertia)
    scale = inertia.normalised.scale
    check_line_energy(f["E"])
    check_scale(f["D"], f["E"], scale)
    loops = _none(f["loops"])
    centre = _none(f["center_y"])
    return dict(
        **inertia.as_dict(),
        D=float(f["D"]) * scale**2,
        E=float(f["E"]) * scale**3,
        **{name: _none(f[name]) for name in ("alpha", "beta", "c1", "c2", "radius")},
        center_point=(0.0, centre) if centre is not None else None,
        center_distance=_none(f["center_distance"]),
        turning_angle=_none(f["turning_angle"]),
        loops=int(loops) if loops is not None else None,
        limit_rotation=rotation_name(f["limit_rotation"]),
        past_rotation=rotation_name(-f["limit_rotation"]),
        stability_rate=None if math.isnan(f["stability_rate"]) else float(f["stability_rate"]) * scale,
        has_invariant_measure=bool(f["has_invariant_measure"]),
    )
