"""``hydrosleigh simulate [SCENARIO] [--out DIR] [--method exact|numeric]``."""

from __future__ import annotations

from pathlib import Path

from .._citation import REFERENCE
from ..errors import HydrosleighError
from ..io.atomic import atomic_write_files, check_output_directory
from ..io.blade import blade_csv, blade_summary, describe_blade
from ..io.tables import system_csv, trajectory_csv
from ._common import SCENARIO_KINDS, dumps, fmt, load

__all__ = ["register", "run"]


def register(subparsers) -> None:
    parser = subparsers.add_parser(
        "simulate", help="simulate a scenario (default: the built-in elliptic sleigh)",
        description="Simulate a sleigh; write trajectory.csv, summary.json and trajectory.png to DIR.",
    )
    parser.add_argument("scenario", nargs="?", help="scenario TOML file (default: the built-in example)")
    parser.add_argument("--out", default="hydrosleigh-out", metavar="DIR",
                        help="output directory (default: ./hydrosleigh-out)")
    parser.add_argument("--method", choices=("exact", "numeric"), default=None,
                        help="exact: closed form + quadrature (default for a sleigh); numeric: EPS integration "
                             "(always, for a [system] scenario)")
    parser.add_argument("--no-plot", action="store_true", help="do not write trajectory.png")
    parser.set_defaults(handler=run)


def summary(scenario, trajectory, asymptotics) -> dict:
    return {
        "source": scenario.source,
        "method": trajectory.method,
        "samples": int(trajectory.t.size),
        "t_start": float(trajectory.t[0]),
        "t_stop": float(trajectory.t[-1]),
        "energy": float(trajectory.energy[0]),
        "energy_drift": trajectory.energy_drift,
        "constraint_drift": trajectory.max_constraint_residual,
        "final_state": {"omega": trajectory.omega[-1], "v1": trajectory.v1[-1], "phi": trajectory.phi[-1],
                        "x": trajectory.x[-1], "y": trajectory.y[-1]},
        "asymptotics": asymptotics.as_dict(),
        **({} if scenario.blade.model == "ideal" else {"blade": blade_summary(scenario.blade, trajectory)}),
    }


def describe(scenario, trajectory, asymptotics) -> str:
    a = asymptotics
    lines = [
        f"hydrosleigh simulate: {scenario.source} ({trajectory.method}, {trajectory.t.size} samples, "
        f"t in [{fmt(trajectory.t[0])}, {fmt(trajectory.t[-1])}])",
        f"  total inertia: J={fmt(a.J)} L1={fmt(a.L1)} L2={fmt(a.L2)} M={fmt(a.M)} N={fmt(a.N)} Z={fmt(a.Z)}",
        f"  energy {fmt(trajectory.energy[0])}, drift {trajectory.energy_drift:.2e}, "
        f"constraint residual {trajectory.max_constraint_residual:.2e}",
    ]
    if getattr(scenario.sleigh, "chi", 0.0) != 0.0 and a.motion in ("periodic", "asymptotic", "critical"):
        lines.append(circulation_lines(a))
    elif a.radius is not None and a.regime == "transition":
        past, future = a.limit_centers
        lines += [
            f"  t -> -inf: {a.past_rotation} circle, radius {fmt(a.radius)}, centre {fmt(past)}",
            f"  t -> +inf: {a.limit_rotation} circle, radius {fmt(a.radius)}, centre {fmt(future)}",
            f"  distance between the centres {fmt(a.center_distance)} (Theorem 4.2 of [1])",
            f"  {REFERENCE}",
        ]
    elif a.Z == 0.0 and a.L1 != 0.0 and a.regime == "transition":
        lines.append(f"  limit motions are straight lines; turning angle {fmt(a.turning_angle)} rad, "
                     f"{a.loops} loop(s)")
    else:
        lines.append(f"  uniform motion ({a.regime}): omega={fmt(trajectory.omega[0])}, v1={fmt(trajectory.v1[0])}")
    return "\n".join(lines)


def circulation_lines(a) -> str:
    """The motion with circulation (issue 11): its regime and the data of that regime."""
    if a.motion == "periodic":
        where = (f"turns about {fmt(a.drift_center)}" if a.drift_center is not None
                 else f"drifts with mean velocity {fmt(a.drift_velocity)}")
        return (f"  periodic motion (energy below the critical {fmt(a.critical_energy)}): period {fmt(a.period)}, "
                f"rotation per period {fmt(a.rotation_per_period)} rad; the path {where}")
    circles = (f"t -> -inf: {a.past_rotation} circle, radius {fmt(a.past_radius)}; t -> +inf: {a.limit_rotation} "
               f"circle, radius {fmt(a.future_radius)}")
    if a.limit_centers is not None:
        circles += f"; centres {fmt(a.limit_centers[0])}, {fmt(a.limit_centers[1])}, distance {fmt(a.center_distance)}"
    return f"  {a.motion} motion (critical energy {fmt(a.critical_energy)}): {circles}"


def run(args) -> int:
    out = check_output_directory(args.out, "--out")
    scenario = load(args.scenario, "simulate", SCENARIO_KINDS, driven=True, vortices=True, realised=True)
    if scenario.kind == "system":
        return run_system(scenario, args, out)
    if scenario.vortices is not None:
        from .vortices import run_simulate

        return run_simulate(scenario, args, out)
    if scenario.drive is not None:
        from .cycle import run_driven

        return run_driven(scenario, args, out)
    trajectory = scenario.trajectory(method=args.method)
    asymptotics = scenario.asymptotics()
    ideal = scenario.blade.model == "ideal"
    files = {"trajectory.csv": (trajectory_csv(trajectory) if ideal else blade_csv(trajectory)).encode(),
             "summary.json": dumps(summary(scenario, trajectory, asymptotics)).encode()}
    if not args.no_plot:
        files["trajectory.png"] = picture(trajectory, asymptotics, scenario.geometry)
    atomic_write_files(out, files)  # all of them or none
    print(describe(scenario, trajectory, asymptotics))
    if not ideal:
        print(describe_blade(scenario.blade, trajectory))
    print(f"  wrote {', '.join(str(out / name) for name in files)}")
    return 0


def picture(trajectory, asymptotics, geometry) -> bytes:
    """The PNG of the path (matplotlib is imported only when a picture is asked for)."""
    from ..plots import path_figure
    from ..plots._files import figure_bytes

    return figure_bytes(path_figure(trajectory, asymptotics, geometry), "png", dpi=120)


def run_system(scenario, args, out: Path) -> int:
    if args.method == "exact":
        raise HydrosleighError(f"{scenario.source}: --method exact: a [system] scenario is integrated numerically")
    trajectory = scenario.trajectory()
    system = scenario.system
    table = system_csv(trajectory, system.algebra.name)
    data = {
        "source": scenario.source,
        "algebra": system.algebra.name,
        "constraints": len(system.constraints),
        "method": trajectory.method,
        "samples": int(trajectory.t.size),
        "energy": float(trajectory.energy[0]),
        "energy_drift": trajectory.energy_drift,
        "constraint_drift": trajectory.max_constraint_residual,
        "invariant_measure": _measure(system),
    }
    atomic_write_files(out, {"trajectory.csv": table.encode(), "summary.json": dumps(data).encode()})
    print(f"hydrosleigh simulate: {scenario.source} ({system.algebra.name}, {len(system.constraints)} constraint(s), "
          f"{trajectory.method}, {trajectory.t.size} samples)")
    print(f"  energy {fmt(data['energy'])}, relative drift {data['energy_drift']:.2e}, "
          f"constraint residual {data['constraint_drift']:.2e}")
    print(f"  wrote {out / 'trajectory.csv'}, {out / 'summary.json'}")
    return 0


def _measure(system):
    if len(system.constraints) != 1:
        return None
    result = system.invariant_measure()
    return {"exists": result.exists, "residual": result.residual}
