"""The energy account of a driven motion: the work of the inputs and the energy taken by the losses.

A driven sleigh (a rotor, :mod:`hydrosleigh.models.rotor`; a moving mass,
:mod:`hydrosleigh.models.moving_mass`) has an energy ``H`` (body, fluid and the internal part) whose rate
is the power of the inputs less the power of the losses, the constraint reactions doing no work. The work
``W`` and the dissipated energy ``D`` are integrated with the motion, as two more components of the state,
from ``t = 0``,

.. math:: W(t) = \\int_0^t P_{\\mathrm{in}}\\,\\mathrm ds, \\qquad
          D(t) = \\int_0^t P_{\\mathrm{loss}}\\,\\mathrm ds, \\qquad
          r(t) = H(t) - H(0) - W(t) + D(t),

and the residual ``r`` of the balance vanishes for the exact motion (the energy theorem of the forced EPS
equations, eq. (10) of [1], derived for each drive in its module): its size measures the integration
error. :class:`EnergyAccount` is the record of these samples, the base of the runs of both drives.

References
----------
.. [1] Yu. N. Fedorov and L. C. Garcia-Naranjo, "The hydrodynamic Chaplygin sleigh",
   J. Phys. A: Math. Theor. 43 (2010) 434013, arXiv:1004.4484.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np

from .. import _scipy as scipy  # scipy.integrate on first use
from .._types import Trajectory
from ..errors import HydrosleighError

__all__ = ["EnergyAccount", "EnergyAccountError", "energy_balance_error", "integrate_with_account"]

_ACCOUNT = ("input_power", "loss_power", "work", "dissipated")


class EnergyAccountError(HydrosleighError):
    """A field of an energy account has the wrong shape for the trajectory's time grid, or is not finite."""


@dataclass(frozen=True, eq=False, kw_only=True)
class EnergyAccount:
    """A driven motion's :class:`~hydrosleigh._types.Trajectory` and its energy account, one sample per time.

    Parameters
    ----------
    trajectory : Trajectory
        The motion; its ``energy`` is ``H(t)`` on its time grid ``t``.
    initial_energy : float
        ``H(0)``, the energy of the initial state at ``t = 0`` (which need not be on the grid).
    input_power, loss_power : (N,) arrays
        The power of the inputs and the power taken by the losses (non-negative for viscous losses).
    work, dissipated : (N,) arrays
        Their integrals from ``t = 0`` (negative times integrate backwards).

    Attributes
    ----------
    energy_balance_residual : (N,) array
        ``H(t) - H(0) - work + dissipated``, zero for the exact motion.

    Every field is checked in ``__post_init__``: one finite value per time of the trajectory, else
    :class:`EnergyAccountError` naming the field. A subclass lists its own sampled fields in
    ``_sampled`` (leading axis of length ``N``, finite), checked the same way.
    """

    trajectory: Trajectory
    initial_energy: float
    input_power: np.ndarray
    loss_power: np.ndarray
    work: np.ndarray
    dissipated: np.ndarray
    energy_balance_residual: np.ndarray = field(init=False)
    _sampled: ClassVar[tuple[str, ...]] = ()

    def __post_init__(self):
        if not isinstance(self.trajectory, Trajectory):
            raise EnergyAccountError("trajectory: expected a hydrosleigh Trajectory, got "
                                     f"{type(self.trajectory).__name__}")
        t = self.trajectory.t
        try:
            initial = float(self.initial_energy)
        except (TypeError, ValueError):
            raise EnergyAccountError("initial_energy: expected a number") from None
        if not np.isfinite(initial):
            raise EnergyAccountError(f"initial_energy: not finite ({initial})")
        object.__setattr__(self, "initial_energy", initial)
        _check_samples(self.trajectory.energy, "trajectory.energy", t, vector=True)
        for name in _ACCOUNT:
            object.__setattr__(self, name, _check_samples(getattr(self, name), name, t, vector=True))
        for name in self._sampled:
            object.__setattr__(self, name, _check_samples(getattr(self, name), name, t, vector=False))
        residual = self.trajectory.energy - initial - self.work + self.dissipated
        object.__setattr__(self, "energy_balance_residual", _check_samples(residual, "energy_balance_residual", t,
                                                                           vector=True))

    @property
    def max_energy_balance_error(self) -> float:
        """Largest ``|residual|`` relative to the energy scale (energies, work, losses):
        :func:`energy_balance_error`."""
        return energy_balance_error(self.trajectory.energy, self.work, self.dissipated, self.energy_balance_residual)

    def check_balance(self, tolerance: float | None) -> None:
        """Raise :class:`~hydrosleigh.errors.HydrosleighError` when :attr:`max_energy_balance_error` exceeds
        ``tolerance`` (``None`` skips the check)."""
        if tolerance is not None and self.max_energy_balance_error > tolerance:
            raise HydrosleighError(
                f"energy balance fails by {self.max_energy_balance_error:.3g} (relative), more than "
                f"balance_tolerance = {tolerance:g}: tighten rtol/atol or shorten the time grid"
            )


def _check_samples(value, name: str, t: np.ndarray, *, vector: bool) -> np.ndarray:
    """``value`` as float64 with one finite sample per time of ``t`` (shape ``(N,)`` when ``vector``)."""
    try:
        array = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise EnergyAccountError(f"{name}: expected an array of numbers") from None
    n = t.shape[0]
    if (array.shape != (n,)) if vector else (array.shape[:1] != (n,)):
        expected = f"({n},)" if vector else f"({n}, ...)"
        raise EnergyAccountError(f"{name}: expected shape {expected}, one sample per time of the trajectory, "
                                 f"got {array.shape}")
    bad = ~np.isfinite(array).reshape(n, int(np.prod(array.shape[1:]))).all(axis=1)
    if bad.any():
        raise EnergyAccountError(f"{name}: not finite at t = {t[np.argmax(bad)]:g}")
    return array


def energy_balance_error(energy, work, dissipated, residual) -> float:
    """The largest residual of the energy balance relative to the energy scale.

    .. math:: \\frac{\\max_t |r(t)|}{\\max\\left(\\max_t |H|, \\max_t |W|, \\max_t D, \\epsilon\\right)},

    ``r = H(t) - H(0) - W + D`` (module docstring), ``epsilon`` the smallest positive normal float64 (so that a
    motion at rest gives 0, not 0/0).
    """
    scale = max(float(np.max(np.abs(energy))), float(np.max(np.abs(work))), float(np.max(dissipated)),
                np.finfo(np.float64).tiny)
    return float(np.max(np.abs(residual)) / scale)


def integrate_with_account(rhs: Callable, y0, t, method: str, rtol: float, atol: float):
    """The motion on the grid ``t`` from ``y0`` at ``t = 0``, with the work and the dissipated energy.

    ``rhs(time, y)`` returns ``(y', input_power, loss_power)``; the two powers are integrated as two more
    components of the state, starting from 0 at ``t = 0``, forwards for ``t >= 0`` and backwards for ``t < 0``.
    Returns ``(states, work, dissipated)``, ``states`` of shape ``(N, len(y0))``.
    """
    y_start = np.concatenate([np.asarray(y0, dtype=np.float64), [0.0, 0.0]])

    def augmented(time, y):
        derivative, input_power, loss_power = rhs(time, y[:-2])
        return np.concatenate([derivative, [input_power, loss_power]])

    states = _solve(augmented, y_start, t, method, rtol, atol)
    return states[:, :-2], states[:, -2], states[:, -1]


def _solve(rhs, y0, t, method, rtol, atol) -> np.ndarray:
    """States at the grid ``t`` from ``y0`` at ``t = 0``, integrating forwards and backwards."""
    parts = []
    for targets in (t[t < 0.0][::-1], t[t >= 0.0]):
        if targets.size == 0:
            parts.append(np.empty((0, y0.size)))
            continue
        if targets[-1] == 0.0:
            parts.append(np.repeat(y0[None, :], targets.size, axis=0))
            continue
        solution = scipy.integrate.solve_ivp(rhs, (0.0, float(targets[-1])), y0, method=method, t_eval=targets,
                                             rtol=rtol, atol=atol)
        if solution.status != 0:
            raise HydrosleighError(f"integration failed: {solution.message}")
        parts.append(solution.y.T)
    return np.concatenate([parts[0][::-1], parts[1]])
