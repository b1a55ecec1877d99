"""``hydrosleigh compare [SCENARIO] [--friction CHI] [--out DIR] [--no-plot]``: the ideal, friction and
vakonomic realisations of one scenario's blade on one figure, and their differences in time as CSV."""

from __future__ import annotations

import math

from ..errors import HydrosleighError, ScenarioError
from ..io.atomic import atomic_write_files, check_output_directory
from ..io.blade import Blade, comparison_columns, model_trajectory, realisation_conflict
from ..io.tables import _columns_csv
from ._common import SLEIGH_KINDS, dumps, fmt, load

__all__ = ["register", "run", "DEFAULT_FRICTION"]

DEFAULT_FRICTION = 100.0  # when neither --friction nor [blade] friction is given


def register(subparsers) -> None:
    parser = subparsers.add_parser(
        "compare", help="compare the ideal, friction and vakonomic blades of a scenario",
        description="Run the ideal, friction and vakonomic realisations of the blade from the same initial data "
                    "(t >= 0 of the scenario's grid); write differences.csv, summary.json and compare.png to DIR.",
    )
    parser.add_argument("scenario", nargs="?", help="scenario TOML file (default: the built-in example)")
    parser.add_argument("--friction", type=float, default=None, metavar="CHI",
                        help="friction coefficient chi (default: the scenario's [blade] friction, else 100)")
    parser.add_argument("--out", default="hydrosleigh-out", metavar="DIR", help="output directory")
    parser.add_argument("--no-plot", action="store_true", help="do not write compare.png")
    parser.set_defaults(handler=run)


def _friction(scenario, value) -> float:
    if value is not None:
        if not math.isfinite(value) or value < 0.0:
            raise HydrosleighError(f"--friction: must be a finite non-negative number, got {value}")
        return float(value)
    return DEFAULT_FRICTION if scenario.blade.friction is None else scenario.blade.friction


def run(args) -> int:
    out = check_output_directory(args.out, "--out")
    scenario = load(args.scenario, "compare", SLEIGH_KINDS, realised=True)
    conflict = realisation_conflict(scenario.sleigh, None)
    if conflict is not None:
        raise ScenarioError(f"compare takes a sleigh without circulation: {conflict[1]}", source=scenario.source,
                            field=conflict[0])
    initial = scenario.require_initial()
    chi = _friction(scenario, args.friction)
    times = scenario.times[scenario.times >= 0.0]
    if times.size < 2:
        raise ScenarioError("compare runs from t = 0 (the friction model is dissipative): the grid needs two or "
                            "more samples with t >= 0", source=scenario.source, field="time.stop")
    blades = {"ideal": Blade(), "friction": Blade("friction", chi), "vakonomic": Blade("vakonomic")}
    runs = {}
    for name, blade in blades.items():
        try:
            runs[name] = model_trajectory(blade, scenario.sleigh, initial, times)
        except ScenarioError:
            raise
        except HydrosleighError as exc:
            raise ScenarioError(str(exc), source=scenario.source) from exc
    header, table = comparison_columns(runs["ideal"], {k: v for k, v in runs.items() if k != "ideal"})
    summary = {"source": scenario.source, "friction": chi, "samples": int(times.size),
               "t_start": float(times[0]), "t_stop": float(times[-1]),
               **{f"{name}_max_distance": float(table[:, 1 + 5 * i].max())
                  for i, name in enumerate(("friction", "vakonomic"))},
               "friction_energy_lost": float(runs["friction"].energy[0] - runs["friction"].energy[-1])}
    files = {"differences.csv": _columns_csv(header, table).encode(), "summary.json": dumps(summary).encode()}
    if not args.no_plot:
        files["compare.png"] = _picture(runs, chi, scenario.source)
    atomic_write_files(out, files)  # all of them or none
    print(f"hydrosleigh compare: {scenario.source} (chi = {fmt(chi)}, {times.size} samples, "
          f"t in [{fmt(times[0])}, {fmt(times[-1])}])")
    print(f"  largest distance of P from the ideal path: friction {fmt(summary['friction_max_distance'])}, "
          f"vakonomic {fmt(summary['vakonomic_max_distance'])}")
    print(f"  energy lost to friction {fmt(summary['friction_energy_lost'])}")
    print(f"  wrote {', '.join(str(out / name) for name in files)}")
    return 0




def _picture(runs, chi: float, title: str) -> bytes:
    """The PNG of the three paths (matplotlib is imported only when a picture is asked for)."""
    from ..plots._files import figure_bytes
    from ..plots.realisations import comparison_figure

    labels = {"ideal": "ideal (constraint)", "friction": f"friction, chi = {fmt(chi)}",
              "vakonomic": "vakonomic (N -> inf)"}
    return figure_bytes(comparison_figure(runs, labels=labels, title=title), "png", dpi=100)
