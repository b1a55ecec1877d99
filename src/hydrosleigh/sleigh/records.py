"""Named records shared by the single-case and batch paths: the :class:`Regime` of an explicit solution and
the :class:`SolutionArrays` of many transition-regime solutions (section 4 of [1]_).

References
----------
.. [1] Yu. N. Fedorov and L. C. Garcia-Naranjo, "The hydrodynamic Chaplygin sleigh",
   J. Phys. A: Math. Theor. 43 (2010) 434013, arXiv:1004.4484.
"""

from __future__ import annotations

import enum
import operator
from dataclasses import dataclass, fields

import numpy as np

from ..errors import HydrosleighError
from ..kernels import sleigh as k

__all__ = ["Regime", "SolutionArrays"]


class Regime(enum.StrEnum):
    """Regime of the explicit solution (section 4 of [1]_); the values are what the CLI and
    the JSON print, :attr:`code` the integer of the batch arrays."""

    TRANSITION = "transition"  # heteroclinic arc between two equilibria of the line L1 w + Z v1 = 0
    EQUILIBRIUM = "equilibrium"  # the initial state lies on the line of equilibria: uniform motion
    ALL_EQUILIBRIA = "all-equilibria"  # L1 = Z = 0: every state is an equilibrium
    REST = "rest"  # zero energy

    @property
    def code(self) -> int:
        return _CODES[self]

    @classmethod
    def from_code(cls, code) -> Regime:
        return _ORDER[int(code)]


_CODES = {Regime.TRANSITION: k.TRANSITION, Regime.EQUILIBRIUM: k.EQUILIBRIUM,
          Regime.ALL_EQUILIBRIA: k.ALL_EQUILIBRIA, Regime.REST: k.REST}  # the kernels' codes
_ORDER = tuple(sorted(_CODES, key=_CODES.get))


@dataclass(frozen=True, eq=False)
class SolutionArrays:
    """The constants of ``n`` transition-regime solutions, each an ``(n,)`` float64 array.

    ``A, tau0, sigma`` and ``alpha, beta, c1, c2`` of the explicit solution (eqs. (20), (21) of [1]_),
    ``Z, L1, D`` of the (normalised) tensor and the configuration ``phi0, x0, y0`` at
    ``t = 0``. Scalars broadcast to the common length.
    """

    A: np.ndarray
    tau0: np.ndarray
    sigma: np.ndarray
    alpha: np.ndarray
    beta: np.ndarray
    c1: np.ndarray
    c2: np.ndarray
    Z: np.ndarray
    L1: np.ndarray
    D: np.ndarray
    phi0: np.ndarray
    x0: np.ndarray
    y0: np.ndarray

    def __post_init__(self):
        values = [getattr(self, name) for name in _NAMES]
        if all(type(v) is np.ndarray and v.dtype == np.float64 and v.ndim == 1 and v.flags.c_contiguous
               for v in values) and len({v.shape for v in values}) == 1:
            return  # already what the fields hold
        values = [np.atleast_1d(np.asarray(v, dtype=np.float64)) for v in values]
        shape = values[0].shape
        if any(value.shape != shape for value in values):
            try:
                values = np.broadcast_arrays(*values)
            except ValueError as exc:
                raise HydrosleighError(f"SolutionArrays: fields of different lengths ({exc})") from exc
        if values[0].ndim != 1:
            raise HydrosleighError(f"SolutionArrays: fields must be 1-D, got shape {values[0].shape}")
        for name, value in zip(_NAMES, values, strict=True):
            object.__setattr__(self, name, value if value.flags.c_contiguous else np.ascontiguousarray(value))

    @classmethod
    def from_rows(cls, rows: np.ndarray) -> SolutionArrays:
        """The record whose fields are the rows of a ``(13, n)`` float64 C-contiguous array, in declaration
        order (no conversions: the internal fast path of the single-case API)."""
        record = object.__new__(cls)
        record.__dict__.update(zip(_NAMES, rows, strict=True))  # what the frozen __init__ would set, field by field
        return record

    def __len__(self) -> int:
        return self.A.shape[0]

    def arrays(self) -> tuple[np.ndarray, ...]:
        """The fields in declaration order (the order the compiled kernels take them in)."""
        return _FIELDS_IN_ORDER(self)

    def take(self, rows) -> SolutionArrays:
        """The solutions at ``rows`` (an index array or a slice)."""
        return SolutionArrays(*(a[rows] for a in self.arrays()))


_NAMES = tuple(f.name for f in fields(SolutionArrays))
_FIELDS_IN_ORDER = operator.attrgetter(*_NAMES)
