"""Files in and out: scenario and sweep TOML reading against one schema, result tables, meshes, atomic output.

:mod:`.schema` describes every table and key of the input files (type, default, meaning); the readers take
their keys from it and the file reference of the documentation is rendered from it.

Modules: :mod:`.schema`, :mod:`.toml_files`, :mod:`.values` (typed values), :mod:`.scenarios` (the
validated scenario kinds), :mod:`.scenario_reader`, :mod:`.sleigh_reader`, :mod:`.system_reader`,
:mod:`.shape_table`, :mod:`.sweep_file`, :mod:`.mesh_files` (STL, OBJ), :mod:`.tables` (CSV, Parquet),
:mod:`.atomic`.
"""

from .atomic import atomic_path, atomic_write_bytes, atomic_write_text
from .mesh_files import read_mesh
from .scenario_reader import load_scenario, scenario_from_mapping
from .scenarios import Initial, Scenario, SystemScenario, default_times
from .shape_table import shape_from_mapping
from .toml_files import parse_toml, read_toml_file

__all__ = [
    "Initial",
    "Scenario",
    "SystemScenario",
    "atomic_path",
    "atomic_write_bytes",
    "atomic_write_text",
    "default_times",
    "load_scenario",
    "parse_toml",
    "read_mesh",
    "read_toml_file",
    "scenario_from_mapping",
    "shape_from_mapping",
]
