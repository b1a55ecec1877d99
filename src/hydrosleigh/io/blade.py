"""The ``[blade]`` table of a planar scenario: how the blade is realised.

``model = "ideal"`` (the nonholonomic constraint of the reference paper, the default), ``"friction"``
(the free body with a viscous force ``-chi v2`` across the blade, ``friction = chi``; see
:class:`hydrosleigh.FrictionSleigh`) or ``"vakonomic"`` (the limit of a large normal added mass; see
:class:`hydrosleigh.VakonomicSleigh`). The friction model is dissipative and runs forwards from ``t = 0``
only, so its time grid must start at ``t >= 0``; without ``[time]`` the non-ideal models run from 0 to
the end of the ideal sleigh's default grid.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import HydrosleighError
from ..models.friction import FrictionSleigh
from ..models.vakonomic import VakonomicSleigh
from .tables import _columns_csv

__all__ = ["MODELS", "Blade", "IDEAL", "read_blade", "blade_times", "model_of", "model_trajectory", "blade_csv",
           "comparison_columns", "blade_summary", "describe_blade", "BLADE_MEASURES", "blade_measures",
           "realisation_conflict", "check_realisable"]

MODELS = ("ideal", "friction", "vakonomic")
FRICTION_METHOD = "LSODA"  # with the analytic Jacobian: 10x faster than SciPy's Radau here, as accurate
BLADE_HEADER = "t,omega,v1,v2,phi,x,y,energy"


@dataclass(frozen=True)
class Blade:
    """A validated ``[blade]`` table."""

    model: str = "ideal"
    friction: float | None = None

    def as_dict(self) -> dict:
        return {"model": self.model, "friction": self.friction}


IDEAL = Blade()


def read_blade(reader, table: dict | None) -> Blade:
    """The ``[blade]`` table through ``reader`` (a :class:`~hydrosleigh.io.values.ValueReader`)."""
    if table is None:
        return IDEAL
    model = table.get("model", "ideal")
    if model not in MODELS:
        raise reader.error("blade.model", f"must be one of {', '.join(repr(m) for m in MODELS)}, got {model!r}")
    if model != "friction":
        if "friction" in table:
            raise reader.error("blade.friction", f"only for model = \"friction\" (this blade is {model!r})")
        return Blade(model)
    if "friction" not in table:
        raise reader.error("blade.friction", "missing: model = \"friction\" needs friction = chi >= 0")
    return Blade(model, reader.real(table["friction"], "blade.friction", nonnegative=True))


def blade_times(reader, blade: Blade, times, has_time_table: bool):
    """The time grid of a non-ideal blade: from the ideal grid, starting at 0 when it was defaulted; a
    given grid for the friction model must start at ``t >= 0``."""
    if times is None or blade.model == "ideal":
        return times
    if not has_time_table:
        stop = float(times[-1]) if times[-1] > 0.0 else 10.0
        return np.linspace(0.0, stop, times.size)
    if blade.model == "friction" and times[0] < 0.0:
        raise reader.error("time.start", f"must be >= 0 for [blade] model = \"friction\" (a dissipative model "
                                         f"runs forwards from t = 0), got {times[0]:g}")
    return times


def model_of(blade: Blade, sleigh):
    """The model object of ``blade`` for the ideal ``sleigh``."""
    if blade.model == "friction":
        return FrictionSleigh(sleigh.inertia, friction=blade.friction)
    if blade.model == "vakonomic":
        return VakonomicSleigh(sleigh.inertia)
    return sleigh


def model_trajectory(blade: Blade, sleigh, initial, times, method: str | None = None, **options):
    """The trajectory of the realisation ``blade`` (``method``: the ideal sleigh's ``exact``/``numeric``;
    the friction model takes ``numeric`` (LSODA with the analytic Jacobian) or a SciPy name)."""
    model = model_of(blade, sleigh)
    args = (initial.omega, initial.v1, times, initial.phi, initial.x, initial.y)
    if blade.model == "ideal":
        return model.trajectory(*args, method=method or "exact", **options)
    if method == "exact":
        raise HydrosleighError(f"--method exact: the {blade.model} model has no closed form (use numeric)")
    if blade.model == "friction":
        return model.trajectory(*args, method=FRICTION_METHOD if method in (None, "numeric") else method, **options)
    return model.trajectory(*args, **options)


def blade_csv(trajectory) -> str:
    """A realisation's trajectory as CSV: ``t,omega,v1,v2,phi,x,y,energy``."""
    table = np.column_stack([trajectory.t, trajectory.omega, trajectory.v1, trajectory.v2, trajectory.phi,
                             trajectory.x, trajectory.y, trajectory.energy])
    return _columns_csv(BLADE_HEADER, table)


def comparison_columns(ideal, others: dict) -> tuple[str, np.ndarray]:
    """Header and table of the differences in time between each trajectory of ``others`` (name -> trajectory
    on the grid of ``ideal``) and the ideal one: distance of P, angle, omega, v1, and the slip v2."""
    names, columns = ["t"], [ideal.t]
    for name, traj in others.items():
        names += [f"{name}_distance", f"{name}_dphi", f"{name}_domega", f"{name}_dv1", f"{name}_v2"]
        columns += [np.hypot(traj.x - ideal.x, traj.y - ideal.y), traj.phi - ideal.phi, traj.omega - ideal.omega,
                    traj.v1 - ideal.v1, traj.v2]
    return ",".join(names), np.column_stack(columns)


def blade_summary(blade: Blade, trajectory) -> dict:
    """The ``blade`` entry of ``summary.json``: the model, its friction, energy at the ends, largest slip."""
    return {**blade.as_dict(), "energy_final": float(trajectory.energy[-1]),
            "energy_lost": float(trajectory.energy[0] - trajectory.energy[-1]),
            "max_slip": float(np.max(np.abs(trajectory.v2))),
            "max_multiplier": float(np.max(np.abs(trajectory.multipliers))) if trajectory.multipliers.size else 0.0}


def describe_blade(blade: Blade, trajectory) -> str:
    data = blade_summary(blade, trajectory)
    friction = f" chi={data['friction']:.6g}" if blade.friction is not None else ""
    return (f"  blade: {blade.model}{friction}; energy lost {data['energy_lost']:.6g}, largest slip |v2| "
            f"{data['max_slip']:.3g} (the ideal sleigh's data above are the reference)")


BLADE_MEASURES = ("blade_energy_lost", "blade_max_deviation")


def blade_measures(scenario) -> dict:
    """Sweep columns of a scenario with a ``[blade]``: the energy the realisation loses over the grid and the
    largest distance of its P from the ideal sleigh's (both 0 for the ideal blade)."""
    if scenario.blade.model == "ideal":
        return dict.fromkeys(BLADE_MEASURES, 0.0)
    traj = scenario.trajectory()
    i = scenario.initial
    ideal = scenario.sleigh.trajectory(i.omega, i.v1, traj.t, i.phi, i.x, i.y)
    return {"blade_energy_lost": float(traj.energy[0] - traj.energy[-1]),
            "blade_max_deviation": float(np.max(np.hypot(traj.x - ideal.x, traj.y - ideal.y)))}


def realisation_conflict(sleigh, drive) -> tuple[str, str] | None:
    """``(field, message)`` when a sleigh cannot take a non-ideal blade: the realisations are built for the
    free sleigh, without circulation and without a drive; ``None`` when it can."""
    if drive is not None:
        return "drive", "the friction and vakonomic blades are for the free sleigh, not a [drive] scenario"
    if type(sleigh).__name__ != "PlanarSleigh":
        return "fluid.circulation", "the friction and vakonomic blades are for a sleigh without circulation"
    return None


def check_realisable(reader, blade: Blade, sleigh, drive) -> None:
    """Refuse ``[blade] model = "friction" | "vakonomic"`` where :func:`realisation_conflict` says so."""
    conflict = realisation_conflict(sleigh, drive)
    if blade.model != "ideal" and conflict is not None:
        raise reader.error("blade.model", conflict[1])
