"""``hydrosleigh asymptotics [SCENARIO] [--json]``: the limit circles and related data."""

from __future__ import annotations

from .._citation import REFERENCE
from ._common import SLEIGH_KINDS, dumps, fmt, load

__all__ = ["register", "run"]

_FORMULAS = {
    "radius": "|L1/Z| (eq. (18) of [1])",
    "center_distance": "Theorem 4.2, eq. (25) of [1]",
    "turning_angle": "sigma c1 pi (Z = 0, eq. (23) of [1])",
}


def register(subparsers) -> None:
    parser = subparsers.add_parser("asymptotics", help="asymptotic data of a scenario's sleigh",
                                   description="Limit circles, their centres and distance, stability.")
    parser.add_argument("scenario", nargs="?", help="scenario TOML file (default: the built-in example)")
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    parser.set_defaults(handler=run)


def run(args) -> int:
    scenario = load(args.scenario, "asymptotics", SLEIGH_KINDS)
    data = scenario.asymptotics().as_dict()
    if args.json:
        print(dumps(data), end="")
        return 0
    print(f"hydrosleigh asymptotics: {scenario.source}")
    cited = False
    for key, value in data.items():
        note = f"   [{_FORMULAS[key]}]" if key in _FORMULAS and value is not None else ""
        cited = cited or bool(note)
        print(f"  {key:22s} {fmt(value, 10)}{note}")
    if cited:
        print(f"  {REFERENCE}")
    return 0
