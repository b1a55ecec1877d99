"""Helpers shared by the subcommands: loading scenarios of the kinds a command takes, JSON output."""

from __future__ import annotations

import json
import math

import numpy as np

from .._format import fmt  # noqa: F401 - the subcommands format numbers through _common
from ..errors import ScenarioError
from ..io import load_scenario
from ..io.schema import SCENARIO_KINDS, SLEIGH_KINDS  # noqa: F401 - the kinds commands take


def load(path, command: str, kinds, *, driven: bool = False, vortices: bool = False, realised: bool = False):
    """The scenario at ``path`` (the built-in example for ``None``), refused with exit 2 unless it is of one
    of the scenario ``kinds`` the command takes (and, unless ``driven``, has no ``[drive]`` table; unless
    ``vortices``, no ``[[vortex]]`` tables; unless ``realised``, no ``[blade]`` other than the ideal one,
    since the command's results would be the ideal blade's)."""
    scenario = load_scenario(path)
    scenario.require(command, kinds)
    if not vortices and getattr(scenario, "vortices", None) is not None:
        raise ScenarioError(f"{command} takes a sleigh without [[vortex]]; a scenario with point vortices runs with "
                            "simulate or animate", source=scenario.source, field="vortex")
    model = getattr(getattr(scenario, "blade", None), "model", "ideal")
    if not realised and model != "ideal":
        raise ScenarioError(f"{command} takes the ideal blade only (its results are the ideal sleigh's), not [blade] "
                            f"model = \"{model}\"; that scenario runs with simulate, compare or animate",
                            source=scenario.source, field="blade.model")
    if not driven and getattr(scenario, "drive", None) is not None:
        raise ScenarioError(f"{command} takes a sleigh without [drive] (it describes the free sleigh); a driven "
                            "scenario runs with simulate or cycle", source=scenario.source, field="drive")
    return scenario


def jsonable(value):
    """Convert NumPy scalars/arrays and tuples for ``json.dumps``; non-finite floats become ``None``."""
    if isinstance(value, dict):
        return {str(k): jsonable(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [jsonable(v) for v in value]
    if isinstance(value, np.ndarray):
        return jsonable(value.tolist())
    if isinstance(value, np.bool_ | bool):
        return bool(value)
    if isinstance(value, np.integer):
        return int(value)
    if isinstance(value, float | np.floating):
        value = float(value)
        return value if math.isfinite(value) else None
    return value


def dumps(data) -> str:
    return json.dumps(jsonable(data), indent=2, sort_keys=False) + "\n"
