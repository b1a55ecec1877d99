"""The tables of a planar sleigh scenario: ``[inertia]``, or ``[body]``, ``[shape]``, ``[fluid]``; and
``[initial]``, ``[time]``."""

from __future__ import annotations

import numpy as np

from ..errors import HydrosleighError, ScenarioError
from ..models.circulation import CirculationSleigh, shape_conformal_center
from ..shapes import PLANAR_SHAPES
from ..sleigh import EllipticSleigh, PlanarInertia, PlanarSleigh, RigidSleigh
from . import schema
from .scenarios import DEFAULT_SAMPLES, MAX_SAMPLES, Initial, default_times
from .shape_table import shape_from_mapping
from .values import ValueReader, type_name

__all__ = ["SleighReader"]

_TABLES = {table.name: None if table.open_keys else set(table.names) for table in schema.SCENARIO_TABLES}
_ELLIPSE_KEYS = set(schema.SLEIGH_ELLIPSE_KEYS)
_CIRCULATION_KEYS = {"circulation", "density"}


class SleighReader(ValueReader):
    """Reads the tables of a planar sleigh scenario."""

    def check_tables(self, data: dict) -> None:
        self.check_keys(data)
        fluid_only_circulates = "inertia" in data and set(data.get("fluid", {})) <= _CIRCULATION_KEYS
        if "inertia" in data and (any(t in data for t in ("body", "shape")) or not fluid_only_circulates):
            raise self.error("inertia", "give either [inertia] or the geometry ([body], [shape], [fluid]), not both"
                             " (with [inertia], [fluid] takes only circulation and density)")
        if "inertia" not in data and "body" not in data:
            raise self.error("body", "missing: give the geometry ([body], [shape], [fluid]) or [inertia]")
        if "fluid" in data and "shape" not in data and "inertia" not in data:
            raise self.error("shape", "missing: [fluid] needs a [shape] to compute the added inertia")

    def check_keys(self, data: dict) -> None:
        for name, value in data.items():
            if name not in _TABLES:
                raise self.error(name, f"unknown table or key (expected one of {', '.join(_TABLES)})")
            if name == "vortex":
                continue  # an array of tables, read by hydrosleigh.io.vortex_reader
            if not isinstance(value, dict):
                raise self.error(name, "must be a table, e.g. [" + name + "]")
            allowed = _TABLES[name]
            if allowed is not None:
                for key in value:
                    if key not in allowed:
                        raise self.error(f"{name}.{key}", f"unknown key (allowed: {', '.join(sorted(allowed))})")


    def sleigh(self, data: dict):
        try:
            if "inertia" in data:
                inertia, geometry = self.total_tensor(data["inertia"]), None
            else:
                geometry = self.geometry(data)
                inertia = geometry.total_inertia()
        except ScenarioError:
            raise
        except HydrosleighError as exc:
            table = "inertia" if "inertia" in data else "body"
            raise self.error(table, str(exc)) from exc
        fluid = data.get("fluid", {})
        circulation = self.number(fluid, "fluid", "circulation", default=0.0)
        if circulation == 0.0:
            return PlanarSleigh(inertia), geometry
        density = self.number(fluid, "fluid", "density", default=1.0, nonnegative=True)
        return CirculationSleigh(inertia, circulation, density, self.conformal_center(data, geometry)), geometry

    def conformal_center(self, data: dict, geometry) -> tuple[float, float]:
        """``[inertia] conformal_center``, or the conformal centre of the geometry's shape."""
        if "inertia" in data:
            return self.pair(data["inertia"], "inertia", "conformal_center", default=(0.0, 0.0))
        try:
            return shape_conformal_center(geometry)
        except HydrosleighError as exc:
            raise self.error("fluid.circulation", str(exc)) from exc

    def total_tensor(self, table: dict) -> PlanarInertia:
        table = {key: value for key, value in table.items() if key != "conformal_center"}
        if "matrix" in table:
            if len(table) > 1:
                raise self.error("inertia.matrix", "give either matrix or J, L1, L2, M, N, Z, not both")
            matrix = self.matrix(table, "inertia", "matrix", 3)
            try:
                return PlanarInertia.from_matrix(matrix)
            except HydrosleighError as exc:
                raise self.error("inertia.matrix", str(exc)) from exc
        return PlanarInertia(**{k: self.number(table, "inertia", k) for k in ("J", "L1", "L2", "M", "N", "Z")})


    def geometry(self, data: dict):
        body = data["body"]
        mass = self.number(body, "body", "mass", positive=True)
        inertia = self.number(body, "body", "inertia", positive=True)
        com = self.pair(body, "body", "center_of_mass", default=(0.0, 0.0))
        density = self.values(data.get("fluid", {}), schema.scenario_table("fluid"), kind="geometry")["density"]
        shape = data.get("shape")
        if shape is None:
            return RigidSleigh(mass, inertia, com, shape=None, density=0.0)
        kind = shape.get("kind")
        if kind is None:
            raise self.error("shape.kind", "missing (e.g. kind = \"ellipse\")")
        if not isinstance(kind, str):
            raise self.error("shape.kind", f"must be a string such as \"ellipse\", got {type_name(kind)}")
        if kind == "ellipse":
            return self.ellipse(shape, mass, inertia, com, density)
        planar = self.other_shape(shape)
        if not isinstance(planar, PLANAR_SHAPES):
            raise self.error("shape.kind", f"a planar sleigh needs a 2D shape, got {kind!r} (3D: a [system] scenario)")
        return RigidSleigh(mass, inertia, com, shape=planar, density=density)

    def ellipse(self, shape, mass, inertia, com, density):
        for key in shape:
            if key not in _ELLIPSE_KEYS:
                allowed = ", ".join(sorted(_ELLIPSE_KEYS))
                raise self.error(f"shape.{key}", f"unknown key for an ellipse (allowed: {allowed})")
        semi_axes = self.pair(shape, "shape", "semi_axes")
        if semi_axes[1] <= 0.0 or semi_axes[0] <= 0.0:
            raise self.error("shape.semi_axes", f"must be positive, got {list(semi_axes)}")
        if semi_axes[0] < semi_axes[1]:
            raise self.error("shape.semi_axes", f"need A >= B (major axis first), got {list(semi_axes)}")
        return EllipticSleigh(
            semi_axes=semi_axes, mass=mass, inertia=inertia, center_of_mass=com,
            blade_angle=self.number(shape, "shape", "blade_angle", default=0.0),
            center=self.pair(shape, "shape", "center", default=(0.0, 0.0)), density=density,
        )

    def other_shape(self, shape: dict):
        try:
            return shape_from_mapping(shape, base_dir=self.base_dir)
        except ScenarioError as exc:
            raise ScenarioError(str(exc), source=self.source) from exc
        except HydrosleighError as exc:
            raise self.error("shape", str(exc)) from exc

    def initial(self, table: dict | None) -> Initial | None:
        if table is None:
            return None
        for key in ("velocity", "position"):
            if key in table:
                raise self.error(f"initial.{key}", "belongs to a [system] scenario (a sleigh takes omega, v1, ...)")
        values = self.values(table, schema.scenario_table("initial"), kind="geometry")
        if values["v2"] != 0.0:
            raise self.error("initial.v2", f"violates the blade constraint v2 = 0 (residual {values['v2']:g})")
        return Initial(**{name: values[name] for name in ("omega", "v1", "phi", "x", "y")})

    def times(self, table: dict | None, sleigh: PlanarSleigh, initial: Initial | None):
        if table is None and isinstance(sleigh, CirculationSleigh) and initial is not None:
            return sleigh.default_times(initial.omega, initial.v1, DEFAULT_SAMPLES)
        if table is None:
            return default_times(sleigh, initial) if initial is not None else None
        values = self.values(table, schema.scenario_table("time"))
        start, stop, samples = values["start"], values["stop"], values["samples"]
        if samples < 2 or samples > MAX_SAMPLES:
            raise self.error("time.samples", f"must be between 2 and {MAX_SAMPLES}, got {samples}")
        if not stop > start:
            raise self.error("time.stop", f"must be greater than time.start ({start}), got {stop}")
        return np.linspace(start, stop, samples)

