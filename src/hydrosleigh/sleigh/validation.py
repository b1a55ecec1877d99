"""Validation of many planar tensors and initial data at once (the batch API's boundary).

The criteria are those of :class:`~hydrosleigh.sleigh.planar_inertia.PlanarInertia` and of the single-case
API: entries finite and at most :data:`hydrosleigh._validate.MAX_MAGNITUDE` in magnitude, symmetric to
``1e-10`` of the largest entry, positive definite with ``lambda_min > 1e-10 lambda_max``; errors name the
offending index. The tensors are returned divided by a power of two near their largest entry
(:func:`~hydrosleigh.kernels.sleigh.power_of_two_scale`), exactly, so that no product of entries overflows.
"""

from __future__ import annotations

import math

import numpy as np

from .._validate import MAX_MAGNITUDE, SUBNORMAL, TOO_LARGE, subnormal
from ..errors import HydrosleighError, InertiaError
from ..kernels import sleigh as ks
from ..kernels._jit import compiled, jit
from ..kernels.sleigh import line_energy, reduced_determinant, store_asymptotic_fields

__all__ = ["NormalisedTensors", "per_case", "tensors"]

SPD_RTOL = 1e-10  # as hydrosleigh._validate.symmetric_positive_definite
BLOCK = 16384  # rows per block of the NumPy pass: temporaries stay in cache, few calls per row (10% less CPU than 4096)
ORDER_BLOCK = 4096  # the unit of the errors' order (see tensors); BLOCK is a multiple of it
_LOWER, _UPPER = [3, 6, 7], [1, 2, 5]  # flat indices of the entries below and above the diagonal
TINY = 2.2250738585072014e-308
OK, DOUBTFUL = 0, 1  # statuses of tensor_rows


@jit
def is_asymmetric(asymmetry, largest, rtol):
    """The symmetry criterion: ``max |I - I^T| > rtol max |I|``."""
    return asymmetry > rtol * np.maximum(largest, TINY)


@jit
def sylvester_clear(J, M, N, D, E, rtol):
    """Sylvester's criterion with margin: ``J > 0``, ``D > 0`` and ``det I = N D - E > 1e3 rtol trace^3``,
    which implies ``lambda_min / lambda_max > rtol`` (``lambda_min >= det / trace^2``)."""
    trace = J + M + N
    return (J > 0.0) & (D > 0.0) & (N * D - E > (1e3 * rtol) * (trace * trace * trace))


@jit
def _row_status(row, rtol, bound):
    """The checks of one row ``(9,)`` at unit scale: ``(status, J, L1, L2, M, N, Z)`` with the symmetrised
    components (scalars in and out, so that the compiled loops stay free of calls with array arguments)."""
    largest = 0.0
    finite = True
    for k in range(9):
        x = row[k]
        finite &= np.isfinite(x)
        largest = max(largest, abs(x))
    J, M, N = row[0], row[4], row[8]
    L1, L2, Z = 0.5 * (row[2] + row[6]), -0.5 * (row[1] + row[3]), 0.5 * (row[5] + row[7])
    asymmetry = max(abs(row[1] - row[3]), abs(row[2] - row[6]), abs(row[5] - row[7]))
    if not finite or largest > bound or is_asymmetric(asymmetry, largest, rtol):
        return DOUBTFUL, J, L1, L2, M, N, Z
    diagonal = max(J, M, N)
    if not (diagonal >= 2.0**-64 and diagonal <= 2.0**64) or not sylvester_clear(
            J, M, N, reduced_determinant(J, L2, M), line_energy(J, L1, L2, M, Z), rtol):
        return DOUBTFUL, J, L1, L2, M, N, Z
    return OK, J, L1, L2, M, N, Z


@jit
def tensor_rows(f, rtol, bound, J, L1, L2, M, N, Z, status):
    """The compiled engine's one pass over the rows ``f`` ``(n, 9)``: the symmetrised components into
    ``J .. Z`` and a status per row, :data:`OK` only when the row passes every check at unit scale (else the
    NumPy checks run and name the row, or clear it by its eigenvalues)."""
    for i in range(f.shape[0]):
        status[i], J[i], L1[i], L2[i], M[i], N[i], Z[i] = _row_status(f[i], rtol, bound)


@jit
def tensor_field_rows(f, rtol, bound, J, L1, L2, M, N, Z, status, out):
    """:func:`tensor_rows` and, for the rows that pass, the asymptotic fields into ``out`` ``(14, n)``
    (:func:`~hydrosleigh.kernels.sleigh.store_asymptotic_fields`) in the same pass."""
    for i in range(f.shape[0]):
        status[i], J[i], L1[i], L2[i], M[i], N[i], Z[i] = _row_status(f[i], rtol, bound)
        if status[i] == OK:
            store_asymptotic_fields(out, i, J[i], L1[i], L2[i], M[i], Z[i])


class NormalisedTensors:
    """``J, L1, L2, M, N, Z`` (``(n,)`` each) of the symmetrised tensors divided by ``scale`` (``(n,)``),
    :func:`~hydrosleigh.kernels.sleigh.power_of_two_scale` of the largest diagonal entry; ``unit`` when every
    scale is 1."""

    NAMES = ("J", "L1", "L2", "M", "N", "Z")

    def __init__(self, n: int, buffer=None):
        buffer = [np.empty(n) for _ in self.NAMES] if buffer is None else buffer
        for name, row in zip(self.NAMES, buffer, strict=True):
            setattr(self, name, row)
        self.scale = np.broadcast_to(1.0, (n,))  # read-only ones until a block needs another scale
        self.unit = True

    def fill(self, rows: np.ndarray, block: slice, largest: float = math.inf, symmetric: bool = False) -> None:
        """Normalise the ``(b, 9)`` entries ``rows`` into ``block``.

        ``largest`` bounds the entries: with ``J >= 2^-64`` throughout and ``largest <= 2^64`` every row's
        largest diagonal entry is in the band of unit scale without looking at ``M`` and ``N``. Exactly
        ``symmetric`` rows give ``L1, -L2, Z`` as their entries themselves, which the symmetrising means
        ``(a + a) / 2`` are exactly (no entry is large enough for ``a + a`` to overflow)."""
        J, M, N = self.J[block], self.M[block], self.N[block]
        np.copyto(J, rows[:, 0])
        np.copyto(M, rows[:, 4])
        np.copyto(N, rows[:, 8])
        if not (largest <= 2.0**64 and J.min() >= 2.0**-64):
            diagonal = np.maximum(np.maximum(J, M), N)
            if not (diagonal.min() >= 2.0**-64 and diagonal.max() <= 2.0**64):  # else the scale is 1 throughout
                scale = ks.power_of_two_scale(diagonal)
                if self.unit:
                    self.scale = np.ones(len(self))
                self.scale[block] = scale
                self.unit = False
                rows = rows / scale[:, None]
                J /= scale
                M /= scale
                N /= scale
        if symmetric:
            np.copyto(self.L1[block], rows[:, 2])
            np.negative(rows[:, 1], out=self.L2[block])
            np.copyto(self.Z[block], rows[:, 5])
            return
        np.multiply(rows[:, 2] + rows[:, 6], 0.5, out=self.L1[block])
        np.multiply(rows[:, 1] + rows[:, 3], -0.5, out=self.L2[block])
        np.multiply(rows[:, 5] + rows[:, 7], 0.5, out=self.Z[block])

    def __len__(self) -> int:
        return self.J.shape[0]

    def components(self) -> dict[str, np.ndarray]:
        """The components at the tensors' own scale (the arrays themselves at unit scale)."""
        if self.unit:
            return {name: getattr(self, name) for name in self.NAMES}
        return {name: getattr(self, name) * self.scale for name in self.NAMES}


def flat_tensors(inertias) -> np.ndarray:
    """``inertias`` as ``(n, 9)`` float64 rows (shape checked, nothing else)."""
    try:
        m = np.asarray(inertias, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise InertiaError("inertias must be an (n, 3, 3) array of numbers") from exc
    if m.ndim != 3 or m.shape[1:] != (3, 3) or m.shape[0] == 0:
        raise InertiaError(f"inertias must have shape (n, 3, 3) with n >= 1, got {m.shape}")
    return np.ascontiguousarray(m).reshape(-1, 9)


def blocks(n: int, size: int = BLOCK, start: int = 0):
    for first in range(start, n, size):
        yield slice(first, min(first + size, n))


def _reject(bad: np.ndarray, start: int, message: str) -> None:
    if np.any(bad):
        raise InertiaError(message.format(start + int(np.argmax(bad))))


def _exactly_symmetric(rows: np.ndarray) -> bool:
    """Whether every entry below the diagonal equals its mirror (one reused mask, no gathered copies)."""
    differs = np.empty(rows.shape[0], dtype=np.bool_)
    for lower, upper in zip(_LOWER, _UPPER, strict=True):
        if np.not_equal(rows[:, lower], rows[:, upper], out=differs).any():
            return False
    return True


def check_entries(rows: np.ndarray, start: int = 0) -> tuple[float, bool]:
    """Finite, at most ``MAX_MAGNITUDE``, and symmetric to ``1e-10`` of the row's largest entry; ``rows``
    ``(b, 9)`` holds the entries of ``b`` tensors, the first with index ``start``. Returns the largest entry
    and whether the rows are exactly symmetric (for :meth:`NormalisedTensors.fill`)."""
    high, low = float(rows.max()), float(rows.min())
    if not (low >= -MAX_MAGNITUDE and high <= MAX_MAGNITUDE):  # a NaN, an infinity or a large entry: find the row
        _reject(~np.isfinite(rows).all(axis=1), start, "inertias[{}] must be finite")
        _reject((np.abs(rows) > MAX_MAGNITUDE).any(axis=1), start, "inertias[{}] " + TOO_LARGE)
    if _exactly_symmetric(rows):
        return high, True
    asymmetry = np.abs(rows[:, _LOWER] - rows[:, _UPPER]).max(axis=1)
    _reject(is_asymmetric(asymmetry, np.abs(rows).max(axis=1), SPD_RTOL), start, "inertias[{}] is not symmetric")
    return high, False


def check_definite(f: np.ndarray, start: int, J, M, N, D, E) -> None:
    """Positive definite as :meth:`PlanarInertia.from_matrix` requires, from the normalised ``J, M, N, D, E``.

    The Sylvester test (``J > 0``, ``D > 0``, ``det = N D - E > 0``, with
    ``lambda_min / lambda_max >= det / trace^3``) clears the well-conditioned rows; eigenvalues are computed
    only for the doubtful ones."""
    clear = sylvester_clear(J, M, N, D, E, SPD_RTOL)
    if clear.all():
        return
    doubtful = np.flatnonzero(~clear)
    rows = f[doubtful]
    m = (rows / np.abs(rows).max(axis=1, keepdims=True).clip(min=np.finfo(float).tiny)).reshape(-1, 3, 3)
    eig = np.linalg.eigvalsh(0.5 * (m + m.transpose(0, 2, 1)))
    bad = (eig[:, 0] <= SPD_RTOL * np.maximum(eig[:, -1], 0.0)) | (eig[:, 0] <= 0.0)
    if np.any(bad):
        k = int(np.argmax(bad))
        raise InertiaError(f"inertias[{start + int(doubtful[k])}] is not positive definite "
                           f"(smallest eigenvalue {eig[k, 0] * np.abs(rows[k]).max():.6g})")


def tensors(inertias, engine: str = "numpy", per_block=None, buffer=None, fields=None) -> NormalisedTensors:
    """Validate ``(n, 3, 3)`` tensors (or their :func:`flat_tensors` rows) and return them normalised.

    ``engine="numba"`` runs the checks in one compiled pass (:func:`tensor_rows`) and the NumPy checks only
    when a row needs them. ``per_block(block, t)``, if given, is called on each validated block of the
    NumPy pass while it is in cache and returns the normalised ``D, E`` of the block for the definiteness
    check. ``buffer`` (six ``(n,)`` arrays) receives ``J .. Z``; with ``engine="numba"``, ``fields``
    (14 ``(n,)`` arrays) receives the asymptotic fields of every row in the same compiled pass
    (:func:`tensor_field_rows`;
    rows that need the NumPy checks get them there from ``per_block``).

    The NumPy pass checks blocks of :data:`BLOCK` rows; when one fails, its blocks of :data:`ORDER_BLOCK` rows
    are checked in turn, so that the error is the one of the first such block (finite, magnitude, symmetry,
    definiteness, in this order) whatever :data:`BLOCK` is.

    Raises
    ------
    InertiaError
        Naming the first offending index.
    """
    f = inertias if isinstance(inertias, np.ndarray) and inertias.ndim == 2 else flat_tensors(inertias)
    t = NormalisedTensors(f.shape[0], buffer)
    if engine == "numba":
        status = np.empty(f.shape[0], dtype=np.int8)
        arrays = (f, SPD_RTOL, MAX_MAGNITUDE, t.J, t.L1, t.L2, t.M, t.N, t.Z, status)
        if fields is None:
            compiled(tensor_rows)(*arrays)
        else:
            compiled(tensor_field_rows)(*arrays, fields)
        if not status.any():
            return t
    # the NumPy pass below recomputes every row's fields; the rows the compiled pass cleared keep its values, so
    # that a row's result does not depend on the other rows of the batch (the engines differ in last bits)
    cleared = np.flatnonzero(status == OK) if engine == "numba" and fields is not None else None
    kept = [row[cleared] for row in fields] if cleared is not None else None
    for block in blocks(f.shape[0]):
        try:
            _check_block(f, t, block, per_block)
        except InertiaError:  # name the fault that blocks of ORDER_BLOCK rows, checked in turn, find first
            for part in blocks(block.stop, ORDER_BLOCK, block.start):
                _check_block(f, t, part, None)
            raise
    if kept is not None:
        for row, values in zip(fields, kept, strict=True):
            row[cleared] = values
    return t


def _check_block(f: np.ndarray, t: NormalisedTensors, block: slice, per_block) -> None:
    """The checks of the rows ``block`` in their order (entries, then definiteness), normalising them into
    ``t`` on the way."""
    rows = f[block]
    t.fill(rows, block, *check_entries(rows, block.start))
    J, L2, M = t.J[block], t.L2[block], t.M[block]
    if per_block is not None:
        D, E = per_block(block, t)
    else:
        D, E = reduced_determinant(J, L2, M), line_energy(J, t.L1[block], L2, M, t.Z[block])
    check_definite(rows, block.start, J, M, t.N[block], D, E)


def per_case(value, n: int, name: str, normal: bool = False) -> np.ndarray:
    """A scalar or an ``(n,)`` array of finite floats of magnitude at most ``MAX_MAGNITUDE`` (as the
    single-case API takes them), broadcast to ``(n,)``; with ``normal``, no nonzero subnormal number (the
    initial velocities, as :func:`hydrosleigh._validate.finite_float` refuses them)."""
    try:
        array = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise HydrosleighError(f"{name} must be a number or an array of {n} numbers") from exc
    if array.ndim > 1 or (array.ndim == 1 and array.shape[0] != n):
        raise HydrosleighError(f"{name} must be a number or have shape ({n},), got shape {array.shape}")
    array = np.broadcast_to(array, (n,))
    bad = ~np.isfinite(array)
    if np.any(bad):
        raise HydrosleighError(f"{name}[{int(np.argmax(bad))}] must be finite")
    large = np.abs(array) > MAX_MAGNITUDE
    if np.any(large):
        raise HydrosleighError(f"{name}[{int(np.argmax(large))}] {TOO_LARGE}, got {array[np.argmax(large)]:g}")
    if normal:
        lost = subnormal(array)
        if np.any(lost):
            i = int(np.argmax(lost))
            raise HydrosleighError(f"{name}[{i}] {SUBNORMAL}, got {array[i]:g}")
    return array.copy()
