"""Scenario files: the names of :mod:`hydrosleigh.io` that read them and the scenarios they describe.

The format (every table and key with its type, default and meaning) is :mod:`hydrosleigh.io.schema`.
"""

from .io.scenario_reader import load_scenario, scenario_from_mapping
from .io.scenarios import Initial, Scenario, SystemScenario, default_times
from .io.toml_files import parse_toml, read_toml_file

__all__ = ["Initial", "Scenario", "SystemScenario", "default_times", "load_scenario", "parse_toml",
           "read_toml_file", "scenario_from_mapping"]
