"""Many planar sleighs at once: exact trajectories and asymptotic data over arrays of tensors.

Every function here is the vectorised twin of a single-case one and agrees with it to 1e-12
(``tests/test_batch.py``):

- :func:`trajectories` -- :meth:`hydrosleigh.PlanarSleigh.trajectory` (``method="exact"``): the explicit
  solution (eqs. sol, pars and phi's of the reference paper) and the quadrature of the point C
  (:mod:`hydrosleigh.sleigh.trajectory`), for ``n`` tensors and initial data on a shared time grid;
- :func:`asymptotics` -- :meth:`hydrosleigh.PlanarSleigh.asymptotics`: one array per field of
  :class:`hydrosleigh.sleigh.Asymptotics` (eqs. pars, rad, E:def_E, Theorem 4.2), NaN where the
  single-case value is ``None``.

Tensors are ``(n, 3, 3)`` arrays in the layout of DESIGN.md, ``[[J, -L2, L1], [-L2, M, Z], [L1, Z, N]]``,
validated once per call (finite, symmetric, positive definite by the criterion of
:class:`~hydrosleigh.PlanarInertia`); an error names the offending index. The generic 3D engine in batch
is :mod:`hydrosleigh.batch_eps`.

Both functions take ``engine="auto" | "numpy" | "numba"``: the NumPy code (cache-sized blocks for the
asymptotic data; solutions grouped by panel need, under a node budget, for the trajectories) is the
reference; the optional extra ``[fast]`` (numba) compiles the same formulas
(:mod:`hydrosleigh._batch_numba`, :mod:`hydrosleigh.sleigh._fast`), used by ``"auto"`` for batches of at
least :data:`NUMBA_THRESHOLD` records or samples when numba is installed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ._validate import time_grid
from .errors import HydrosleighError, InertiaError, OptionalDependencyError
from .sleigh.explicit import ON_LINE_TOLERANCE
from .sleigh.trajectory import (
    GAUSS_NODES,
    GAUSS_WEIGHTS,
    MAX_PANEL_WIDTH,
    PHASE_PER_PANEL,
    T_CUT,
    numba_available,
    panel_widths,
    transition_configuration_arrays,
    transition_state_arrays,
    uniform_positions,
)

# regime codes of BatchTrajectories.regime, in the order of REGIMES
REGIMES = ("transition", "equilibrium", "all-equilibria", "rest")
TRANSITION, EQUILIBRIUM, ALL_EQUILIBRIA, REST = range(4)
# the sense of rotation of limit_rotation / past_rotation as numbers
ROTATION_CODES = {1: "counterclockwise", -1: "clockwise", 0: None}
_SPD_RTOL = 1e-10  # as hydrosleigh._validate.symmetric_positive_definite
_CHUNK_ELEMENTS = 1 << 17  # (cases x samples) per kernel call: bounded memory, cache-friendly
_BLOCK = 16384  # rows per block of the asymptotic data: temporaries stay in cache


# -- input validation -----------------------------------------------------------------------------------
def _inertia_array(inertias) -> np.ndarray:
    try:
        m = np.asarray(inertias, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise InertiaError("inertias must be an (n, 3, 3) array of numbers") from exc
    if m.ndim != 3 or m.shape[1:] != (3, 3) or m.shape[0] == 0:
        raise InertiaError(f"inertias must have shape (n, 3, 3) with n >= 1, got {m.shape}")
    return np.ascontiguousarray(m).reshape(-1, 9)


def _blocks(n: int):
    for start in range(0, n, _BLOCK):
        yield slice(start, min(start + _BLOCK, n))


def _check_block(f: np.ndarray, start: int) -> None:
    """Validate rows ``f`` ``(b, 9)`` (flattened tensors, global index ``start + row``).

    Finite; symmetric to ``1e-10`` of the largest entry; positive definite with
    ``lambda_min > 1e-10 lambda_max`` as :meth:`PlanarInertia.from_matrix` requires (see
    :func:`_check_entries`, :func:`_check_definite`).
    """
    _check_entries(f, start)
    J, M, N = f[:, 0], f[:, 4], f[:, 8]
    L2, L1, Z = -0.5 * (f[:, 1] + f[:, 3]), 0.5 * (f[:, 2] + f[:, 6]), 0.5 * (f[:, 5] + f[:, 7])
    D = M * J - L2**2
    _check_definite(f, start, J, M, N, D, J * Z**2 + 2.0 * L1 * L2 * Z + M * L1**2)


_LOWER, _UPPER = [3, 6, 7], [1, 2, 5]  # flat indices of the entries below and above the diagonal


def _check_entries(f: np.ndarray, start: int) -> None:
    """Finite, and symmetric to ``1e-10`` of the row's largest entry (exactly symmetric rows pass at once)."""
    if not math.isfinite(float(f.sum())):  # a NaN or an infinity (or an overflowing sum): find the row
        _reject(~np.isfinite(f).all(axis=1), start, "inertias[{}] must be finite")
    lower, upper = f[:, _LOWER], f[:, _UPPER]
    if np.array_equal(lower, upper):
        return
    asymmetry = np.abs(lower - upper).max(axis=1)
    scale = np.abs(f).max(axis=1)
    _reject(asymmetry > _SPD_RTOL * np.maximum(scale, np.finfo(float).tiny), start, "inertias[{}] is not symmetric")


def _check_definite(f, start, J, M, N, D, E) -> None:
    """Positive definite as :meth:`PlanarInertia.from_matrix` requires. The Sylvester test (``J > 0``,
    ``D > 0``, ``det = N D - E > 0``, with ``lambda_min / lambda_max >= det / trace^3``) clears the
    well-conditioned rows; eigenvalues are computed only for the doubtful ones."""
    trace = J + M + N
    clear = (J > 0.0) & (D > 0.0) & (N * D - E > (1e3 * _SPD_RTOL) * (trace * trace * trace))
    if clear.all():
        return
    doubtful = np.flatnonzero(~clear)
    m = f[doubtful].reshape(-1, 3, 3)
    eig = np.linalg.eigvalsh(0.5 * (m + m.transpose(0, 2, 1)))
    bad = (eig[:, 0] <= _SPD_RTOL * np.maximum(eig[:, -1], 0.0)) | (eig[:, 0] <= 0.0)
    if np.any(bad):
        k = int(np.argmax(bad))
        raise InertiaError(f"inertias[{start + int(doubtful[k])}] is not positive definite "
                           f"(smallest eigenvalue {eig[k, 0]:.6g})")


def inertia_components(inertias) -> dict[str, np.ndarray]:
    """Validate ``(n, 3, 3)`` tensors (see :func:`_check_block`) and read ``J, L1, L2, M, N, Z`` (each
    ``(n,)``) off their symmetrised rows.

    Raises
    ------
    InertiaError
        Naming the first offending index.
    """
    f = _inertia_array(inertias)
    for block in _blocks(f.shape[0]):
        _check_block(f[block], block.start)
    return {"J": f[:, 0].copy(), "L1": 0.5 * (f[:, 2] + f[:, 6]), "L2": -0.5 * (f[:, 1] + f[:, 3]),
            "M": f[:, 4].copy(), "N": f[:, 8].copy(), "Z": 0.5 * (f[:, 5] + f[:, 7])}


def _reject(bad: np.ndarray, start: int, message: str) -> None:
    if np.any(bad):
        raise InertiaError(message.format(start + int(np.argmax(bad))))


def _per_case(value, n: int, name: str) -> np.ndarray:
    """A scalar or an ``(n,)`` array of finite floats, broadcast to ``(n,)``."""
    try:
        array = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise HydrosleighError(f"{name} must be a number or an array of {n} numbers") from exc
    if array.ndim > 1 or (array.ndim == 1 and array.shape[0] != n):
        raise HydrosleighError(f"{name} must be a number or have shape ({n},), got shape {array.shape}")
    bad = ~np.isfinite(np.broadcast_to(array, (n,)))
    if np.any(bad):
        raise HydrosleighError(f"{name}[{int(np.argmax(bad))}] must be finite")
    return np.broadcast_to(array, (n,)).copy()


# -- the explicit solution, vectorised ---------------------------------------------------------------------
def _constants(c: dict) -> dict[str, np.ndarray]:
    """``D, E`` and ``alpha, beta, c1, c2`` of eq. (pars) (NaN where ``E = 0``, i.e. ``L1 = Z = 0``)."""
    J, L1, L2, M, Z = c["J"], c["L1"], c["L2"], c["M"], c["Z"]
    D = M * J - L2**2
    E = J * Z**2 + 2.0 * L1 * L2 * Z + M * L1**2
    with np.errstate(divide="ignore", invalid="ignore"):
        safe_E = np.where(E == 0.0, np.nan, E)
        root_d = np.sqrt(D)
        return {
            "D": D,
            "E": E,
            "alpha": -D * Z / safe_E,
            "beta": D * L1 / safe_E,
            "c1": root_d * (Z * L2 + M * L1) / safe_E,
            "c2": root_d * (L1 * L2 + Z * J) / safe_E,
        }


def _solution(c: dict, k: dict, omega0: np.ndarray, v10: np.ndarray) -> dict[str, np.ndarray]:
    """``energy, A, sigma, tau0, regime`` as :func:`hydrosleigh.sleigh.explicit_solution` finds them."""
    J, L1, L2, M, Z, D, E = c["J"], c["L1"], c["L2"], c["M"], c["Z"], k["D"], k["E"]
    energy = 0.5 * (J * omega0**2 + M * v10**2 - 2.0 * L2 * omega0 * v10)
    A = np.where(energy > 0.0, np.sqrt(np.maximum(2.0 * energy * E, 0.0)) / D, 0.0)
    A = np.where(E == 0.0, 0.0, A)
    safe_A = np.where(A > 0.0, A, 1.0)
    signed_sech = (L1 * omega0 + Z * v10) / (safe_A * np.sqrt(D))
    tanh0 = ((Z * L2 + M * L1) * v10 - (L1 * L2 + Z * J) * omega0) / (safe_A * D)
    regime = np.full(omega0.shape, TRANSITION, dtype=np.int8)
    regime[np.abs(signed_sech) <= ON_LINE_TOLERANCE] = EQUILIBRIUM
    regime[A == 0.0] = REST
    regime[E == 0.0] = ALL_EQUILIBRIA
    moving = regime == TRANSITION
    sigma = np.where(moving, np.where(signed_sech > 0.0, 1.0, -1.0), 0.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        tau0 = np.where(moving, np.arcsinh(tanh0 / np.abs(signed_sech)), 0.0)
    return {"energy": energy, "A": A, "sigma": sigma, "tau0": tau0, "regime": regime}


# -- trajectories ---------------------------------------------------------------------------------------
@dataclass(frozen=True, eq=False)
class BatchTrajectories:
    """Exact motions of ``n`` sleighs sampled on a shared grid ``t`` of ``m`` times.

    Attributes
    ----------
    t : (m,) array
    omega, v1, phi, x, y : (n, m) arrays
        Body velocities, heading and the position of the contact point P.
    energy, A, sigma, tau0 : (n,) arrays
        The constants of the explicit solution (``sigma`` as float: ``+-1``, 0 off the transition).
    regime : (n,) int8 array
        Index into :data:`REGIMES`.
    """

    t: np.ndarray
    omega: np.ndarray
    v1: np.ndarray
    phi: np.ndarray
    x: np.ndarray
    y: np.ndarray
    energy: np.ndarray
    A: np.ndarray
    sigma: np.ndarray
    tau0: np.ndarray
    regime: np.ndarray

    def __len__(self) -> int:
        return self.omega.shape[0]

    @property
    def regime_names(self) -> np.ndarray:
        return np.asarray(REGIMES)[self.regime]

    @property
    def time_shift(self) -> np.ndarray:
        """``-tau0 / A`` in the transition regime, 0 otherwise."""
        return np.where(self.regime == TRANSITION, -self.tau0 / np.where(self.A > 0.0, self.A, 1.0), 0.0)


def trajectories(inertias, omega0, v10, t, phi0=0.0, x0=0.0, y0=0.0, *, engine: str = "auto") -> BatchTrajectories:
    """Exact trajectories of ``n`` sleighs from their states at ``t = 0``.

    Parameters
    ----------
    inertias : (n, 3, 3) array
        Total tensors in the layout of DESIGN.md.
    omega0, v10 : (n,) arrays (or scalars)
        Initial body velocities.
    t : (m,) array
        Strictly increasing times, shared by all cases (negative times allowed).
    phi0, x0, y0 : scalars or (n,) arrays
        Initial configuration.
    engine : {"auto", "numpy", "numba"}
        ``"numba"``: the compiled uniform-grid kernel (:mod:`hydrosleigh.sleigh._fast`, extra ``[fast]``);
        ``"auto"``: numba when installed and the batch has at least ``NUMBA_THRESHOLD`` samples in all.

    Returns
    -------
    BatchTrajectories
        Equal to ``PlanarSleigh(inertias[i]).trajectory(omega0[i], v10[i], t, ...)`` to 1e-12.
    """
    c = inertia_components(inertias)
    n = c["J"].shape[0]
    omega0, v10 = _per_case(omega0, n, "omega0"), _per_case(v10, n, "v10")
    phi0, x0, y0 = (_per_case(v, n, name) for v, name in ((phi0, "phi0"), (x0, "x0"), (y0, "y0")))
    t = time_grid(t)
    k = _constants(c)
    s = _solution(c, k, omega0, v10)
    moving = s["regime"] == TRANSITION
    shape = (n, t.size)
    omega, v1 = np.empty(shape), np.empty(shape)
    phi, x, y = np.empty(shape), np.empty(shape), np.empty(shape)
    still = np.flatnonzero(~moving)
    omega[still], v1[still] = omega0[still, None], v10[still, None]
    phi[still], x[still], y[still] = uniform_positions(
        omega0[still, None], v10[still, None], t[None, :], phi0[still, None], x0[still, None], y0[still, None]
    )
    columns = {**c, **k, **s, "phi0": phi0, "x0": x0, "y0": y0}
    names = ("A", "tau0", "sigma", "alpha", "beta", "c1", "c2", "Z", "L1", "D", "phi0", "x0", "y0")
    if _compiled_kernel(engine, n * t.size) is not None:
        rows = np.flatnonzero(moving)
        if rows.size:
            state = transition_state_arrays(*(columns[name][rows] for name in names), t, engine="numba")
            omega[rows], v1[rows], phi[rows], x[rows], y[rows] = state
    else:
        for rows in _transition_chunks(columns, np.flatnonzero(moving), t.size):
            p = {name: value[rows] for name, value in columns.items()}
            omega[rows], v1[rows], phi[rows], x[rows], y[rows] = transition_state_arrays(
                *(p[name] for name in names), t
            )
    return BatchTrajectories(t=t, omega=omega, v1=v1, phi=phi, x=x, y=y, energy=s["energy"], A=s["A"],
                             sigma=s["sigma"], tau0=s["tau0"], regime=s["regime"])


def _transition_chunks(columns: dict, moving: np.ndarray, samples: int):
    """Index arrays of transition cases in chunks of similar panel needs (sorted by ``A / width``)."""
    if moving.size == 0:
        return
    need = columns["A"][moving] / panel_widths(columns["alpha"][moving], columns["c1"][moving])
    ordered = moving[np.argsort(need, kind="stable")]
    size = max(1, _CHUNK_ELEMENTS // max(samples, 1))
    for start in range(0, ordered.size, size):
        yield ordered[start:start + size]


# -- asymptotic data ------------------------------------------------------------------------------------
ASYMPTOTIC_FIELDS = (
    "J", "L1", "L2", "M", "N", "Z", "D", "E", "alpha", "beta", "c1", "c2", "radius", "center_point_x",
    "center_point_y", "center_distance", "turning_angle", "loops", "limit_rotation", "past_rotation",
    "stability_rate", "has_invariant_measure",
)
INITIAL_FIELDS = ("energy", "A", "sigma", "time_shift", "regime", "past_center_x", "past_center_y",
                  "limit_center_x", "limit_center_y")


def asymptotics(inertias, omega0=None, v10=None, phi0=0.0, x0=0.0, y0=0.0, *,
                engine: str = "auto") -> dict[str, np.ndarray]:
    """Asymptotic data of ``n`` sleighs: a dict of ``(n,)`` arrays, one per field of
    :class:`hydrosleigh.sleigh.Asymptotics` (the JSON contract of DESIGN.md).

    Fields (:data:`ASYMPTOTIC_FIELDS`): ``J .. Z, D, E``; ``alpha, beta, c1, c2`` (eq. pars);
    ``radius = |L1/Z|`` (eq. rad); ``center_point_x/_y``, the body coordinates ``(0, -L1/Z)`` of the
    point C; ``center_distance`` (Theorem 4.2, eq. E:distance_sqd); ``turning_angle = |c1| pi`` and
    ``loops`` (``Z = 0``, ``L1 != 0`` only); ``limit_rotation`` / ``past_rotation`` as ``+1``
    (counterclockwise), ``-1`` (clockwise) or ``0`` (straight lines), see :data:`ROTATION_CODES`;
    ``stability_rate = E/D``; ``has_invariant_measure`` (bool). Undefined values are NaN.

    With ``omega0`` and ``v10`` also :data:`INITIAL_FIELDS`: ``energy, A, sigma, time_shift``, the
    ``regime`` code (:data:`REGIMES`), the signed turning angle ``sigma c1 pi``, and the centres of the
    past and future limit circles in the plane (``Z != 0`` and transition only).

    ``engine``: ``"numpy"`` (cache-sized blocks), ``"numba"`` (the compiled kernel of the optional extra
    ``[fast]``, same formulas in the same order) or ``"auto"`` (numba when installed and
    ``n >= NUMBA_THRESHOLD``).
    """
    f = _inertia_array(inertias)
    n = f.shape[0]
    out = {name: np.empty(n, dtype=_DTYPES.get(name, np.float64)) for name in ASYMPTOTIC_FIELDS}
    kernel = _compiled_kernel(engine, n)
    if kernel is not None:
        status = kernel.fill(f, out, _SPD_RTOL)
        if status.any():  # the NumPy checks name the offending row, or clear the doubtful ones
            for block in _blocks(n):
                _check_block(f[block], block.start)
    else:
        for block in _blocks(n):
            _check_entries(f[block], block.start)
            view = {name: value[block] for name, value in out.items()}
            _asymptotic_block(f[block], view)
            _check_definite(f[block], block.start, *(view[name] for name in ("J", "M", "N", "D", "E")))
    c = k = out
    if (omega0 is None) != (v10 is None):
        raise HydrosleighError("asymptotics: give both omega0 and v10, or neither")
    if omega0 is None:
        return out
    omega0, v10 = _per_case(omega0, n, "omega0"), _per_case(v10, n, "v10")
    phi0, x0, y0 = (_per_case(v, n, name) for v, name in ((phi0, "phi0"), (x0, "x0"), (y0, "y0")))
    s = _solution(c, k, omega0, v10)
    moving = s["regime"] == TRANSITION
    out.update(energy=s["energy"], A=s["A"], sigma=s["sigma"], regime=s["regime"],
               time_shift=np.where(moving, -s["tau0"] / np.where(moving, s["A"], 1.0), 0.0))
    signed = moving & ~np.isnan(out["turning_angle"])
    out["turning_angle"] = np.where(signed, s["sigma"] * k["c1"] * np.pi, out["turning_angle"])
    out.update(_limit_centers({**c, **k, **s, "phi0": phi0, "x0": x0, "y0": y0}, moving & (c["Z"] != 0.0),
                              engine))
    return out


NUMBA_THRESHOLD = 20_000


def _compiled_kernel(engine: str, n: int):
    """The numba module for ``engine``, or ``None`` for the NumPy path."""
    if engine not in ("auto", "numpy", "numba"):
        raise HydrosleighError(f"engine must be 'auto', 'numpy' or 'numba', got {engine!r}")
    if engine == "numpy" or (engine == "auto" and n < NUMBA_THRESHOLD):
        return None
    try:
        from . import _batch_numba
    except ImportError as exc:
        if engine == "numba":
            raise OptionalDependencyError("engine='numba' needs numba: pip install \"hydrosleigh[fast]\"") from exc
        return None
    return _batch_numba


_DTYPES = {"limit_rotation": np.int8, "past_rotation": np.int8, "has_invariant_measure": np.bool_}


def _asymptotic_block(f: np.ndarray, out: dict) -> None:
    """The fields of :func:`hydrosleigh.sleigh.asymptotics.asymptotic_data` for validated rows ``f``
    ``(b, 9)``, written into the ``(b,)`` arrays of ``out``.

    ``center_distance`` is Theorem 4.2 (eq. E:distance_sqd) with
    ``(cosh x - cos y) / sinh x = sign(x) [m^2 + 4 (1 + m) sin^2(y/2)] / (-m (2 + m))``, ``m = expm1(-|x|)``
    (as :func:`~hydrosleigh.sleigh.special.cosh_minus_cos_over_sinh`, with one exponential).
    """
    J, M, N, L1, L2, Z = (out[name] for name in ("J", "M", "N", "L1", "L2", "Z"))
    np.copyto(J, f[:, 0])
    np.copyto(M, f[:, 4])
    np.copyto(N, f[:, 8])
    np.multiply(f[:, 2] + f[:, 6], 0.5, out=L1)
    np.multiply(f[:, 1] + f[:, 3], -0.5, out=L2)
    np.multiply(f[:, 5] + f[:, 7], 0.5, out=Z)
    D, E = out["D"], out["E"]
    np.subtract(M * J, L2**2, out=D)
    np.add(J * Z**2 + 2.0 * L1 * L2 * Z, M * L1**2, out=E)
    with np.errstate(divide="ignore", invalid="ignore"):  # E = 0 (L1 = Z = 0) and Z = 0 masked below
        alpha, c1 = out["alpha"], out["c1"]
        np.divide(-D * Z, E, out=alpha)
        np.divide(D * L1, E, out=out["beta"])
        root_d = np.sqrt(D)
        np.divide(root_d * (Z * L2 + M * L1), E, out=c1)
        np.divide(root_d * (L1 * L2 + Z * J), E, out=out["c2"])
        np.divide(-L1, Z, out=out["center_point_y"])
        np.abs(out["center_point_y"], out=out["radius"])
        size = np.abs(alpha)
        m = np.expm1(-np.pi * size)
        sine = np.sin(0.5 * np.pi * c1)
        sine *= sine
        sine *= 4.0 * (1.0 + m)
        sine += m * m
        denominator = 2.0 + m
        denominator *= -m
        sine /= denominator  # the ratio (cosh - cos) / sinh
        size *= sine
        distance = out["center_distance"]
        np.multiply(2.0 * np.pi * D, size, out=distance)
        distance /= c1**2 + alpha**2
        np.sqrt(distance, out=distance)
        distance /= np.abs(Z)  # after the root: Z**2 underflows for |Z| < 1e-154, d ~ 1/|Z| does not
        np.divide(E, D, out=out["stability_rate"])
    out["center_point_x"].fill(0.0)
    np.negative(np.sign(Z), out=out["limit_rotation"], casting="unsafe")  # lim omega = A alpha, alpha = -DZ/E
    np.sign(Z, out=out["past_rotation"], casting="unsafe")
    straight = Z == 0.0
    np.logical_and(straight, L1 == 0.0, out=out["has_invariant_measure"])
    out["turning_angle"].fill(np.nan)
    out["loops"].fill(np.nan)
    if straight.any():
        for name in ("radius", "center_point_x", "center_point_y", "center_distance"):
            out[name][straight] = np.nan
        turning = straight & (L1 != 0.0)
        out["turning_angle"][turning] = np.abs(c1[turning]) * np.pi
        out["loops"][turning] = np.floor(out["turning_angle"][turning] / (2.0 * np.pi))
        out["stability_rate"][out["has_invariant_measure"]] = np.nan


def _limit_centers(p: dict, where: np.ndarray, engine: str = "auto") -> dict[str, np.ndarray]:
    """Positions of C as ``T -> -inf`` and ``T -> +inf`` (past and future limit centres), NaN elsewhere.

    C is frozen to machine precision beyond ``|T| = T_CUT``; the samples are taken at
    ``T = +-(T_CUT + 1)`` (NumPy), or the drift of C is integrated to ``+-T_CUT`` (the numba kernel
    :func:`hydrosleigh.sleigh._fast.limit_centres`, used unless ``engine="numpy"``).
    """
    n = p["Z"].shape[0]
    out = {name: np.full(n, np.nan) for name in INITIAL_FIELDS[5:]}
    rows = np.flatnonzero(where)
    if rows.size == 0:
        return out
    q = {name: value[rows] for name, value in p.items()}
    names = ("A", "tau0", "sigma", "alpha", "beta", "c1", "c2", "Z", "L1", "D", "phi0", "x0", "y0")
    if engine != "numpy" and numba_available():
        from .sleigh import _fast

        centres = np.empty((rows.size, 4))
        _fast.limit_centres(np.ascontiguousarray(np.stack([q[name] for name in names], axis=1)),
                            MAX_PANEL_WIDTH, PHASE_PER_PANEL, GAUSS_NODES, GAUSS_WEIGHTS, centres)
        for k, name in enumerate(("past_center_x", "past_center_y", "limit_center_x", "limit_center_y")):
            out[name][rows] = centres[:, k]
        return out
    T_ends = np.array([-(T_CUT + 1.0), T_CUT + 1.0])
    t = (T_ends[None, :] - q["tau0"][:, None]) / q["A"][:, None]  # (r, 2), per case
    phi, x, y = transition_configuration_arrays(
        *(q[name] for name in ("A", "tau0", "sigma", "alpha", "beta", "c1", "c2", "Z", "L1", "D",
                               "phi0", "x0", "y0")), t,
    )
    offset = (-q["L1"] / q["Z"])[:, None]
    cx, cy = x - offset * np.sin(phi), y + offset * np.cos(phi)
    out["past_center_x"][rows], out["past_center_y"][rows] = cx[:, 0], cy[:, 0]
    out["limit_center_x"][rows], out["limit_center_y"][rows] = cx[:, 1], cy[:, 1]
    return out
