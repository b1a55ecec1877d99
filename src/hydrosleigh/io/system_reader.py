"""The tables of a ``[system]`` scenario: a generic Euler--Poincare--Suslov system on se(2) or se(3)."""

from __future__ import annotations

import numpy as np

from ..eps import EPSSystem
from ..errors import ConstraintError, HydrosleighError
from ..inertia import spatial_rigid_inertia
from ..inertia.added import added_inertia
from ..shapes import SPATIAL_SHAPES
from . import schema
from .scenarios import SystemScenario
from .sleigh_reader import SleighReader

__all__ = ["SystemReader"]


class SystemReader(SleighReader):
    """Reads a ``[system]`` scenario (its ``[body]`` and ``[shape]`` may be planar: se2)."""

    def system_scenario(self, data: dict) -> SystemScenario:
        allowed = {"system", "initial", "time", "integration", "body", "shape", "fluid"}
        for name in data:
            if name not in allowed:
                raise self.error(name, f"not allowed in a [system] scenario (allowed: {', '.join(sorted(allowed))})")
        self.check_keys(data)
        if "circulation" in data.get("fluid", {}):
            raise self.error("fluid.circulation", "only for a planar sleigh scenario ([inertia] or [body] with a 2D "
                             "[shape]), not a [system] one")
        table = data["system"]
        algebra = table.get("algebra")
        if algebra not in ("se2", "se3"):
            raise self.error("system.algebra", f"must be \"se2\" or \"se3\", got {algebra!r}")
        dim = 3 if algebra == "se2" else 6
        inertia = self.system_inertia(data, algebra)
        raw = table.get("constraints", [])
        if not isinstance(raw, list):
            raise self.error("system.constraints", "must be an array of covectors")
        constraints = [self.vector(nu, f"system.constraints[{i}]", dim) for i, nu in enumerate(raw)]
        velocity, position = self.system_initial(data.get("initial"), dim)
        if "time" not in data:
            raise self.error("time", "missing: a [system] scenario needs [time]")
        times = self.times(data["time"], None, None)
        options = self.integration(data.get("integration", {}))
        try:
            system = EPSSystem(algebra, inertia, constraints)
            system.check_initial_velocity(velocity)
        except ConstraintError as exc:
            field_name = "initial.velocity" if "initial velocity" in str(exc) else "system.constraints"
            raise self.error(field_name, str(exc)) from exc
        except HydrosleighError as exc:
            raise self.error("system.inertia", str(exc)) from exc
        return SystemScenario(self.source, system, velocity, position, times, options, data)

    def system_inertia(self, data: dict, algebra: str) -> np.ndarray:
        """``system.inertia`` (a matrix), or a rigid ``[body]`` plus the added inertia of ``[shape]``."""
        dim = 3 if algebra == "se2" else 6
        geometric = [name for name in ("body", "shape", "fluid") if name in data]
        if "inertia" in data["system"]:
            if geometric:
                raise self.error("system.inertia", f"give either system.inertia or [{geometric[0]}], not both")
            return self.matrix(data["system"], "system", "inertia", dim)
        if "body" not in data:
            raise self.error("system.inertia", "missing: give the total tensor or a [body] (with [shape], [fluid])")
        if algebra == "se2":
            return self.geometry(data).total_inertia().matrix
        body = data["body"]
        mass = self.number(body, "body", "mass", positive=True)
        inertia = self.matrix(body, "body", "inertia", 3)
        com = self.vector(body.get("center_of_mass", [0.0, 0.0, 0.0]), "body.center_of_mass", 3)
        total = spatial_rigid_inertia(mass, inertia, com)
        if "shape" in data:
            density = self.values(data.get("fluid", {}), schema.scenario_table("fluid"), kind="system")["density"]
            total = total + density * self.spatial_added_inertia(data["shape"])
        return total

    def spatial_added_inertia(self, table: dict) -> np.ndarray:
        shape = self.other_shape(table)
        if not isinstance(shape, SPATIAL_SHAPES):
            raise self.error("shape.kind", f"a se3 system needs a 3D shape (ellipsoid or mesh), got {table['kind']!r}")
        try:
            return added_inertia(shape, density=1.0).matrix
        except HydrosleighError as exc:
            raise self.error("shape", str(exc)) from exc

    def system_initial(self, table: dict | None, dim: int) -> tuple[np.ndarray, np.ndarray]:
        if table is None:
            raise self.error("initial", "missing: a [system] scenario needs initial.velocity")
        for key in table:
            if key not in ("velocity", "position"):
                raise self.error(f"initial.{key}", "unknown key for a [system] scenario (allowed: position, velocity)")
        if "velocity" not in table:
            raise self.error("initial.velocity", "missing")
        velocity = self.vector(table["velocity"], "initial.velocity", dim)
        position_size = 2 if dim == 3 else 3
        position = self.vector(table.get("position", [0.0] * position_size), "initial.position", position_size)
        return velocity, position

    def integration(self, table: dict) -> dict:
        """The options given in ``[integration]`` (the others keep the integrator's defaults)."""
        values = self.values(table, schema.scenario_table("integration"))
        return {name: value for name, value in values.items() if value is not None}
