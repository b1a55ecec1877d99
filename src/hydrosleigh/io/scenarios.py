"""Validated scenarios: what a scenario file describes, and how each kind runs.

:class:`Scenario` is a planar sleigh (given by its geometry or by its total tensor), :class:`SystemScenario`
a generic Euler--Poincare--Suslov system. Both are built by :func:`hydrosleigh.io.load_scenario`.
"""

from __future__ import annotations

import contextlib
from dataclasses import dataclass, field

import numpy as np

from ..eps import EPSSystem
from ..errors import HydrosleighError, ScenarioError
from ..sleigh import PlanarInertia, PlanarSleigh
from ..sleigh.explicit import TRANSITION
from .blade import IDEAL, Blade, model_trajectory

__all__ = ["Initial", "ScenarioKind", "Scenario", "SystemScenario", "default_times", "describe_kinds",
           "BUILTIN_SOURCE", "DEFAULT_SAMPLES", "MAX_SAMPLES"]

BUILTIN_SOURCE = "built-in example"
DEFAULT_SAMPLES = 1001
MAX_SAMPLES = 1_000_000  # a CSV of ~100 MB; more is a sweep or the library's job
DEFAULT_HALF_SPAN_T = 12.0


@dataclass(frozen=True)
class Initial:
    """The state at ``t = 0``."""

    omega: float
    v1: float
    phi: float = 0.0
    x: float = 0.0
    y: float = 0.0


KIND_DESCRIPTIONS = {
    "geometry": "a planar sleigh given by its geometry ([body], [shape], [fluid])",
    "inertia": "a planar sleigh given by its total tensor ([inertia])",
    "system": "a [system] scenario",
}


def describe_kinds(kinds) -> str:
    """``"a sleigh ... or a [system] scenario"``: the scenario kinds (:data:`schema.SCENARIO_KINDS`) in words."""
    return " or ".join(KIND_DESCRIPTIONS[kind] for kind in kinds)


class ScenarioKind:
    """What every scenario kind offers: ``source``, ``kind``, ``times``, ``trajectory()``, and
    :meth:`require`, by which a command states the kinds it takes."""

    source: str
    kind: str

    def require(self, command: str, kinds) -> None:
        """Refuse this scenario unless its kind is one of ``kinds`` (a :class:`ScenarioError` in one line,
        naming the file, the command and the kinds it takes)."""
        if self.kind not in kinds:
            raise ScenarioError(f"{command} takes {describe_kinds(kinds)}, not {KIND_DESCRIPTIONS[self.kind]}",
                                source=self.source)


@dataclass(frozen=True, eq=False)
class Scenario(ScenarioKind):
    """A validated planar sleigh scenario (kind ``"geometry"`` or ``"inertia"``).

    Attributes
    ----------
    source : str
        The file it came from, or ``"built-in example"``.
    sleigh : PlanarSleigh
    geometry : EllipticSleigh | RigidSleigh | None
        ``None`` when the total tensor was given directly.
    initial : Initial | None
    times : numpy array | None
        The time grid (the default grid when ``[time]`` is absent and initial data are given).
    data : dict
        The parsed TOML.
    blade : Blade
        How the blade is realised (``[blade]``; :mod:`hydrosleigh.io.blade`).
    """

    source: str
    sleigh: PlanarSleigh
    geometry: object
    initial: Initial | None
    times: np.ndarray | None
    data: dict = field(repr=False)
    drive: object = None  # a hydrosleigh.io.drive_reader.Drive when the scenario has [drive]
    blade: Blade = IDEAL
    vortices: tuple | None = None  # (BladedCylinderWithVortices, vortices) when it has [[vortex]]

    @property
    def kind(self) -> str:
        return "inertia" if self.geometry is None else "geometry"

    @property
    def inertia(self) -> PlanarInertia:
        return self.sleigh.inertia

    def require_initial(self) -> Initial:
        if self.initial is None:
            raise ScenarioError("missing table [initial] (omega and v1 are needed to simulate)",
                                source=self.source, field="initial")
        return self.initial

    def trajectory(self, method: str | None = None, **options):
        initial = self.require_initial()
        if self.drive is not None:
            with _naming(self.source):
                return self.drive.sleigh.trajectory(initial.omega, initial.v1, self.times, initial.phi, initial.x,
                                                    initial.y, rotor_rate0=self.drive.rotor_rate, **options)
        with _naming(self.source):
            if self.blade.model != "ideal":
                return model_trajectory(self.blade, self.sleigh, initial, self.times, method, **options)
            return self.sleigh.trajectory(initial.omega, initial.v1, self.times, initial.phi, initial.x,
                                          initial.y, method=method or "exact", **options)

    def asymptotics(self):
        if self.initial is None:
            return self.sleigh.asymptotics()
        i = self.initial
        return self.sleigh.asymptotics(i.omega, i.v1, i.phi, i.x, i.y)



@dataclass(frozen=True, eq=False)
class SystemScenario(ScenarioKind):
    """A generic EPS scenario (kind ``"system"``): ``[system]`` (algebra, inertia matrix, constraint covectors),
    ``[initial]`` (``velocity``, optional ``position``), ``[time]`` and optional ``[integration]``."""

    source: str
    system: EPSSystem
    velocity: np.ndarray
    position: np.ndarray
    times: np.ndarray
    options: dict
    data: dict = field(repr=False)
    kind = "system"

    def trajectory(self):
        with _naming(self.source):
            return self.system.simulate(self.velocity, self.times, position0=self.position, **self.options)


@contextlib.contextmanager
def _naming(source: str):
    """Errors of a run (a time grid out of reach, say) name the scenario file too."""
    try:
        yield
    except ScenarioError:
        raise
    except HydrosleighError as exc:
        raise ScenarioError(str(exc), source=source) from exc


def default_times(sleigh: PlanarSleigh, initial: Initial) -> np.ndarray:
    """A grid spanning the transition, ``T`` from -12 to 12 (or ``t`` in [-10, 10] without one)."""
    sol = sleigh.solution(initial.omega, initial.v1, initial.phi)
    if sol.regime == TRANSITION:
        half = DEFAULT_HALF_SPAN_T / sol.A
        centre = sol.time_shift
        return np.linspace(centre - half, centre + half, DEFAULT_SAMPLES)
    return np.linspace(-10.0, 10.0, DEFAULT_SAMPLES)



