"""TOML scenario files -> validated scenarios (:mod:`.scenarios`), every key checked against :mod:`.schema`.

A scenario gives the sleigh either by its total tensor (``[inertia]`` with ``J L1 L2 M N Z``) or by its
geometry (``[body]``, optionally ``[shape]`` and ``[fluid]``), and optionally the initial state
(``[initial]``: ``omega``, ``v1`` required, ``phi``, ``x``, ``y`` default 0) and the time grid
(``[time]``: ``start``, ``stop``, ``samples``); or it is a ``[system]`` scenario. Unknown tables and keys
are errors. Without ``[time]`` the grid of a sleigh spans the transition: ``T = A t + tau0`` from -12 to 12
(``sech 12 = 1e-5``), 1001 samples. Every error names the file and the field (``ScenarioError``).
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path

import numpy as np

from .blade import blade_times, check_realisable, read_blade
from .drive_reader import read_drive
from .scenarios import BUILTIN_SOURCE, Scenario, SystemScenario
from .system_reader import SystemReader
from .toml_files import parse_toml, read_toml_file
from .vortex_reader import check_placement, read_vortices

__all__ = ["load_scenario", "scenario_from_mapping"]


# -- reading -------------------------------------------------------------------------------------
def load_scenario(path: str | Path | None = None) -> Scenario | SystemScenario:
    """Read and validate a scenario file; ``None`` gives the built-in example."""
    if path is None:
        text = resources.files("hydrosleigh").joinpath("data/example.toml").read_text(encoding="utf-8")
        return scenario_from_mapping(parse_toml(text, BUILTIN_SOURCE), BUILTIN_SOURCE)
    return scenario_from_mapping(read_toml_file(path), str(path), base_dir=Path(path).parent)



def scenario_from_mapping(data: dict, source: str = "<scenario>", base_dir=None) -> Scenario | SystemScenario:
    """Build a :class:`Scenario` (or a :class:`SystemScenario` for ``[system]``) from a parsed TOML
    mapping, validating every key; ``base_dir`` resolves relative mesh paths."""
    reader = SystemReader(source, base_dir)
    if "system" in data:
        return reader.system_scenario(data)
    reader.check_tables(data)
    if "integration" in data:
        raise reader.error("integration", "only for a [system] scenario (the sleigh's numeric method uses defaults)")
    sleigh, geometry = reader.sleigh(data)
    initial = reader.initial(data.get("initial"))
    drive = read_drive(reader, data["drive"], sleigh.inertia) if "drive" in data else None
    vortices = None
    if "vortex" in data:
        if drive is not None:
            raise reader.error("vortex", "a driven sleigh among vortices is not modelled; remove [drive] or [[vortex]]")
        vortices = read_vortices(reader, data, geometry)
        check_placement(reader, *vortices, initial)
    times = reader.times(data.get("time"), sleigh, initial)
    blade = read_blade(reader, data.get("blade"))
    if vortices is not None and blade.model != "ideal":
        raise reader.error("blade.model", f"a {blade.model} blade among vortices is not modelled (the body among "
                           "vortices has the ideal blade)")
    check_realisable(reader, blade, sleigh, drive)
    times = blade_times(reader, blade, times, "time" in data)
    if drive is not None and initial is not None and "time" not in data:
        times = np.linspace(0.0, 10.0 * (drive.period or 2.0 * np.pi), 1001)  # ten periods of the input
    return Scenario(source=source, sleigh=sleigh, geometry=geometry, initial=initial, times=times, data=data,
                    drive=drive, blade=blade, vortices=vortices)

