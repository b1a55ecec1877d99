"""``hydrosleigh sweep SWEEP.toml [--out FILE] [--scheduler ADDRESS] [--workers N]``: parameter sweeps.

The sweep file's format is documented in :mod:`hydrosleigh.sweep`.
"""

from __future__ import annotations

import sys
from pathlib import Path

from ..sweep import load_sweep, run_sweep

__all__ = ["register", "run"]


def register(subparsers) -> None:
    parser = subparsers.add_parser(
        "sweep", help="a grid or random sample over scenario parameters, to a CSV/Parquet table",
        description="Run a parameter sweep (grid or random) in chunks that an interrupted run resumes.",
    )
    parser.add_argument("sweep", help="sweep TOML file: a base scenario and a [sweep] table")
    parser.add_argument("--out", help="result table, .csv or .parquet (default: SWEEP with suffix .csv)")
    parser.add_argument("--scheduler", metavar="ADDRESS", help="run on the Dask cluster at ADDRESS "
                        "(e.g. tcp://host:8786; needs the [distributed] extra)")
    parser.add_argument("--workers", type=_positive, metavar="N",
                        help="local worker processes (default: all cores; ignored with --scheduler)")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    parser.set_defaults(handler=run)


def _positive(text: str) -> int:
    import argparse

    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be a positive integer, got {text!r}") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be a positive integer, got {value}")
    return value


def run(args) -> int:
    sweep = load_sweep(args.sweep)
    out = Path(args.out) if args.out else Path(args.sweep).with_suffix(".csv")
    summary = run_sweep(sweep, out, workers=args.workers, scheduler=args.scheduler,
                        progress=not args.no_progress and sys.stderr.isatty())
    resumed = f", {summary.resumed_chunks} resumed" if summary.resumed_chunks else ""
    print(f"hydrosleigh sweep: {summary.cases} cases in {summary.chunks} chunks{resumed} -> {summary.out} "
          f"({summary.seconds:.2f} s)")
    return 0
