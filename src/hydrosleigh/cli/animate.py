"""``hydrosleigh animate [SCENARIO] -o sleigh.gif``: an animation of the moving sleigh."""

from __future__ import annotations

from ..errors import HydrosleighError
from ..io.atomic import check_output_file
from ._common import SLEIGH_KINDS, load

__all__ = ["register", "run"]


def register(subparsers) -> None:
    parser = subparsers.add_parser(
        "animate", help="animate a scenario: the body, its blade, its trail and the limit circles",
        description="Write an animation of the scenario's motion (.gif with Pillow, .mp4 with ffmpeg).",
    )
    parser.add_argument("scenario", nargs="?", help="scenario TOML file (default: the built-in example)")
    parser.add_argument("-o", "--output", default="sleigh.gif", metavar="FILE",
                        help="output file, .gif or .mp4 (default: sleigh.gif)")
    parser.add_argument("--frames", type=int, default=80, help="number of frames (default 80)")
    parser.add_argument("--fps", type=float, default=15.0, help="frames per second (default 15)")
    parser.add_argument("--dpi", type=float, default=80.0, help="resolution (default 80)")
    parser.set_defaults(handler=run)


def run(args) -> int:
    from ..plots import animate

    for name in ("fps", "dpi"):
        if not getattr(args, name) > 0:
            raise HydrosleighError(f"--{name} must be positive, got {getattr(args, name)}")
    output = check_output_file(args.output, "-o")
    scenario = load(args.scenario, "animate", SLEIGH_KINDS, vortices=True, realised=True)
    if scenario.vortices is not None:
        from .vortices import run_animate

        return run_animate(scenario, args, output)
    trajectory = scenario.trajectory()
    animate(trajectory, scenario.asymptotics(), scenario.geometry, output, frames=args.frames, fps=args.fps,
            dpi=args.dpi)
    print(f"hydrosleigh animate: {scenario.source}: wrote {output} ({min(args.frames, trajectory.t.size)} frames)")
    return 0
