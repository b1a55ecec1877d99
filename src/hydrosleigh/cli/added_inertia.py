"""``hydrosleigh added-inertia SHAPE.toml [--about X Y [Z]] [--json] [--density RHO]``.

The file holds a ``[shape]`` table (the keys of :func:`hydrosleigh.shapes.shape_from_mapping`) and
optionally ``[fluid] density`` (default 1; ``--density`` overrides it); any other table or key is an
error. The command prints the labelled added-inertia tensor about the body origin (or about ``--about``),
in body axes, or one JSON object with ``--json``.
"""

from __future__ import annotations

import math
import tomllib
from pathlib import Path

from ..errors import HydrosleighError, ScenarioError
from ..inertia.added import added_inertia
from ..shapes import shape_from_mapping
from ._common import dumps

_TABLES = ("shape", "fluid")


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


def _read(path: str) -> dict:
    text = Path(path).read_text(encoding="utf-8")
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ScenarioError(f"malformed TOML: {exc}", source=path) from exc
    for key in data:
        if key not in _TABLES:
            raise ScenarioError(f"unknown table or key (allowed: {', '.join(_TABLES)})", source=path, field=key)
    if not isinstance(data.get("shape"), dict):
        raise ScenarioError("missing: a [shape] table is required", source=path, field="shape")
    return data


def _density(data: dict, path: str, override: float | None) -> float:
    fluid = data.get("fluid", {})
    if not isinstance(fluid, dict):
        raise ScenarioError("must be a table", source=path, field="fluid")
    for key in fluid:
        if key != "density":
            raise ScenarioError("unknown key (allowed: density)", source=path, field=f"fluid.{key}")
    if override is not None:
        if not math.isfinite(override) or override < 0.0:
            raise HydrosleighError(f"--density must be a finite number >= 0, got {override}")
        return override
    density = fluid.get("density", 1.0)
    if isinstance(density, bool) or not isinstance(density, int | float) or not math.isfinite(density) \
            or density < 0.0:
        raise ScenarioError(f"must be a finite number >= 0, got {density!r}", source=path, field="fluid.density")
    return float(density)


def _shape(data: dict, path: str):
    try:
        return shape_from_mapping(data["shape"], base_dir=Path(path).parent)
    except ScenarioError as exc:
        raise ScenarioError(str(exc), source=path) from exc


def run(args) -> int:
    data = _read(args.shape_file)
    density = _density(data, args.shape_file, args.density)
    shape = _shape(data, args.shape_file)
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
