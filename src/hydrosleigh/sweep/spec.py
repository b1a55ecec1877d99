"""A sweep's cases: grid (mixed radix, the last parameter fastest) or random draws, in chunks."""

from __future__ import annotations

import copy
import dataclasses
import functools
import hashlib
import json
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..errors import HydrosleighError, ScenarioError
from ..io import Scenario, scenario_from_mapping
from ..io.schema import SLEIGH_KINDS
from ..io.sweep_file import MAX_CASES, SweepFile, read_sweep_file, read_sweep_mapping

__all__ = ["Sweep", "load_sweep", "sweep_from_mapping", "case_mapping"]


@dataclass(frozen=True)
class Sweep(SweepFile):
    """A validated sweep file; :meth:`cases` lists every case's parameter values in order."""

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


    def task(self, k: int) -> dict:
        """Chunk ``k`` as plain data that travels to any worker (:func:`hydrosleigh.sweep.measures.evaluate_chunk`)."""
        start, cases = self.chunk(k)
        return {"base": self.base, "parameters": self.parameters, "start": start, "cases": cases,
                "source": self.source, "settle_tolerance": self.settle_tolerance, "with_initial": self.with_initial}


def load_sweep(path) -> Sweep:
    """Read and validate a sweep file; every error names the file and the field (``ScenarioError``)."""
    return _sweep(read_sweep_file(path))


def sweep_from_mapping(data: dict, source: str = "<sweep>", base_dir: Path | None = None) -> Sweep:
    """Build a :class:`Sweep` from a parsed sweep file."""
    return _sweep(read_sweep_mapping(data, source, base_dir))


def _sweep(spec: SweepFile) -> Sweep:
    sweep = Sweep(**{f.name: getattr(spec, f.name) for f in dataclasses.fields(SweepFile)})
    if sweep.size > MAX_CASES:
        raise ScenarioError(f"the grid has {sweep.size} cases, more than {MAX_CASES}", source=sweep.source,
                            field="sweep.parameters")
    first = _check_first_case(sweep)
    sweep = dataclasses.replace(sweep, with_initial=first.initial is not None)
    return _with_fingerprint(sweep)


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
    scenario.require("sweep", SLEIGH_KINDS)
    if scenario.vortices is not None:
        raise ScenarioError("sweep takes a sleigh without [[vortex]] (its measures are the free sleigh's); a scenario "
                            "with point vortices runs with simulate or animate", source=sweep.source, field="vortex")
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

