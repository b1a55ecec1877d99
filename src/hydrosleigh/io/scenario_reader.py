"""TOML scenario files -> validated library objects (the format of DESIGN.md).

A scenario gives the sleigh either by its total tensor (``[inertia]`` with ``J L1 L2 M N Z``) or by its
geometry (``[body]``, optionally ``[shape]`` and ``[fluid]``), and optionally the initial state
(``[initial]``: ``omega``, ``v1`` required, ``phi``, ``x``, ``y`` default 0) and the time grid
(``[time]``: ``start``, ``stop``, ``samples``). Unknown tables and keys are errors. Without ``[time]`` the
grid spans the transition: ``T = A t + tau0`` from -12 to 12 (``sech 12 = 1e-5``), 1001 samples.
Every error names the file and the field (``ScenarioError``).
"""

from __future__ import annotations

import contextlib
import math
import tomllib
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path

import numpy as np

from .._validate import MAX_MAGNITUDE, TOO_LARGE
from ..eps import EPSSystem
from ..errors import ConstraintError, HydrosleighError, ScenarioError
from ..inertia import spatial_rigid_inertia
from ..sleigh import EllipticSleigh, PlanarInertia, PlanarSleigh, RigidSleigh
from ..sleigh.explicit import TRANSITION

BUILTIN_SOURCE = "built-in example"
DEFAULT_SAMPLES = 1001
MAX_SAMPLES = 1_000_000  # a CSV of ~100 MB; more is a sweep or the library's job
DEFAULT_HALF_SPAN_T = 12.0

_TABLES = {
    "fluid": {"density"},
    "body": {"mass", "inertia", "center_of_mass"},
    "shape": None,  # keys depend on the kind
    "inertia": {"J", "L1", "L2", "M", "N", "Z", "matrix"},
    "initial": {"omega", "v1", "v2", "phi", "x", "y", "velocity", "position"},
    "system": {"algebra", "inertia", "constraints"},
    "integration": {"method", "rtol", "atol", "project"},
    "time": {"start", "stop", "samples"},
}
_ELLIPSE_KEYS = {"kind", "semi_axes", "center", "blade_angle"}


@dataclass(frozen=True)
class Initial:
    """The state at ``t = 0``."""

    omega: float
    v1: float
    phi: float = 0.0
    x: float = 0.0
    y: float = 0.0


@dataclass(frozen=True, eq=False)
class Scenario:
    """A validated scenario.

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
    """

    source: str
    sleigh: PlanarSleigh
    geometry: object
    initial: Initial | None
    times: np.ndarray | None
    data: dict = field(repr=False)

    @property
    def inertia(self) -> PlanarInertia:
        return self.sleigh.inertia

    def require_initial(self) -> Initial:
        if self.initial is None:
            raise ScenarioError("missing table [initial] (omega and v1 are needed to simulate)",
                                source=self.source, field="initial")
        return self.initial

    def trajectory(self, method: str = "exact", **options):
        initial = self.require_initial()
        with _naming(self.source):
            return self.sleigh.trajectory(initial.omega, initial.v1, self.times, initial.phi, initial.x,
                                          initial.y, method=method, **options)

    def asymptotics(self):
        if self.initial is None:
            return self.sleigh.asymptotics()
        i = self.initial
        return self.sleigh.asymptotics(i.omega, i.v1, i.phi, i.x, i.y)


# -- reading -------------------------------------------------------------------------------------
def load_scenario(path: str | Path | None = None) -> Scenario | SystemScenario:
    """Read and validate a scenario file; ``None`` gives the built-in example."""
    if path is None:
        text = resources.files("hydrosleigh").joinpath("data/example.toml").read_text(encoding="utf-8")
        return scenario_from_mapping(parse_toml(text, BUILTIN_SOURCE), BUILTIN_SOURCE)
    return scenario_from_mapping(read_toml_file(path), str(path), base_dir=Path(path).parent)


def read_toml_file(path: str | Path, what: str = "a TOML file") -> dict:
    """Parse a TOML file; a missing, unreadable or malformed file is a :class:`ScenarioError` naming it."""
    source = str(path)
    path = Path(path)
    if path.is_dir():
        raise ScenarioError(f"is a directory, expected {what}", source=source)
    if not path.exists():
        raise ScenarioError("no such file", source=source)
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise ScenarioError(f"cannot be read: {exc}", source=source) from exc
    return parse_toml(text, source)


def parse_toml(text: str, source: str) -> dict:
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ScenarioError(f"malformed TOML: {exc}", source=source) from exc


def scenario_from_mapping(data: dict, source: str = "<scenario>", base_dir=None) -> Scenario | SystemScenario:
    """Build a :class:`Scenario` (or a :class:`SystemScenario` for ``[system]``) from a parsed TOML
    mapping, validating every key; ``base_dir`` resolves relative mesh paths."""
    reader = _Reader(source, base_dir)
    if "system" in data:
        return reader.system_scenario(data)
    reader.check_tables(data)
    if "integration" in data:
        raise reader.error("integration", "only for a [system] scenario (the sleigh's numeric method uses defaults)")
    sleigh, geometry = reader.sleigh(data)
    initial = reader.initial(data.get("initial"))
    times = reader.times(data.get("time"), sleigh, initial)
    return Scenario(source=source, sleigh=sleigh, geometry=geometry, initial=initial, times=times, data=data)


class _Reader:
    """Validation helpers that know the source file, so every error names file and field."""

    def __init__(self, source: str, base_dir=None):
        self.source = source
        self.base_dir = base_dir

    def error(self, field_name: str, message: str) -> ScenarioError:
        return ScenarioError(message, source=self.source, field=field_name)

    def check_tables(self, data: dict) -> None:
        self.check_keys(data)
        if "inertia" in data and any(t in data for t in ("body", "shape", "fluid")):
            raise self.error("inertia", "give either [inertia] or the geometry ([body], [shape], [fluid]), not both")
        if "inertia" not in data and "body" not in data:
            raise self.error("body", "missing: give the geometry ([body], [shape], [fluid]) or [inertia]")
        if "fluid" in data and "shape" not in data:
            raise self.error("shape", "missing: [fluid] needs a [shape] to compute the added inertia")

    def check_keys(self, data: dict) -> None:
        for name, value in data.items():
            if name not in _TABLES:
                raise self.error(name, f"unknown table or key (expected one of {', '.join(_TABLES)})")
            if not isinstance(value, dict):
                raise self.error(name, "must be a table, e.g. [" + name + "]")
            allowed = _TABLES[name]
            if allowed is not None:
                for key in value:
                    if key not in allowed:
                        raise self.error(f"{name}.{key}", f"unknown key (allowed: {', '.join(sorted(allowed))})")

    def lookup(self, table: dict, table_name: str, key: str, default=None):
        """``table[key]``, or ``default`` when absent; ``None`` as default means the key is required."""
        if key in table:
            return table[key]
        if default is None:
            raise self.error(f"{table_name}.{key}", "missing")
        return default

    def number(self, table: dict, table_name: str, key: str, default=None, *, positive=False,
               nonnegative=False) -> float:
        if key not in table:
            return self.lookup(table, table_name, key, default)
        return self.real(table[key], f"{table_name}.{key}", positive=positive, nonnegative=nonnegative)

    def real(self, value, name: str, *, positive=False, nonnegative=False) -> float:
        """A finite real number (not a boolean), or an error naming ``name``."""
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise self.error(name, f"must be a number, got {_type_name(value)}")
        value = float(value)
        if not math.isfinite(value):
            raise self.error(name, f"must be finite, got {value}")
        if abs(value) > MAX_MAGNITUDE:
            raise self.error(name, f"{TOO_LARGE}, got {value:g}")
        if positive and value <= 0.0:
            raise self.error(name, f"must be positive, got {value}")
        if nonnegative and value < 0.0:
            raise self.error(name, f"must be non-negative, got {value}")
        return value

    def pair(self, table: dict, table_name: str, key: str, default=None) -> tuple[float, float]:
        if key not in table:
            return self.lookup(table, table_name, key, default)
        first, second = self.vector(table[key], f"{table_name}.{key}", 2)
        return float(first), float(second)

    # -- tables ----------------------------------------------------------------------------------
    def sleigh(self, data: dict):
        try:
            if "inertia" in data:
                return PlanarSleigh(self.total_tensor(data["inertia"])), None
            geometry = self.geometry(data)
            return PlanarSleigh(geometry.total_inertia()), geometry
        except ScenarioError:
            raise
        except HydrosleighError as exc:
            table = "inertia" if "inertia" in data else "body"
            raise self.error(table, str(exc)) from exc

    def total_tensor(self, table: dict) -> PlanarInertia:
        if "matrix" in table:
            if len(table) > 1:
                raise self.error("inertia.matrix", "give either matrix or J, L1, L2, M, N, Z, not both")
            matrix = self.matrix(table, "inertia", "matrix", 3)
            try:
                return PlanarInertia.from_matrix(matrix)
            except HydrosleighError as exc:
                raise self.error("inertia.matrix", str(exc)) from exc
        return PlanarInertia(**{k: self.number(table, "inertia", k) for k in ("J", "L1", "L2", "M", "N", "Z")})

    def matrix(self, table: dict, table_name: str, key: str, size: int) -> np.ndarray:
        name = f"{table_name}.{key}"
        rows = self.lookup(table, table_name, key)
        if not isinstance(rows, list) or len(rows) != size or any(not isinstance(r, list) or len(r) != size
                                                                  for r in rows):
            raise self.error(name, f"must be a {size}x{size} array of arrays of numbers")
        return np.array([[self.real(v, f"{name}[{i}][{j}]") for j, v in enumerate(row)] for i, row in enumerate(rows)])

    def vector(self, value, name: str, size: int) -> np.ndarray:
        if not isinstance(value, list) or len(value) != size:
            raise self.error(name, f"must be an array of {size} numbers")
        return np.array([self.real(v, f"{name}[{i}]") for i, v in enumerate(value)])

    def geometry(self, data: dict):
        body = data["body"]
        mass = self.number(body, "body", "mass", positive=True)
        inertia = self.number(body, "body", "inertia", positive=True)
        com = self.pair(body, "body", "center_of_mass", default=(0.0, 0.0))
        density = self.number(data.get("fluid", {}), "fluid", "density", default=1.0, nonnegative=True)
        shape = data.get("shape")
        if shape is None:
            return RigidSleigh(mass, inertia, com, shape=None, density=0.0)
        kind = shape.get("kind")
        if kind is None:
            raise self.error("shape.kind", "missing (e.g. kind = \"ellipse\")")
        if not isinstance(kind, str):
            raise self.error("shape.kind", f"must be a string such as \"ellipse\", got {_type_name(kind)}")
        if kind == "ellipse":
            return self.ellipse(shape, mass, inertia, com, density)
        from ..shapes import PLANAR_SHAPES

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
            from ..shapes import shape_from_mapping
        except ImportError as exc:
            raise self.error("shape.kind", f"unsupported shape kind {shape['kind']!r}") from exc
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
        v2 = self.number(table, "initial", "v2", default=0.0)
        if v2 != 0.0:
            raise self.error("initial.v2", f"violates the blade constraint v2 = 0 (residual {v2:g})")
        return Initial(
            omega=self.number(table, "initial", "omega"),
            v1=self.number(table, "initial", "v1"),
            phi=self.number(table, "initial", "phi", default=0.0),
            x=self.number(table, "initial", "x", default=0.0),
            y=self.number(table, "initial", "y", default=0.0),
        )

    def times(self, table: dict | None, sleigh: PlanarSleigh, initial: Initial | None):
        if table is None:
            return default_times(sleigh, initial) if initial is not None else None
        start = self.number(table, "time", "start")
        stop = self.number(table, "time", "stop")
        samples = table.get("samples")
        if samples is None:
            raise self.error("time.samples", "missing")
        if isinstance(samples, bool) or not isinstance(samples, int):
            raise self.error("time.samples", f"must be an integer, got {_type_name(samples)}")
        if samples < 2 or samples > MAX_SAMPLES:
            raise self.error("time.samples", f"must be between 2 and {MAX_SAMPLES}, got {samples}")
        if not stop > start:
            raise self.error("time.stop", f"must be greater than time.start ({start}), got {stop}")
        return np.linspace(start, stop, samples)


    def system_scenario(self, data: dict) -> SystemScenario:
        allowed = {"system", "initial", "time", "integration", "body", "shape", "fluid"}
        for name in data:
            if name not in allowed:
                raise self.error(name, f"not allowed in a [system] scenario (allowed: {', '.join(sorted(allowed))})")
        self.check_keys(data)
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
            density = self.number(data.get("fluid", {}), "fluid", "density", default=1.0, nonnegative=True)
            total = total + density * self.spatial_added_inertia(data["shape"])
        return total

    def spatial_added_inertia(self, table: dict) -> np.ndarray:
        from ..inertia.added import added_inertia
        from ..shapes import SPATIAL_SHAPES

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
        options = {}
        if "method" in table:
            if not isinstance(table["method"], str):
                raise self.error("integration.method", "must be a string such as \"DOP853\"")
            options["method"] = table["method"]
        for key in ("rtol", "atol"):
            if key in table:
                options[key] = self.number(table, "integration", key, positive=True)
        if "project" in table:
            if not isinstance(table["project"], bool):
                raise self.error("integration.project", "must be true or false")
            options["project"] = table["project"]
        return options


@dataclass(frozen=True, eq=False)
class SystemScenario:
    """A generic EPS scenario: ``[system]`` (algebra, inertia matrix, constraint covectors),
    ``[initial]`` (``velocity``, optional ``position``), ``[time]`` and optional ``[integration]``."""

    source: str
    system: EPSSystem
    velocity: np.ndarray
    position: np.ndarray
    times: np.ndarray
    options: dict
    data: dict = field(repr=False)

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




def _type_name(value) -> str:
    return {str: "a string", list: "an array", dict: "a table", bool: "a boolean"}.get(
        type(value), type(value).__name__
    )
