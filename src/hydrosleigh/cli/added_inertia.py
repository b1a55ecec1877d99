"""``hydrosleigh added-inertia SHAPE.toml [--about X Y [Z]] [--json] [--density RHO]``.

The file holds a ``[shape]`` table (the keys of :func:`hydrosleigh.io.shape_from_mapping`) and
optionally ``[fluid] density`` (default 1; ``--density`` overrides it); any other table or key is an
error. The command prints the labelled added-inertia tensor about the body origin (or about ``--about``),
in body axes, or one JSON object with ``--json``.
"""

from __future__ import annotations

from ..errors import HydrosleighError
from ..inertia.added import added_inertia
from ..io.shape_file import read_shape_file
from ._common import dumps

__all__ = ["register", "run"]


def register(subparsers) -> None:
    parser = subparsers.add_parser(
        "added-inertia", help="added inertia of a shape in an ideal fluid",
        description="The added-inertia tensor of a [shape] table, (omega, v) order, body axes.")
    parser.add_argument("shape_file", metavar="SHAPE.toml", help="TOML file with a [shape] table")
    parser.add_argument("--about", nargs="+", type=float, metavar="X",
                        help="reference point in body coordinates (2 numbers planar, 3 spatial; default: origin)")
    parser.add_argument("--density", type=float, metavar="RHO", help="fluid density (overrides [fluid])")
    parser.add_argument("--method", default="auto",
                        choices=("auto", "closed-form", "boundary-integral", "capytaine"),
                        help="solver (default: the closed form where one exists)")
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    parser.set_defaults(handler=run)


def run(args) -> int:
    shape, density = read_shape_file(args.shape_file, args.density)
    result = added_inertia(shape, density=density, method=args.method)
    size = len(result.labels) // 3 + 1  # 2 planar, 3 spatial
    about = [0.0] * size if args.about is None else args.about
    if len(about) != size:
        raise HydrosleighError(f"--about needs {size} numbers for a {'planar' if size == 2 else 'spatial'} "
                               f"shape, got {len(about)}")
    matrix = result.matrix if args.about is None else result.about(about)
    report = {"shape": type(shape).__name__, "method": result.method, "density": density, "about": about,
              "labels": list(result.labels), "matrix": matrix, "error_estimate": result.error_estimate,
              "nodes": result.nodes}
    print(dumps(report) if args.json else _table(args.shape_file, report), end="")
    return 0


def _table(path: str, report: dict) -> str:
    labels = report["labels"]
    detail = ""
    if report["method"] == "boundary-integral":
        detail = f" ({report['nodes']} nodes, estimated relative error {report['error_estimate']:.1e})"
    elif report["method"] == "capytaine":
        detail = f" ({report['nodes']} panels)"
    lines = [
        f"hydrosleigh added-inertia: {path}",
        f"  shape {report['shape']}, density {report['density']:g}, method {report['method']}{detail}",
        f"  about ({', '.join(f'{x:g}' for x in report['about'])}) in body axes, (omega, v) order",
        "  " + " " * 8 + "".join(f"{label:>18s}" for label in labels),
    ]
    for label, row in zip(labels, report["matrix"], strict=True):
        lines.append(f"  {label:8s}" + "".join(f"{value:18.10g}" for value in row))
    return "\n".join(lines) + "\n"
