"""``hydrosleigh asymptotics [SCENARIO] [--json]``: the limit circles and related data."""

from __future__ import annotations

from ..errors import HydrosleighError
from ..io import SystemScenario, load_scenario
from ._common import dumps, fmt

__all__ = ["register", "run"]

_FORMULAS = {
    "radius": "|L1/Z| (eq. rad)",
    "center_distance": "Theorem 4.2 (eq. E:distance_sqd)",
    "turning_angle": "sigma c1 pi (Z = 0, eq. lim_phi1)",
}


def register(subparsers) -> None:
    parser = subparsers.add_parser("asymptotics", help="asymptotic data of a scenario's sleigh",
                                   description="Limit circles, their centres and distance, stability.")
    parser.add_argument("scenario", nargs="?", help="scenario TOML file (default: the built-in example)")
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    parser.set_defaults(handler=run)


def run(args) -> int:
    scenario = load_scenario(args.scenario)
    if isinstance(scenario, SystemScenario):
        raise HydrosleighError(f"{scenario.source}: asymptotics needs a planar sleigh scenario, not [system]")
    data = scenario.asymptotics().as_dict()
    if args.json:
        print(dumps(data), end="")
        return 0
    print(f"hydrosleigh asymptotics: {scenario.source}")
    for key, value in data.items():
        note = f"   [{_FORMULAS[key]}]" if key in _FORMULAS and value is not None else ""
        print(f"  {key:22s} {fmt(value, 10)}{note}")
    return 0
