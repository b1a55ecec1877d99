"""``hydrosleigh init [KIND] [-o FILE]``: write a commented template scenario to start from.

Kinds: ``sleigh`` (a planar sleigh from its geometry), ``inertia`` (from its total tensor), ``system`` (a
generic EPS system on se(3)), ``sweep`` (a parameter sweep). An existing file is never overwritten (exit
2); ``-o -`` prints the template instead.
"""

from __future__ import annotations

import contextlib
import os
import sys
import tempfile
from importlib import resources
from pathlib import Path

from ..errors import HydrosleighError

__all__ = ["KINDS", "register", "run", "template"]

KINDS = {
    "sleigh": ("scenario.toml", "a planar sleigh from its geometry: [fluid], [body], [shape], [initial], [time]"),
    "inertia": ("scenario.toml", "a planar sleigh from its total inertia tensor: [inertia], [initial]"),
    "system": ("system.toml", "a generic EPS system: [system] on se(3) with a constraint, [initial], [time]"),
    "sweep": ("sweep.toml", "a parameter sweep over an inline scenario: [sweep], [sweep.parameters]"),
}


def register(subparsers) -> None:
    kinds = "; ".join(f"{kind}: {meaning}" for kind, (_, meaning) in KINDS.items())
    parser = subparsers.add_parser(
        "init", help="write a commented template scenario or sweep file",
        description=f"Write a commented template file to edit and run. Kinds: {kinds}.")
    parser.add_argument("kind", nargs="?", default="sleigh", metavar="KIND",
                        help=f"what the template describes: {', '.join(KINDS)} (default: sleigh)")
    parser.add_argument("-o", "--out", metavar="FILE",
                        help="where to write it (default: scenario.toml, system.toml or sweep.toml; "
                             "'-' prints it); an existing file is not overwritten")
    parser.set_defaults(handler=run)


def template(kind: str) -> str:
    """The text of the template of ``kind`` (one of :data:`KINDS`)."""
    if kind not in KINDS:
        raise HydrosleighError(f"init: kind must be one of {', '.join(KINDS)}, got {kind!r}")
    return resources.files("hydrosleigh").joinpath("data", "templates", f"{kind}.toml").read_text(encoding="utf-8")


def run(args) -> int:
    if args.kind not in KINDS and Path(args.kind).exists():
        raise HydrosleighError(f"init takes a template kind ({', '.join(KINDS)}), not a scenario file: "
                               f"{args.kind}; to write a template there, use -o {args.kind}")
    text = template(args.kind)
    if args.out == "-":
        sys.stdout.write(text)
        return 0
    target = Path(args.out or KINDS[args.kind][0])
    write_new(target, text)
    print(f"hydrosleigh init: wrote the {args.kind} template to {target}; run it with "
          f"hydrosleigh {'sweep' if args.kind == 'sweep' else 'simulate'} {target}")
    return 0


def write_new(target: Path, text: str) -> None:
    """Write ``text`` to ``target`` complete or not at all, never replacing an existing file.

    The text goes to a temporary file beside ``target`` that is then hard-linked to ``target``: the link
    fails if ``target`` exists, even if it appeared after the check.
    """
    if target.exists() or target.is_symlink():
        raise HydrosleighError(f"init: {target} already exists; remove it or choose another file with -o")
    target.parent.mkdir(parents=True, exist_ok=True)
    handle, temporary = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.", suffix=".tmp")
    try:
        with os.fdopen(handle, "w", encoding="utf-8") as stream:
            stream.write(text)
            stream.flush()
            os.fsync(stream.fileno())
        os.chmod(temporary, 0o644)
        try:
            os.link(temporary, target)
        except FileExistsError:
            raise HydrosleighError(f"init: {target} already exists; remove it or choose another file "
                                   "with -o") from None
    finally:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(temporary)
