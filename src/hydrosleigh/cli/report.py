"""``hydrosleigh report [SCENARIO] -o report.html``: a self-contained HTML report."""

from __future__ import annotations

from pathlib import Path

from ..errors import HydrosleighError
from ._common import SLEIGH_KINDS, load

__all__ = ["register", "run"]


def register(subparsers) -> None:
    parser = subparsers.add_parser(
        "report", help="write a self-contained HTML report of a scenario",
        description="Write one offline HTML file: figures, the inertia tensor, the asymptotic data with the "
                    "formulas used, and the explicit solution checked against numerical integration.",
    )
    parser.add_argument("scenario", nargs="?", help="scenario TOML file (default: the built-in example)")
    parser.add_argument("-o", "--output", default="report.html", metavar="FILE",
                        help="output HTML file (default: report.html)")
    parser.set_defaults(handler=run)


def run(args) -> int:
    from ..report import write_report

    scenario = load(args.scenario, "report", SLEIGH_KINDS)
    output = Path(args.output)
    if output.is_dir():
        raise HydrosleighError(f"-o {output}: is a directory, expected a file")
    write_report(output, scenario.sleigh, scenario.initial, scenario.times, scenario.geometry,
                 source=scenario.source)
    print(f"hydrosleigh report: {scenario.source}: wrote {output} ({output.stat().st_size} bytes)")
    return 0
