"""Many planar sleighs at once: exact trajectories and asymptotic data over arrays of tensors.

The functions here call the same kernels (:mod:`hydrosleigh.kernels.sleigh`,
:mod:`hydrosleigh.kernels.positions`) as the single-case API on arrays, after the same validation
(:mod:`hydrosleigh.sleigh.validation`), and agree with it to 1e-12 (``tests/test_batch.py``):

- :func:`trajectories` -- :meth:`hydrosleigh.PlanarSleigh.trajectory` (``method="exact"``): the explicit
  solution (eqs. (20)-(22) of [1]_) and the quadrature of the point C, for ``n`` tensors and initial data on
  a shared time grid; :func:`iter_trajectories` streams them in chunks of cases;
- :func:`asymptotics` -- :meth:`hydrosleigh.PlanarSleigh.asymptotics`: one array per field of
  :class:`hydrosleigh.sleigh.Asymptotics` (eqs. (18), (19), (21), (25) of [1]_), NaN where the single-case
  value is ``None``.

Tensors are ``(n, 3, 3)`` arrays in the layout ``[[J, -L2, L1], [-L2, M, Z], [L1, Z, N]]``; an error
names the offending index. ``engine="auto" | "numpy" | "numba"`` selects the backend by the one rule of
:mod:`hydrosleigh.sleigh.engine`. The generic 3D engine in batch is :mod:`hydrosleigh.batch_eps`.

References
----------
.. [1] Yu. N. Fedorov and L. C. Garcia-Naranjo, "The hydrodynamic Chaplygin sleigh",
   J. Phys. A: Math. Theor. 43 (2010) 434013, arXiv:1004.4484.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ._validate import time_grid
from .errors import HydrosleighError
from .kernels import sleigh as ks
from .kernels.positions import panel_width
from .sleigh import validation as v
from .sleigh.asymptotics import ASYMPTOTIC_NAMES, check_scale
from .sleigh.centres import limit_centres
from .sleigh.engine import evaluate, evaluate_blocks, select_engine
from .sleigh.planar_inertia import check_line_energy
from .sleigh.records import Regime, SolutionArrays
from .sleigh.trajectory import transition_states

__all__ = ["ASYMPTOTIC_FIELDS", "INITIAL_FIELDS", "MAX_OUTPUT_BYTES", "REGIMES", "ROTATION_CODES",
           "BatchTrajectories", "asymptotics", "inertia_components", "iter_trajectories", "trajectories"]

# regime codes of BatchTrajectories.regime, in the order of REGIMES (Regime.code)
REGIMES = tuple(Regime.from_code(code).value for code in range(len(Regime)))
TRANSITION, EQUILIBRIUM, ALL_EQUILIBRIA, REST = ks.TRANSITION, ks.EQUILIBRIUM, ks.ALL_EQUILIBRIA, ks.REST
# the sense of rotation of limit_rotation / past_rotation as numbers
ROTATION_CODES = {1: "counterclockwise", -1: "clockwise", 0: None}
MAX_OUTPUT_BYTES = 2 << 30  # the default limit of trajectories(): 2 GiB of output arrays
_CHUNK_ELEMENTS = 1 << 17  # (cases x samples) per NumPy kernel call: bounded memory, cache-friendly
_NUMBA_CHUNK_ELEMENTS = 1 << 22  # per compiled call (no temporaries but the outputs of the chunk)


def inertia_components(inertias) -> dict[str, np.ndarray]:
    """Validate ``(n, 3, 3)`` tensors (:func:`hydrosleigh.sleigh.validation.tensors`) and read
    ``J, L1, L2, M, N, Z`` (each ``(n,)``) off their symmetrised rows.

    Raises
    ------
    InertiaError
        Naming the first offending index.
    """
    return v.tensors(inertias).components()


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
        Index into :data:`REGIMES` (:attr:`hydrosleigh.sleigh.records.Regime.code`).

    ``omega, v1, phi, x, y`` are the rows of one ``(5, n, m)`` array: a field kept alone keeps the block alive
    (``.copy()`` it to free the rest).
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


@dataclass(frozen=True, eq=False)
class _Cases:
    """Validated cases: normalised tensors, their solution constants and the initial data."""

    tensors: v.NormalisedTensors
    constants: tuple  # D, E, alpha, beta, c1, c2 of the normalised tensors
    solution: tuple  # H (at the tensors' own scale), A, sigma, tau0, regime
    omega0: np.ndarray
    v10: np.ndarray
    phi0: np.ndarray
    x0: np.ndarray
    y0: np.ndarray

    @property
    def energy(self) -> np.ndarray:
        return self.solution[0]

    @property
    def regime(self) -> np.ndarray:
        return np.asarray(self.solution[4], dtype=np.int8)

    def record(self, rows) -> SolutionArrays:
        k, s, t = self.constants, self.solution, self.tensors
        return SolutionArrays(s[1][rows], s[3][rows], s[2][rows], k[2][rows], k[3][rows], k[4][rows], k[5][rows],
                              t.Z[rows], t.L1[rows], k[0][rows], self.phi0[rows], self.x0[rows], self.y0[rows])


def _cases(tensors: v.NormalisedTensors, omega0, v10, phi0, x0, y0, constants=None) -> _Cases:
    """The cases of ``tensors`` and their initial data; ``constants``, if given, are their ``D, E, alpha, beta,
    c1, c2`` already computed (and checked) by :func:`hydrosleigh.kernels.sleigh.solution_constants`."""
    n = len(tensors)
    omega0, v10 = v.per_case(omega0, n, "omega0", normal=True), v.per_case(v10, n, "v10", normal=True)
    phi0, x0, y0 = (v.per_case(value, n, name) for value, name in ((phi0, "phi0"), (x0, "x0"), (y0, "y0")))
    t = tensors
    if constants is None:
        constants = evaluate(ks.solution_constants, "numpy", t.J, t.L1, t.L2, t.M, t.Z)
        check_line_energy(constants[1], "inertias")
    solution = evaluate_blocks(ks.explicit_constants, v.BLOCK, t.J, t.L1, t.L2, t.M, t.Z, constants[0],
                               constants[1], omega0, v10, 1.0 if t.unit else t.scale)
    cases = _Cases(t, constants, solution, omega0, v10, phi0, x0, y0)
    bad = ~np.isfinite(cases.energy) | ~np.isfinite(solution[1])
    if np.any(bad):
        i = int(np.argmax(bad))
        raise HydrosleighError(f"omega0[{i}], v10[{i}]: the energy of ({omega0[i]:g}, {v10[i]:g}) overflows float64")
    return cases


def trajectories(inertias, omega0, v10, t, phi0=0.0, x0=0.0, y0=0.0, *, engine: str = "auto",
                 max_bytes: int | None = None) -> BatchTrajectories:
    """Exact trajectories of ``n`` sleighs from their states at ``t = 0``.

    Parameters
    ----------
    inertias : (n, 3, 3) array
        Total tensors ``[[J, -L2, L1], [-L2, M, Z], [L1, Z, N]]``.
    omega0, v10 : (n,) arrays (or scalars)
        Initial body velocities.
    t : (m,) array
        Strictly increasing times, shared by all cases (negative times allowed).
    phi0, x0, y0 : scalars or (n,) arrays
        Initial configuration.
    engine : {"auto", "numpy", "numba"}
        The backend (:func:`hydrosleigh.sleigh.engine.select_engine`, work ``n m``).
    max_bytes : int, optional
        Refuse (before computing) when the five ``(n, m)`` float64 outputs would exceed this many bytes;
        default :data:`MAX_OUTPUT_BYTES`. Use :func:`iter_trajectories` for more.

    Returns
    -------
    BatchTrajectories
        Equal to ``PlanarSleigh(inertias[i]).trajectory(omega0[i], v10[i], t, ...)`` to 1e-12.
    """
    f = v.flat_tensors(inertias)
    t = time_grid(t)
    _check_output_size(f.shape[0], t.size, max_bytes)
    tensors = v.tensors(f)
    cases = _cases(tensors, omega0, v10, phi0, x0, y0)
    return _run(cases, np.arange(len(tensors)), t, select_engine(engine, len(tensors) * t.size, "trajectories"))


def iter_trajectories(inertias, omega0, v10, t, phi0=0.0, x0=0.0, y0=0.0, *, engine: str = "auto",
                      cases_per_chunk: int | None = None):
    """:func:`trajectories` in consecutive chunks of cases: yields ``(rows, BatchTrajectories)`` with
    ``rows`` the slice of the cases, so that the peak memory stays within about four chunks' output
    (a chunk is ``40 cases_per_chunk m`` bytes, by default about 64 MiB) plus the quadrature's workspace
    (at most 16 arrays of :data:`hydrosleigh.sleigh.trajectory.NODE_BUDGET` floats), however many cases
    there are (``tests/sleigh/test_scale_and_limits.py``). All input is validated before the first chunk."""
    tensors = v.tensors(inertias)
    t = time_grid(t)
    cases = _cases(tensors, omega0, v10, phi0, x0, y0)
    n = len(tensors)
    size = cases_per_chunk if cases_per_chunk is not None else max(1, (64 << 20) // (40 * t.size))
    if not isinstance(size, int | np.integer) or size < 1:
        raise HydrosleighError(f"cases_per_chunk must be a positive integer, got {cases_per_chunk!r}")
    chosen = select_engine(engine, n * t.size, "trajectories")  # numba loads once for all the chunks
    for start in range(0, n, size):
        rows = slice(start, min(start + size, n))
        yield rows, _run(cases, np.arange(rows.start, rows.stop), t, chosen)


def _check_output_size(n: int, m: int, max_bytes: int | None) -> None:
    limit = MAX_OUTPUT_BYTES if max_bytes is None else max_bytes
    needed = 5 * 8 * n * m
    if needed > limit:
        raise HydrosleighError(
            f"batch.trajectories: the output would take {needed / 2**30:.3g} GiB (5 arrays of {n} x {m} float64), "
            f"above the limit max_bytes = {limit / 2**30:.3g} GiB; ask for fewer cases or samples, raise "
            "max_bytes, or stream the cases with batch.iter_trajectories")


def _run(cases: _Cases, rows: np.ndarray, t: np.ndarray, engine: str) -> BatchTrajectories:
    """The trajectories of the cases ``rows``."""
    shape = (rows.size, t.size)
    # one block of the five fields: one mapping (in huge pages where the system allows) that the allocator
    # reuses from call to call, where five arrays took 4,000 page faults per call of 3000 x 201
    omega, v1, phi, x, y = np.empty((5,) + shape)
    regime = cases.regime[rows]
    moving = regime == TRANSITION
    step = max(1, _CHUNK_ELEMENTS // t.size)
    still = np.flatnonzero(~moving)
    for start in range(0, still.size, step):
        local = still[start:start + step]
        g = rows[local]
        omega[local], v1[local] = cases.omega0[g, None], cases.v10[g, None]
        phi[local], x[local], y[local] = ks.uniform_motion(cases.omega0[g, None], cases.v10[g, None], t[None, :],
                                                           cases.phi0[g, None], cases.x0[g, None], cases.y0[g, None])
    state = (omega, v1, phi, x, y)
    for local in _transition_chunks(cases, rows, np.flatnonzero(moving), t.size, engine):
        if local[-1] - local[0] == local.size - 1:  # a run of cases: views (the compiled engine writes into them)
            run = slice(int(local[0]), int(local[-1]) + 1)
            transition_states(cases.record(rows[local]), t, engine, [a[run] for a in state])
        else:
            transition_states(cases.record(rows[local]), t, engine, state, local)
    for name, values in zip(("omega", "v1", "phi", "x", "y"), state, strict=True):
        if not _all_finite(values):
            i = int(rows[np.argmax(~np.isfinite(values).all(axis=1))])
            largest = float(np.abs(t).max())
            raise HydrosleighError(f"t: {name} of case {i} is not representable in float64 at |t| = {largest:g} "
                                   f"(A |t| = {float(cases.solution[1][i]) * largest:g})")
    return BatchTrajectories(t, *state, energy=cases.energy[rows], A=cases.solution[1][rows],
                             sigma=cases.solution[2][rows], tau0=cases.solution[3][rows], regime=regime)


def _all_finite(values: np.ndarray) -> bool:
    """Whether every element is finite: a finite sum says so in one pass without a temporary (a NaN or an
    infinity makes it non-finite); only an overflowing one needs the elementwise test."""
    with np.errstate(over="ignore", invalid="ignore"):
        total = float(np.add.reduce(values, axis=None))
    return math.isfinite(total) or bool(np.isfinite(values).all())


def _transition_chunks(cases: _Cases, rows: np.ndarray, moving: np.ndarray, samples: int, engine: str):
    """Local index arrays of transition cases in chunks; for NumPy of similar panel needs (sorted by
    ``A / width``)."""
    if moving.size == 0:
        return
    if engine == "numba":
        size = max(1, _NUMBA_CHUNK_ELEMENTS // samples)
        for start in range(0, moving.size, size):
            yield moving[start:start + size]
        return
    g = rows[moving]
    k, s = cases.constants, cases.solution
    need = s[1][g] / panel_width(k[2][g], s[2][g] * k[4][g])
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


def _asymptotic_buffer(n: int) -> tuple[list, np.ndarray]:
    """The 20 ``(n,)`` arrays that :func:`hydrosleigh.sleigh.validation.tensors` fills (``J .. Z``, then the
    fields of :data:`~hydrosleigh.sleigh.asymptotics.ASYMPTOTIC_NAMES`), as rows of one float64 block and one
    int8 block (whose second row is left for ``past_rotation``).

    One block of ``8 n`` bytes per row is mapped afresh (in huge pages where the system allows) on every call,
    whatever the allocator kept from the previous one: at ``n = 1e6`` about 400 page faults per call instead of
    10,000 for 20 separate arrays."""
    floats, codes = np.empty((18, n)), np.empty((3, n), dtype=np.int8)
    rows = iter(floats)
    names = (*v.NormalisedTensors.NAMES, *ASYMPTOTIC_NAMES)
    special = {"limit_rotation": codes[0], "has_invariant_measure": codes[2].view(np.bool_)}
    return [special[name] if name in special else next(rows) for name in names], codes


def asymptotics(inertias, omega0=None, v10=None, phi0=0.0, x0=0.0, y0=0.0, *, engine: str = "auto",
                circulation=None, density=1.0, conformal_center=(0.0, 0.0)) -> dict[str, np.ndarray]:
    """Asymptotic data of ``n`` sleighs: a dict of ``(n,)`` arrays, one per field of
    :class:`hydrosleigh.sleigh.Asymptotics` (the JSON contract of ``hydrosleigh asymptotics``).

    Fields (:data:`ASYMPTOTIC_FIELDS`): ``J .. Z, D, E``; ``alpha, beta, c1, c2`` (eq. (21) of [1]_);
    ``radius = |L1/Z|`` (eq. (18)); ``center_point_x/_y``, the body coordinates ``(0, -L1/Z)`` of the
    point C; ``center_distance`` (Theorem 4.2, eq. (25)); ``turning_angle = |c1| pi`` and
    ``loops`` (``Z = 0``, ``L1 != 0`` only); ``limit_rotation`` / ``past_rotation`` as ``+1``
    (counterclockwise), ``-1`` (clockwise) or ``0`` (straight lines), see :data:`ROTATION_CODES`;
    ``stability_rate = E/D``; ``has_invariant_measure`` (bool). Undefined values are NaN.

    With ``omega0`` and ``v10`` also :data:`INITIAL_FIELDS`: ``energy, A, sigma, time_shift``, the
    ``regime`` code (:data:`REGIMES`), the signed turning angle ``sigma c1 pi``, and the centres of the
    past and future limit circles in the plane (``Z != 0`` and transition only).

    ``engine``: the backend (:func:`hydrosleigh.sleigh.engine.select_engine`, work ``n``).

    The float fields at unit scale are rows of one ``(18, n)`` array and the int8/bool ones of one ``(3, n)``
    array (:func:`_asymptotic_buffer`): a field kept alone keeps its block alive (``.copy()`` it to free the rest).

    ``circulation``, ``density``, ``conformal_center`` (scalars, ``(n,)`` and ``(n, 2)`` arrays, broadcast
    with the rest): the sleigh with circulation, adding the fields of
    :func:`hydrosleigh.models.circulation_batch.with_circulation` (at ``kappa c1 = 0`` every other field is
    the one without circulation, bit for bit).
    """
    if circulation is not None:
        from .models.circulation_batch import with_circulation

        return with_circulation(asymptotics, inertias, circulation, density, conformal_center, omega0, v10, phi0, x0,
                                y0, engine)
    if (omega0 is None) != (v10 is None):
        raise HydrosleighError("asymptotics: give both omega0 and v10, or neither")
    f = v.flat_tensors(inertias)
    n = f.shape[0]
    engine = select_engine(engine, n)
    buffer, codes = _asymptotic_buffer(n)
    values = buffer[6:]

    def per_block(block, t):
        parts = evaluate(ks.asymptotic_fields, "numpy", t.J[block], t.L1[block], t.L2[block], t.M[block],
                         t.Z[block])
        for row, part in zip(values, parts, strict=True):
            row[block] = part
        return values[0][block], values[1][block]

    tensors = v.tensors(f, engine, per_block, buffer[:6], tuple(values) if engine == "numba" else None)
    fields = dict(zip(ASYMPTOTIC_NAMES, values, strict=True))
    out = tensors.components()
    scale = tensors.scale
    check_line_energy(fields["E"], "inertias")  # a subnormal E has lost digits: alpha .. c2 would be wrong
    if tensors.unit:
        out.update(D=fields["D"], E=fields["E"], stability_rate=fields["stability_rate"])
    else:
        check_scale(fields["D"], fields["E"], scale, "inertias")
        out.update(D=fields["D"] * scale**2, E=fields["E"] * scale**3, stability_rate=fields["stability_rate"] * scale)
    for name in ("alpha", "beta", "c1", "c2", "radius", "center_distance", "turning_angle", "loops"):
        out[name] = fields[name]
    out["center_point_y"] = fields["center_y"]
    out["center_point_x"] = np.zeros(n)  # zero pages: only the NaN rows are written
    out["center_point_x"][np.isnan(fields["center_y"])] = np.nan
    out["limit_rotation"] = fields["limit_rotation"]
    out["past_rotation"] = np.negative(out["limit_rotation"], out=codes[1])
    out["has_invariant_measure"] = fields["has_invariant_measure"]
    out = {name: out[name] for name in ASYMPTOTIC_FIELDS}
    if omega0 is None:
        return out
    # the constants of the fields above (solution_constants of the same normalised tensors), not computed again
    constants = tuple(fields[name] for name in ("D", "E", "alpha", "beta", "c1", "c2"))
    cases = _cases(tensors, omega0, v10, phi0, x0, y0, constants)
    _, A, sigma, tau0, _ = cases.solution
    regime = cases.regime
    moving = regime == TRANSITION
    out.update(energy=cases.energy, A=A, sigma=sigma, regime=regime,
               time_shift=np.where(moving, -tau0 / np.where(moving, A, 1.0), 0.0))
    signed = moving & ~np.isnan(out["turning_angle"])
    out["turning_angle"] = np.where(signed, sigma * out["c1"] * np.pi, out["turning_angle"])
    centres = np.empty((4, n))  # one contiguous row per field
    with_centres = moving & (tensors.Z != 0.0)
    if with_centres.all():  # the usual batch: the solutions' arrays are used in place, not gathered
        limit_centres(cases.record(slice(None)), engine, centres)
    else:
        centres.fill(np.nan)
        rows = np.flatnonzero(with_centres)
        if rows.size:
            centres[:, rows] = limit_centres(cases.record(rows), engine).T
    for k, name in enumerate(INITIAL_FIELDS[5:]):
        out[name] = centres[k]
    return out
