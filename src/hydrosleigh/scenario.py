"""Scenario files (moved to :mod:`hydrosleigh.io.scenario_reader`)."""

from .io.scenario_reader import *  # noqa: F403
from .io.scenario_reader import Initial, Scenario, SystemScenario, load_scenario, read_toml_file  # noqa: F401
