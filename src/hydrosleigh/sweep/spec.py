"""Parameter sweeps: a grid or a random sample over scenario parameters, to a table of results.

The sweep file (TOML)
---------------------
A base scenario -- the tables of a scenario file (DESIGN.md) written inline, or ``base = "path.toml"``
(relative to the sweep file), or both (inline tables then override the base's keys) -- and a ``[sweep]``
table::

    base = "example.toml"          # optional

    [time]                         # inline tables override / complete the base
    start = -20.0
    stop = 60.0
    samples = 401

    [sweep]
    mode = "grid"                  # "grid" (every combination) or "random" (independent draws)
    samples = 1000                 # random only: the number of cases
    seed = 0                       # random only (default 0)
    chunk_size = 256               # cases per chunk, the unit of work and of resuming (default 256)
    settle_tolerance = 1e-3        # settled: | |P - centre| - radius | <= tolerance * radius (default 1e-3)

    [sweep.parameters]             # quoted dotted keys "table.key" or "table.key[i]" of the scenario
    "shape.blade_angle" = { min = 0.0, max = 1.5, num = 16 }     # grid: linspace; random: uniform
    "body.center_of_mass[0]" = { values = [0.0, 0.25, 0.5] }     # explicit values (grid and random)
    "fluid.density" = { min = 0.1, max = 10.0, num = 5, log = true }  # geometric / log-uniform
    "body.center_of_mass" = { values = [[0.5, 0.3], [0.2, 0.1]] }     # whole arrays as values

A grid runs the cases in the order of ``itertools.product`` over the parameters as written (the last
varies fastest); a random sample draws each parameter independently with ``numpy.random.default_rng(seed)``,
so a sweep file always defines the same cases in the same order.

The table
---------
One row per case, in case order: ``case``; the parameters (array values spread over ``name[i]``
columns); the asymptotic data of :func:`hydrosleigh.batch.asymptotics` (with ``regime`` by name and the
rotations as +1 counterclockwise / -1 clockwise / 0 straight); with initial data the trajectory measures
``max_distance`` (largest distance of the contact point P from its position at ``t = 0`` over the time
grid) and ``settle_time`` (the first grid time from which P stays within ``settle_tolerance * radius``
of the future limit circle, or ``settle_tolerance * max_distance`` when the radius is 0 -- eq. rad and
Theorem 4.2; the first grid time for data already on the line of equilibria; NaN for ``Z = 0`` or when
the grid ends before P settles); and ``error``, empty unless that
case's scenario was invalid (its other results are then NaN). CSV, or Parquet for an ``.parquet`` output
(needs pyarrow).

Chunks and resuming
-------------------
Each finished chunk is written atomically (temporary file, then ``os.replace``) to ``OUT.parts/``, next to
a manifest with a fingerprint of the sweep. Rerunning an interrupted sweep computes only the missing
chunks; the output is assembled from the chunk files in case order, so no row is lost or duplicated.
A parts directory of a different sweep is an error, never mixed in. After assembly the parts are removed.

Execution
---------
Local processes by default (``concurrent.futures.ProcessPoolExecutor``, ``workers`` of them; one worker
runs in-process), or an existing Dask cluster (``scheduler="tcp://host:8786"``, the optional extra
``[distributed]``). A tqdm progress bar is shown when tqdm is installed.
"""

from __future__ import annotations

import copy
import csv
import dataclasses
import functools
import hashlib
import io
import itertools
import json
import math
import multiprocessing
import os
import re
import shutil
import time
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .. import batch
from ..errors import HydrosleighError, OptionalDependencyError, ScenarioError
from ..io.atomic import atomic_write_bytes, atomic_write_text
from ..io.scenario_reader import Scenario, read_toml_file, scenario_from_mapping

DEFAULT_CHUNK_SIZE = 256
DEFAULT_SETTLE_TOLERANCE = 1e-3
MAX_CASES = 100_000_000
IN_FLIGHT_PER_WORKER = 2  # chunks queued per worker: bounded memory for any sweep size
_SWEEP_KEYS = {"mode", "samples", "seed", "chunk_size", "settle_tolerance", "parameters"}
_SPEC_KEYS = {"values", "min", "max", "num", "log"}
_PARAMETER = re.compile(r"^([A-Za-z_][A-Za-z0-9_]*)\.([A-Za-z_][A-Za-z0-9_]*)(?:\[(\d+)\])?$")
MEASURES = ("max_distance", "settle_time")


# -- the sweep file ------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Parameter:
    """One swept scenario key: ``table.key`` or ``table.key[index]`` and its values (grid) or law (random)."""

    name: str
    table: str
    key: str
    index: int | None
    values: tuple | None = None
    low: float | None = None
    high: float | None = None
    num: int | None = None
    log: bool = False

    def grid(self) -> list:
        if self.values is not None:
            return list(self.values)
        if self.log:
            return np.geomspace(self.low, self.high, self.num).tolist()
        return np.linspace(self.low, self.high, self.num).tolist()

    def draw(self, rng: np.random.Generator, size: int) -> np.ndarray:
        """``size`` draws: indices into ``values``, or uniform (log-uniform) numbers in ``[min, max]``."""
        if self.values is not None:
            return rng.integers(0, len(self.values), size)
        if self.log:
            return np.exp(rng.uniform(math.log(self.low), math.log(self.high), size))
        return rng.uniform(self.low, self.high, size)

    def pick(self, draws: np.ndarray, i: int):
        return self.values[int(draws[i])] if self.values is not None else float(draws[i])


@dataclass(frozen=True)
class Sweep:
    """A validated sweep file; :meth:`cases` lists every case's parameter values in order."""

    source: str
    base: dict
    parameters: tuple
    mode: str
    samples: int | None
    seed: int
    chunk_size: int
    settle_tolerance: float
    with_initial: bool = True
    fingerprint: str = field(default="", compare=False)

    @property
    def size(self) -> int:
        if self.mode == "random":
            return self.samples
        return math.prod(len(grid) for grid in self._grids)

    @property
    def chunk_count(self) -> int:
        return -(-self.size // self.chunk_size)

    @functools.cached_property
    def _grids(self) -> list[list]:
        return [p.grid() for p in self.parameters]

    @functools.cached_property
    def _draws(self) -> list[np.ndarray]:
        rng = np.random.default_rng(self.seed)
        return [p.draw(rng, self.samples) for p in self.parameters]

    def case(self, i: int) -> tuple:
        """The parameter values of case ``i`` (grid: mixed radix, the last parameter fastest)."""
        if self.mode == "random":
            return tuple(p.pick(d, i) for p, d in zip(self.parameters, self._draws, strict=True))
        values = []
        for grid in reversed(self._grids):
            i, digit = divmod(i, len(grid))
            values.append(grid[digit])
        return tuple(reversed(values))

    def chunk(self, k: int) -> tuple[int, list[tuple]]:
        """``(first case index, cases)`` of chunk ``k``, computed on demand."""
        start = k * self.chunk_size
        return start, [self.case(i) for i in range(start, min(start + self.chunk_size, self.size))]

    def cases(self) -> list[tuple]:
        """Every case, in order (for inspection; a run computes chunks on demand)."""
        return [self.case(i) for i in range(self.size)]


def load_sweep(path) -> Sweep:
    """Read and validate a sweep file; every error names the file and the field (``ScenarioError``)."""
    data = read_toml_file(path, "a sweep TOML file")
    return sweep_from_mapping(data, str(path), base_dir=Path(path).parent)


def sweep_from_mapping(data: dict, source: str = "<sweep>", base_dir: Path | None = None) -> Sweep:
    """Build a :class:`Sweep` from a parsed sweep file."""
    err = lambda field_name, message: ScenarioError(message, source=source, field=field_name)  # noqa: E731
    data = dict(data)
    if "sweep" not in data:
        raise err("sweep", "missing table [sweep] (mode and parameters)")
    table = data.pop("sweep")
    if not isinstance(table, dict):
        raise err("sweep", "must be a table, e.g. [sweep]")
    for key in table:
        if key not in _SWEEP_KEYS:
            raise err(f"sweep.{key}", f"unknown key (allowed: {', '.join(sorted(_SWEEP_KEYS))})")
    base = _base_mapping(data, source, base_dir, err)
    mode = table.get("mode", "grid")
    if mode not in ("grid", "random"):
        raise err("sweep.mode", f"must be \"grid\" or \"random\", got {mode!r}")
    samples = table.get("samples")
    if mode == "random":
        samples = _integer(samples, "sweep.samples", err, low=1, high=MAX_CASES, required=True)
    elif samples is not None:
        raise err("sweep.samples", "only for mode = \"random\" (a grid's size is the product of its parameters)")
    seed = _integer(table.get("seed", 0), "sweep.seed", err, low=0, high=2**63 - 1)
    if mode == "grid" and "seed" in table:
        raise err("sweep.seed", "only for mode = \"random\"")
    chunk_size = _integer(table.get("chunk_size", DEFAULT_CHUNK_SIZE), "sweep.chunk_size", err, low=1, high=10**7)
    tolerance = table.get("settle_tolerance", DEFAULT_SETTLE_TOLERANCE)
    if isinstance(tolerance, bool) or not isinstance(tolerance, int | float) or not 0.0 < tolerance < 1.0:
        raise err("sweep.settle_tolerance", f"must be a number in (0, 1), got {tolerance!r}")
    parameters = _parameters(table.get("parameters"), mode, err)
    sweep = Sweep(source=source, base=base, parameters=parameters, mode=mode, samples=samples, seed=seed,
                  chunk_size=chunk_size, settle_tolerance=float(tolerance))
    if sweep.size > MAX_CASES:
        raise err("sweep.parameters", f"the grid has {sweep.size} cases, more than {MAX_CASES}")
    first = _check_first_case(sweep)
    sweep = dataclasses.replace(sweep, with_initial=first.initial is not None)
    return _with_fingerprint(sweep)


def _base_mapping(data: dict, source: str, base_dir: Path | None, err) -> dict:
    base = {}
    if "base" in data:
        reference = data.pop("base")
        if not isinstance(reference, str):
            raise err("base", "must be the path of a scenario file (a string)")
        path = Path(reference) if base_dir is None else base_dir / reference
        if not path.is_file():
            raise err("base", f"no such scenario file: {path}")
        base = read_toml_file(path, "a scenario file")
    for name, value in data.items():  # inline tables override the base's keys
        if isinstance(value, dict) and isinstance(base.get(name), dict):
            base[name] = {**base[name], **value}
        else:
            base[name] = value
    if not base:
        raise err("base", "missing: give the scenario inline ([body], [shape], ... or [inertia]) or base = \"file\"")
    return base


def _integer(value, name: str, err, *, low: int, high: int, required: bool = False) -> int | None:
    if value is None:
        if required:
            raise err(name, "missing")
        return None
    if isinstance(value, bool) or not isinstance(value, int):
        raise err(name, f"must be an integer, got {value!r}")
    if not low <= value <= high:
        raise err(name, f"must be between {low} and {high}, got {value}")
    return value


def _parameters(table, mode: str, err) -> tuple:
    if not isinstance(table, dict) or not table:
        raise err("sweep.parameters", "missing or empty: a table of \"table.key\" = { values = [...] } "
                  "or { min = ..., max = ..., num = ... }")
    return tuple(_parameter(name, spec, mode, err) for name, spec in table.items())


def _parameter(name: str, spec, mode: str, err) -> Parameter:
    where = f"sweep.parameters.{name}"
    match = _PARAMETER.match(name)
    if match is None:
        raise err(where, "must be a scenario key \"table.key\" or \"table.key[i]\", e.g. \"shape.blade_angle\"")
    table, key, index = match.group(1), match.group(2), match.group(3)
    if not isinstance(spec, dict):
        raise err(where, "must be an inline table: { values = [...] } or { min = ..., max = ..., num = ... }")
    for spec_key in spec:
        if spec_key not in _SPEC_KEYS:
            raise err(f"{where}.{spec_key}", f"unknown key (allowed: {', '.join(sorted(_SPEC_KEYS))})")
    common = dict(name=name, table=table, key=key, index=int(index) if index is not None else None)
    if "values" in spec:
        extra = sorted(set(spec) - {"values"})
        if extra:
            raise err(f"{where}.{extra[0]}", "give either values or min/max, not both")
        values = spec["values"]
        if not isinstance(values, list) or not values:
            raise err(f"{where}.values", "must be a non-empty array")
        return Parameter(**common, values=tuple(_freeze(v) for v in values))
    low, high = (_bound(spec, k, where, err) for k in ("min", "max"))
    if not high >= low:
        raise err(f"{where}.max", f"must be at least min ({low}), got {high}")
    log = spec.get("log", False)
    if not isinstance(log, bool):
        raise err(f"{where}.log", "must be true or false")
    if log and low <= 0.0:
        raise err(f"{where}.min", f"must be positive for log = true, got {low}")
    num = spec.get("num")
    if mode == "grid":
        num = _integer(num, f"{where}.num", err, low=1, high=MAX_CASES, required=True)
    elif num is not None:
        raise err(f"{where}.num", "only for mode = \"grid\" (a random sweep draws sweep.samples values)")
    return Parameter(**common, low=low, high=high, num=num, log=log)


def _bound(spec: dict, key: str, where: str, err) -> float:
    if key not in spec:
        raise err(f"{where}.{key}", "missing (give values = [...], or min, max and, for a grid, num)")
    value = spec[key]
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise err(f"{where}.{key}", f"must be a finite number, got {value!r}")
    return float(value)


def _freeze(value):
    return tuple(_freeze(v) for v in value) if isinstance(value, list) else value


def _with_fingerprint(sweep: Sweep) -> Sweep:
    description = json.dumps(
        {"base": sweep.base, "parameters": [p.__dict__ for p in sweep.parameters], "mode": sweep.mode,
         "samples": sweep.samples, "seed": sweep.seed, "chunk_size": sweep.chunk_size,
         "settle_tolerance": sweep.settle_tolerance},
        sort_keys=True, default=str,
    )
    return dataclasses.replace(sweep, fingerprint=hashlib.sha256(description.encode()).hexdigest())


def _check_first_case(sweep: Sweep) -> Scenario:
    """Build case 0: unknown tables or keys and wrongly shaped values fail here, naming the field."""
    try:
        mapping = case_mapping(sweep.base, sweep.parameters, sweep.case(0))
        scenario = scenario_from_mapping(mapping, sweep.source)
    except ScenarioError as exc:
        if exc.source is None:
            raise ScenarioError(str(exc), source=sweep.source) from exc
        raise
    except HydrosleighError as exc:
        raise ScenarioError(str(exc), source=sweep.source, field="sweep.parameters") from exc
    if not isinstance(scenario, Scenario):
        raise ScenarioError("a sweep needs a planar sleigh scenario, not [system]", source=sweep.source,
                            field="system")
    return scenario


def case_mapping(base: dict, parameters, values) -> dict:
    """The scenario mapping of one case: ``base`` with the parameters set to ``values``."""
    mapping = copy.deepcopy(base)
    for p, value in zip(parameters, values, strict=True):
        value = _thaw(value)
        table = mapping.setdefault(p.table, {})
        if not isinstance(table, dict):
            raise ScenarioError("must be a table", field=p.table)
        if p.index is None:
            table[p.key] = value
            continue
        current = table.get(p.key)
        if not isinstance(current, list) or p.index >= len(current):
            raise ScenarioError(f"the base scenario needs an array {p.table}.{p.key} with an element {p.index} "
                                f"to sweep {p.name}", field=f"sweep.parameters.{p.name}")
        table[p.key] = list(current)
        table[p.key][p.index] = value
    return mapping


def _thaw(value):
    return [_thaw(v) for v in value] if isinstance(value, tuple) else value


# -- evaluating one chunk (runs in a worker) -------------------------------------------------------------
def evaluate_chunk(task: dict) -> list[dict]:
    """The result rows of one chunk: ``task`` holds ``base, parameters, start, cases, source,
    settle_tolerance`` (plain data, so it travels to any worker)."""
    rows, scenarios = [], []
    for offset, values in enumerate(task["cases"]):
        row = {"case": task["start"] + offset, **_parameter_columns(task["parameters"], values)}
        try:
            scenario = scenario_from_mapping(case_mapping(task["base"], task["parameters"], values),
                                             f"{task['source']} case {row['case']}")
            if not isinstance(scenario, Scenario):
                raise HydrosleighError("a sweep needs a planar sleigh scenario, not [system]")
            row["error"] = ""
        except HydrosleighError as exc:
            scenario, row["error"] = None, " ".join(str(exc).split())
        rows.append(row)
        scenarios.append(scenario)
    _fill_results(rows, scenarios, task["settle_tolerance"], task["with_initial"])
    return rows


def _parameter_columns(parameters, values) -> dict:
    out = {}
    for p, value in zip(parameters, values, strict=True):
        if isinstance(value, tuple):
            out.update({f"{p.name}[{i}]": v for i, v in enumerate(value)})
        else:
            out[p.name] = value
    return out


def _fill_results(rows: list[dict], scenarios: list, tolerance: float, with_initial: bool) -> None:
    names = batch.ASYMPTOTIC_FIELDS + (batch.INITIAL_FIELDS + MEASURES if with_initial else ())
    good = [i for i, s in enumerate(scenarios) if s is not None and (s.initial is not None or not with_initial)]
    valid = np.zeros(len(rows), dtype=bool)
    valid[good] = True
    for i, row in enumerate(rows):
        if not valid[i] and not row["error"]:
            row["error"] = "no [initial] table in this case while case 0 has one"
    results = {name: np.full(len(rows), np.nan) for name in names}
    if good:
        inertias = np.array([scenarios[i].inertia.matrix for i in good])
        initial = [scenarios[i].initial for i in good]
        kwargs = {}
        if with_initial:
            kwargs = {key: np.array([getattr(s, attr) for s in initial])
                      for key, attr in (("omega0", "omega"), ("v10", "v1"), ("phi0", "phi"), ("x0", "x"), ("y0", "y"))}
        data = batch.asymptotics(inertias, **kwargs)
        for name, values in data.items():
            results[name][good] = values
        if with_initial:
            _measures(results, good, [scenarios[i].times for i in good], inertias, kwargs, data, tolerance)
    for name in names:
        for row, value in zip(rows, _column(name, results[name], valid), strict=True):
            row[name] = value
    for row in rows:
        row["error"] = row.pop("error")  # last column


def _column(name: str, values: np.ndarray, valid: np.ndarray) -> list:
    """Table cells of one result column: names for ``regime``, bools, ints for codes; NaN where invalid."""
    if name == "regime":
        cells = [batch.REGIMES[int(v)] if ok else math.nan for v, ok in zip(values, valid, strict=True)]
    elif name == "has_invariant_measure":
        cells = [bool(v) if ok else math.nan for v, ok in zip(values, valid, strict=True)]
    elif name in ("limit_rotation", "past_rotation", "sigma"):
        cells = [int(v) if ok else math.nan for v, ok in zip(values, valid, strict=True)]
    else:
        cells = np.where(valid, values, np.nan).tolist()
    return cells


def _measures(results, good, grids, inertias, initial, data, tolerance) -> None:
    """``max_distance`` and ``settle_time`` per case; cases sharing a time grid run as one batch."""
    groups: dict[bytes, list[int]] = {}
    for k, grid in enumerate(grids):
        groups.setdefault(np.asarray(grid).tobytes(), []).append(k)
    for members in groups.values():
        k = np.array(members)
        t = np.asarray(grids[members[0]])
        run = batch.trajectories(inertias[k], t=t, **{key: value[k] for key, value in initial.items()})
        dx, dy = run.x - initial["x0"][k, None], run.y - initial["y0"][k, None]
        largest = np.max(np.hypot(dx, dy), axis=1)
        results["max_distance"][np.array(good)[k]] = largest
        results["settle_time"][np.array(good)[k]] = _settle_times(run, data, k, t, tolerance, largest)


def _settle_times(run, data, k, t, tolerance, largest) -> np.ndarray:
    cx, cy, r = data["limit_center_x"][k], data["limit_center_y"][k], data["radius"][k]
    deviation = np.abs(np.hypot(run.x - cx[:, None], run.y - cy[:, None]) - r[:, None])
    scale = np.where(r > 0.0, r, largest)  # L1 = 0: the limit circle is a point; the motion's size
    unsettled = ~(deviation <= tolerance * scale[:, None])  # NaN centres: never settled
    last = t.size - 1 - np.argmax(unsettled[:, ::-1], axis=1)
    settled = np.where(unsettled.any(axis=1), t[np.minimum(last + 1, t.size - 1)], t[0])
    settled = np.where(unsettled[:, -1], np.nan, settled)
    on_line = (run.regime == batch.EQUILIBRIUM) & (data["Z"][k] != 0.0)
    return np.where(on_line, t[0], settled)


# -- writing ----------------------------------------------------------------------------------------
def _format(value) -> str:
    if isinstance(value, float):
        return repr(value)
    return str(value)


def _rows_to_csv(rows: list[dict], header: bool) -> str:
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    if header:
        writer.writerow(rows[0].keys())
    for row in rows:
        writer.writerow(_format(v) for v in row.values())
    return buffer.getvalue()


def _atomic_write(path: Path, data: str | bytes) -> None:
    (atomic_write_bytes if isinstance(data, bytes) else atomic_write_text)(path, data)


class _Parts:
    """The chunk files of one sweep in ``OUT.parts/`` and their manifest."""

    def __init__(self, out: Path, sweep: Sweep, chunks: int):
        self.directory = out.with_name(out.name + ".parts")
        self.manifest = self.directory / "manifest.json"
        self.chunks = chunks
        expected = {"fingerprint": sweep.fingerprint, "chunks": chunks, "cases": sweep.size, "source": sweep.source}
        if self.manifest.exists():
            found = json.loads(self.manifest.read_text(encoding="utf-8"))
            if found.get("fingerprint") != sweep.fingerprint:
                raise HydrosleighError(f"{self.directory}: holds the chunks of a different sweep; remove it or "
                                       "choose another --out")
        else:
            self.directory.mkdir(parents=True, exist_ok=True)
            _atomic_write(self.manifest, json.dumps(expected, indent=1))

    def path(self, index: int) -> Path:
        return self.directory / f"chunk-{index:07d}.csv"

    def done(self) -> set[int]:
        return {i for i in range(self.chunks) if self.path(i).exists()}

    def write(self, index: int, rows: list[dict]) -> None:
        _atomic_write(self.path(index), _rows_to_csv(rows, header=True))

    def assemble(self, out: Path) -> None:
        if out.suffix.lower() == ".parquet":
            _atomic_write(out, self._parquet())
        else:
            pieces = []
            for i in range(self.chunks):
                text = self.path(i).read_text(encoding="utf-8")
                pieces.append(text if i == 0 else text.split("\n", 1)[1])
            _atomic_write(out, "".join(pieces))
        shutil.rmtree(self.directory)

    def _parquet(self) -> bytes:
        pa, pq = _pyarrow()
        rows = []
        for i in range(self.chunks):
            rows.extend(read_table(self.path(i)))
        table = pa.table({name: _typed_column([row[name] for row in rows], name) for name in rows[0]})
        sink = pa.BufferOutputStream()
        pq.write_table(table, sink)
        return sink.getvalue().to_pybytes()


def _typed_column(cells: list[str], name: str) -> list:
    """A column of the CSV table with its type: ints, bools, names, or floats (NaN kept as NaN)."""
    if name == "case":
        return [int(c) for c in cells]
    if name == "error":
        return cells
    if name == "regime":
        return [None if c == "nan" else c for c in cells]
    if name == "has_invariant_measure":
        return [{"True": True, "False": False}.get(c) for c in cells]
    try:
        return [float(c) for c in cells]
    except ValueError:
        return cells


def _pyarrow():
    try:
        import pyarrow as pa
        import pyarrow.parquet as pq
    except ImportError as exc:
        raise OptionalDependencyError("writing Parquet needs pyarrow: pip install pyarrow "
                                      "(or write CSV: --out results.csv)") from exc
    return pa, pq


# -- running ----------------------------------------------------------------------------------------
@dataclass(frozen=True)
class SweepSummary:
    out: Path
    cases: int
    chunks: int
    resumed_chunks: int
    seconds: float


def run_sweep(sweep: Sweep, out, *, workers: int | None = None, scheduler: str | None = None,
              progress: bool = True, on_chunk=None) -> SweepSummary:
    """Run ``sweep`` and write its table to ``out`` (``.csv`` or ``.parquet``), resuming a run cut short.

    Parameters
    ----------
    workers : int, optional
        Local worker processes (default: the machine's cores); 1 runs in this process.
    scheduler : str, optional
        Address of a running Dask scheduler; the chunks then run on that cluster.
    progress : bool
        Show a tqdm bar (when tqdm is installed).
    on_chunk : callable, optional
        Called with the chunk index after each chunk is safely written (a hook for tests and tools).
    """
    started = time.perf_counter()
    out = Path(out)
    if out.suffix.lower() not in (".csv", ".parquet"):
        raise HydrosleighError(f"--out {out}: the table's file must end in .csv or .parquet")
    if out.suffix.lower() == ".parquet":
        _pyarrow()
    if workers is not None and (isinstance(workers, bool) or not isinstance(workers, int) or workers < 1):
        raise HydrosleighError(f"--workers must be a positive integer, got {workers!r}")
    parts = _Parts(out, sweep, sweep.chunk_count)
    done = parts.done()
    pending = [k for k in range(sweep.chunk_count) if k not in done]
    resumed_cases = sum(len(range(k * sweep.chunk_size, min((k + 1) * sweep.chunk_size, sweep.size))) for k in done)
    bar = _progress_bar(progress, sweep.size, resumed_cases)
    try:
        for index, rows in _execute(sweep, pending, workers, scheduler):
            parts.write(index, rows)
            bar.update(len(rows))
            if on_chunk is not None:
                on_chunk(index)
    finally:
        bar.close()
    parts.assemble(out)
    return SweepSummary(out=out, cases=sweep.size, chunks=sweep.chunk_count, resumed_chunks=len(done),
                        seconds=time.perf_counter() - started)


def _task(sweep: Sweep, k: int) -> dict:
    start, cases = sweep.chunk(k)
    return {"base": sweep.base, "parameters": sweep.parameters, "start": start, "cases": cases,
            "source": sweep.source, "settle_tolerance": sweep.settle_tolerance, "with_initial": sweep.with_initial}


def _execute(sweep: Sweep, pending: list[int], workers: int | None, scheduler: str | None):
    """Yield ``(chunk index, rows)`` as chunks finish; at most a few chunks per worker are in flight."""
    if not pending:
        return
    if scheduler is not None:
        yield from _execute_dask(sweep, pending, scheduler)
        return
    workers = min(workers or os.cpu_count() or 1, len(pending))
    if workers == 1:
        for k in pending:
            yield k, evaluate_chunk(_task(sweep, k))
        return
    queue = iter(pending)
    with ProcessPoolExecutor(max_workers=workers, mp_context=_context()) as pool:
        running = {}
        try:
            for k in itertools.islice(queue, IN_FLIGHT_PER_WORKER * workers):
                running[pool.submit(evaluate_chunk, _task(sweep, k))] = k
            while running:
                finished, _ = wait(running, return_when=FIRST_COMPLETED)
                for future in finished:
                    k = running.pop(future)
                    for nxt in itertools.islice(queue, 1):
                        running[pool.submit(evaluate_chunk, _task(sweep, nxt))] = nxt
                    yield k, future.result()
        finally:
            for future in running:
                future.cancel()


def _context():
    """``forkserver`` where it exists: no fork of a process that runs threads (progress bar, Dask)."""
    methods = multiprocessing.get_all_start_methods()
    return multiprocessing.get_context("forkserver" if "forkserver" in methods else methods[0])


def _execute_dask(sweep: Sweep, pending: list[int], scheduler: str):
    try:
        from dask.distributed import Client
        from dask.distributed import as_completed as dask_completed
    except ImportError as exc:
        raise OptionalDependencyError("--scheduler needs Dask: pip install \"hydrosleigh[distributed]\" "
                                      "(dask[distributed])") from exc
    try:
        client = Client(scheduler, timeout=15)
    except (OSError, TimeoutError) as exc:
        raise HydrosleighError(f"--scheduler {scheduler}: cannot connect to a Dask scheduler ({exc})") from exc
    try:
        threads = max(sum(client.nthreads().values()), 1)
        queue = iter(pending)
        index = {}

        def submit(k):
            future = client.submit(evaluate_chunk, _task(sweep, k), pure=False)
            index[future.key] = k
            return future

        stream = dask_completed([submit(k) for k in itertools.islice(queue, IN_FLIGHT_PER_WORKER * threads)])
        for future in stream:
            for k in itertools.islice(queue, 1):
                stream.add(submit(k))
            yield index.pop(future.key), future.result()
    finally:
        client.close()


class _NoBar:
    def update(self, _n):
        pass

    def close(self):
        pass


def _progress_bar(enabled: bool, total: int, initial: int):
    if not enabled:
        return _NoBar()
    try:
        from tqdm import tqdm
    except ImportError:
        return _NoBar()
    return tqdm(total=total, initial=initial, unit="case", desc="sweep", smoothing=0.1)


def read_table(path) -> list[dict]:
    """Read a CSV result table back as a list of rows of strings (for tests and quick looks)."""
    with open(path, encoding="utf-8", newline="") as f:
        return list(csv.DictReader(f))


__all__ = ["Parameter", "Sweep", "SweepSummary", "case_mapping", "evaluate_chunk", "load_sweep", "read_table",
           "run_sweep", "sweep_from_mapping"]
