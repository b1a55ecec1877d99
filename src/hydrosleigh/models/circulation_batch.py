"""Batch asymptotic data with circulation: :func:`hydrosleigh.batch.asymptotics` with ``circulation=``.

The fields are those of :meth:`hydrosleigh.PlanarSleigh.asymptotics` with circulation, one ``(n,)`` array
each, from the kernels of :mod:`hydrosleigh.kernels.circulation_data` (NumPy on arrays, or their numba
compilation record by record). Conventions (``nan`` where the single-case value is ``None``):

- ``motion``: int8 codes into :data:`MOTIONS` (``-1`` without initial data, where the single case has
  ``None``); at ``kappa c1 = 0`` the zero-circulation regime under its circulation name (a transition is
  ``"asymptotic"``).
- ``critical_energy`` ``D (kappa c1)^2 / (2E)`` (``0`` at ``kappa c1 = 0``; ``nan`` for ``E = 0``, where
  every motion is periodic); ``period``, ``rotation_per_period``; ``drift_center_x/_y`` (the point a
  periodic path turns about) or ``drift_velocity_x/_y`` (its mean velocity when the rotation per period
  is a multiple of ``2 pi``); ``past_radius``, ``future_radius``.
- Rows with ``kappa c1 != 0``: the fields of the sleigh without circulation that do not describe the
  motion (``radius``, ``center_point_x/_y``, ``turning_angle``, ``loops``) are ``nan``;
  ``limit_rotation`` / ``past_rotation`` are the senses on the limit circles (0 where none);
  ``center_distance`` and ``past_center_*`` / ``limit_center_*`` are those of the limit circles of the
  motion with circulation; ``energy``, ``A``, ``sigma`` (the arc of an asymptotic motion, else ``nan``),
  ``time_shift`` (``-psi0/rate``, asymptotic and critical) are the circulation's and ``regime`` is ``-1``
  (see ``motion``).
- Rows with ``kappa c1 = 0`` keep every other field bit for bit.

A periodic or asymptotic motion whose quadrature would need more than
:data:`hydrosleigh.kernels.circulation_data.MAX_PANELS` panels (within about 1e-13 of the critical energy)
has ``nan`` drift or centre fields, where the single case raises. The centres of a critical motion (measure
zero) come from the single-case contour quadrature
(:func:`hydrosleigh.kernels.circulation_paths.limit_centers`) in both engines.
"""

from __future__ import annotations

import numpy as np

from ..errors import HydrosleighError
from ..kernels import circulation as kc
from ..kernels import circulation_data as kd
from ..kernels import circulation_paths as kp
from ..kernels import sleigh as ks
from ..kernels._jit import compiled
from ..sleigh import validation as v
from ..sleigh.engine import evaluate, select_engine
from ..sleigh.records import Regime

__all__ = ["MOTIONS", "NO_MOTION", "CIRCULATION_FIELDS", "with_circulation"]

#: ``motion`` codes of the batch: those of :data:`hydrosleigh.kernels.circulation.MOTIONS` and "all-equilibria".
MOTIONS = (*kc.MOTIONS, "all-equilibria")
NO_MOTION = -1
CIRCULATION_FIELDS = ("motion", "critical_energy", "period", "rotation_per_period", "drift_center_x",
                      "drift_center_y", "drift_velocity_x", "drift_velocity_y", "past_radius", "future_radius")
# zero-circulation regime code (hydrosleigh.sleigh.records.Regime) -> motion code, by the single case's names
_ZERO_CHI = np.array([MOTIONS.index(kp.ZERO_CHI_MOTION[Regime.from_code(code).value]) for code in range(len(Regime))],
                     dtype=np.int8)
_REPLACED = ("radius", "center_point_x", "center_point_y", "center_distance", "turning_angle", "loops")
_INITIAL = ("energy", "A", "sigma", "time_shift", "past_center_x", "past_center_y", "limit_center_x",
            "limit_center_y")
_COLUMN = {name: k for k, name in enumerate(kd.DATA_FIELDS)}


def _finite(value, name: str) -> np.ndarray:
    try:
        array = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise HydrosleighError(f"{name} must be a number or an array of numbers") from exc
    bad = ~np.isfinite(array)
    if np.any(bad):
        index = np.unravel_index(int(np.argmax(bad)), array.shape) if array.ndim else ()
        raise HydrosleighError(f"{name}{list(index) if index else ''} must be finite, got {array[index]!r}")
    return array


def _inputs(inertias, circulation, density, conformal_center, initial):
    """Validated, broadcast ``(n, 3, 3)`` tensors, ``chi = rho Gamma c1`` ``(n,)`` and initial data."""
    tensors = v.flat_tensors(inertias).reshape(-1, 3, 3)
    gamma = _finite(circulation, "circulation")
    rho = _finite(density, "density")
    if np.any(rho < 0.0):
        raise HydrosleighError("density must be non-negative")
    centre = _finite(conformal_center, "conformal_center")
    if centre.ndim == 0 or centre.shape[-1] != 2:
        raise HydrosleighError(f"conformal_center must be two numbers (c1, c2) or an (n, 2) array, got shape "
                               f"{centre.shape}")
    shapes = [tensors.shape[:1], gamma.shape, rho.shape, centre.shape[:-1]]
    shapes += [np.shape(value) for value in initial if value is not None]
    try:
        shape = np.broadcast_shapes(*shapes)
    except ValueError as exc:
        raise HydrosleighError(f"circulation, density, conformal_center, the tensors and the initial data do not "
                               f"broadcast together: shapes {shapes}") from exc
    if len(shape) != 1:
        raise HydrosleighError(f"circulation, density and conformal_center broadcast to shape {shape}; the batch "
                               "takes one axis of cases")
    chi = np.broadcast_to(rho * gamma * centre[..., 0], shape).astype(np.float64)
    initial = [None if value is None else np.broadcast_to(np.asarray(value, dtype=np.float64), shape)
               for value in initial]
    return np.broadcast_to(tensors, shape + (3, 3)), chi, initial


def with_circulation(asymptotics, inertias, circulation, density, conformal_center, omega0, v10, phi0, x0, y0,
                     engine: str) -> dict[str, np.ndarray]:
    """The batch asymptotic data with circulation (module docstring); ``asymptotics`` is
    :func:`hydrosleigh.batch.asymptotics`, which gives the fields without circulation."""
    given = omega0 is not None
    tensors, chi, initial = _inputs(inertias, circulation, density, conformal_center, (omega0, v10, phi0, x0, y0))
    out = _base(asymptotics, tensors, chi, initial, engine) if given else asymptotics(tensors, engine=engine)
    n = chi.size
    constants = tuple(out[name] for name in ("J", "L1", "L2", "M", "Z"))
    out["critical_energy"] = evaluate(kc.critical_energy, "numpy", *constants, chi)
    out["critical_energy"] = np.where(np.isfinite(out["critical_energy"]), out["critical_energy"], np.nan)
    for name in CIRCULATION_FIELDS[2:]:
        out[name] = np.full(n, np.nan)
    out["motion"] = np.full(n, NO_MOTION, dtype=np.int8)
    if given:
        out["motion"] = _ZERO_CHI[out["regime"]]
        round_limits = (out["regime"] == ks.TRANSITION) | (out["regime"] == ks.EQUILIBRIUM)
        out["past_radius"] = np.where(round_limits, out["radius"], np.nan)
        out["future_radius"] = out["past_radius"].copy()
    rows = np.flatnonzero(chi != 0.0)
    if rows.size == 0:
        return out
    for name in _REPLACED:
        out[name][rows] = np.nan
    out["limit_rotation"][rows] = 0
    out["past_rotation"][rows] = 0
    if not given:
        out["motion"][rows] = NO_MOTION
        return out
    table = _data(tuple(c[rows] for c in constants), chi[rows], tuple(a[rows] for a in initial),
                  select_engine(engine, rows.size, "circulation"))
    _fill(out, rows, table)
    return out


def _base(asymptotics, tensors, chi, initial, engine: str) -> dict:
    """The fields without circulation: every row's initial-data-free fields, and the initial-data fields
    of the rows with ``kappa c1 = 0`` (computed on those rows only: the others are the circulation's)."""
    out = asymptotics(tensors, engine=engine)
    zero = np.flatnonzero(chi == 0.0)
    some = zero if zero.size else np.arange(1)  # without such rows one row gives the fields' names and types
    part = asymptotics(tensors[some], *(a[some] for a in initial), engine=engine)
    n = chi.size
    for name, values in part.items():
        if name not in out or not np.array_equal(values, out[name][some], equal_nan=True):
            column = np.zeros(n, dtype=values.dtype) if values.dtype.kind in "biu" else np.full(n, np.nan)
            column[zero] = values[: zero.size] if zero.size else values[:0]
            out[name] = column
    return out


def _fill(out: dict, rows: np.ndarray, table: np.ndarray) -> None:
    """Write the kernel's columns ``table`` ``(23, m)`` into the fields of the rows ``rows``."""
    column = lambda name: table[_COLUMN[name]]  # noqa: E731
    out["motion"][rows] = column("motion").astype(np.int8)
    out["regime"][rows] = -1
    for name in CIRCULATION_FIELDS[2:] + _INITIAL:  # critical_energy: set for every row
        out[name][rows] = column(name)
    out["limit_rotation"][rows] = column("limit_rotation").astype(np.int8)
    out["past_rotation"][rows] = column("past_rotation").astype(np.int8)
    out["center_distance"][rows] = np.hypot(column("limit_center_x") - column("past_center_x"),
                                            column("limit_center_y") - column("past_center_y"))


def _data(constants, chi, initial, engine: str) -> np.ndarray:
    """:data:`hydrosleigh.kernels.circulation_data.DATA_FIELDS` of the records, ``(23, m)``."""
    args = (*constants, chi, *initial)
    if engine == "numba":
        table = np.empty((len(kd.DATA_FIELDS), chi.size))
        compiled(kd.data_rows)(*(np.ascontiguousarray(a) for a in args), kd.NODES, kd.WEIGHTS, table)
    else:
        table = np.array(evaluate(kd.closed_fields, "numpy", *args), dtype=np.float64)
        _quadratures(table, args)
    _critical_centres(table, args)
    return table


def _groups(table: np.ndarray, motion: int, column: str):
    """``(panels, indices)`` of the records of ``motion`` grouped by their panel count in ``column``."""
    col = table[_COLUMN[column]]
    chosen = (table[0] == motion) & (col > 0.0) & (col <= kd.MAX_PANELS)
    for count in np.unique(col[chosen]):
        yield int(count), np.flatnonzero(chosen & (col == count))


def _quadratures(table: np.ndarray, args) -> None:
    """The NumPy engine's integrals: records with equal panel counts at once."""
    J, L1, L2, M, Z, chi, omega0, v10, phi0, x0, y0 = args
    prm = evaluate(kc.phase, "numpy", J, L1, L2, M, Z, chi, omega0, v10)
    for panels, i in _groups(table, kc.PERIODIC, "period_panels"):
        p = [np.asarray(a)[i] for a in prm[1:]]
        dz = kd.integral_on_nodes(True, p, p[3], p[3] + 2.0 * np.pi, panels)
        drift = evaluate(kd.drift, "numpy", table[_COLUMN["period"], i], table[_COLUMN["rotation_per_period"], i],
                         *dz, phi0[i], x0[i], y0[i])
        for k, name in enumerate(("drift_center_x", "drift_center_y", "drift_velocity_x", "drift_velocity_y")):
            table[_COLUMN[name], i] = drift[k]
    for side, name in ((-1.0, "past"), (1.0, "future")):
        target = "past_center" if side < 0.0 else "limit_center"
        for panels, i in _groups(table, kc.ASYMPTOTIC, f"{name}_panels"):
            p = [np.asarray(a)[i] for a in prm[1:]]
            re, im = kd.integral_on_nodes(False, p, kd.window_start(p[3]), np.full(i.size, side * kd.PSI_CUT), panels)
            ox, oy = evaluate(kd.centre_offset, "numpy", side, *p)
            table[_COLUMN[f"{target}_x"], i], table[_COLUMN[f"{target}_y"], i] = kd.to_plane(
                re + ox, im + oy, phi0[i], x0[i], y0[i])


def _critical_centres(table: np.ndarray, args) -> None:
    """The limit centres of critical motions, by the single-case contour quadrature."""
    J, L1, L2, M, Z, chi, omega0, v10, phi0, x0, y0 = args
    for i in np.flatnonzero(table[0] == kc.CRITICAL):
        prm = kc.parameters(J[i], L1[i], L2[i], M[i], Z[i], chi[i], omega0[i], v10[i])
        try:
            centres = kp.limit_centers(prm)
        except HydrosleighError:
            continue
        if centres is not None:
            for name, centre in zip(("past_center", "limit_center"), centres, strict=True):
                table[_COLUMN[f"{name}_x"], i], table[_COLUMN[f"{name}_y"], i] = kd.to_plane(
                    centre.real, centre.imag, phi0[i], x0[i], y0[i])
