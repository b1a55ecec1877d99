"""The reference paper's figures, with the parameters they are drawn for, and their captions."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import HydrosleighError
from ..io.atomic import atomic_write_text
from ..sleigh import EllipticSleigh, PlanarSleigh
from ..sleigh.explicit import TRANSITION
from ._files import save_figure
from .body import sleigh_diagram
from .classical import FIG3_CASES, classical_figure
from .path import path_figure
from .phase import phase_portrait

__all__ = ["FORMATS", "FIG2_SLEIGH", "FIG1B_SLEIGH", "FIG2_INITIAL", "FIG2_TURNS", "PaperFigure", "describe_ellipse",
           "describe_inertia", "fig2_motion", "write_paper_figures"]

FORMATS = ("png", "svg", "pdf")

# Fig. 1 and 2: a balanced-looking elliptic sleigh with L1, Z > 0 (the assumption of Fig. 2a)
# (the centre of mass lies inside the outline, as the paper's caption of Fig. 2b has it on the body)
FIG2_SLEIGH = EllipticSleigh(semi_axes=(1.0, 0.5), mass=3.0, inertia=0.5, center_of_mass=(0.5, 0.1),
                             blade_angle=0.6, center=(0.0, 0.0), density=1.0)
FIG1B_SLEIGH = EllipticSleigh(semi_axes=(1.0, 0.5), mass=3.0, inertia=0.5, center_of_mass=(0.9, 0.5),
                              blade_angle=0.6, center=(0.6, 0.4), density=1.0)
FIG2_INITIAL = (0.3, -1.0)  # (omega0, v1_0) at t = 0
FIG2_TURNS = 2.5  # limit turns drawn before and after the transition


@dataclass(frozen=True)
class PaperFigure:
    """One written figure: its file name and caption."""

    name: str
    caption: str


def describe_ellipse(body: EllipticSleigh) -> str:
    return (f"semi-axes (A, B) = {body.semi_axes}, mass m = {body.mass:g}, moment of inertia about the centre "
            f"of mass I = {body.inertia:g}, centre of mass (a, b) = {body.center_of_mass}, blade angle "
            f"theta = {body.blade_angle:g} rad, ellipse centre at {body.center} in the blade frame, fluid "
            f"density rho = {body.density:g}")


def describe_inertia(inertia) -> str:
    return ", ".join(f"{name} = {value:.6g}" for name, value in inertia.as_dict().items())


def fig2_motion(samples: int = 1500):
    """``(sleigh, trajectory, asymptotics)`` for Fig. 2b."""
    sleigh = PlanarSleigh(FIG2_SLEIGH.total_inertia())
    sol = sleigh.solution(*FIG2_INITIAL)
    if sol.regime != TRANSITION:  # pragma: no cover - fixed parameters
        raise RuntimeError("Fig. 2 initial data do not give a transition")
    asymptotics = sleigh.asymptotics(*FIG2_INITIAL)
    period = 2.0 * np.pi / abs(sol.A * float(sol.alpha or 0.0))  # of the limit rotation omega -> A alpha
    span = 4.0 / sol.A + FIG2_TURNS * period
    t = np.linspace(sol.time_shift - span, sol.time_shift + span, samples)
    return sleigh, sleigh.trajectory(*FIG2_INITIAL, t), asymptotics


def _fig1(out: Path, fmt: str):
    sleigh_diagram(FIG2_SLEIGH, title="(a) P at the centre of the ellipse", path=out / f"fig1a_sleigh.{fmt}")
    sleigh_diagram(FIG1B_SLEIGH, title="(b) P off the centre", path=out / f"fig1b_sleigh.{fmt}")
    return [
        PaperFigure(f"fig1a_sleigh.{fmt}", "Fig. 1(a): the elliptic sleigh in its body frame, blade at the "
                    f"centre P; the blade makes the angle theta with the major axis. {describe_ellipse(FIG2_SLEIGH)}."),
        PaperFigure(f"fig1b_sleigh.{fmt}", "Fig. 1(b): the elliptic sleigh with the blade off the centre. "
                    f"{describe_ellipse(FIG1B_SLEIGH)}."),
    ]


def _fig2(out: Path, fmt: str):
    sleigh, trajectory, asymptotics = fig2_motion()
    phase_portrait(sleigh, path=out / f"fig2a_phase_portrait.{fmt}")
    path_figure(trajectory, asymptotics, FIG2_SLEIGH, title="Trajectory of the elliptic sleigh",
                path=out / f"fig2b_path.{fmt}")
    common = f"{describe_ellipse(FIG2_SLEIGH)}; total inertia {describe_inertia(sleigh.inertia)}"
    return [
        PaperFigure(f"fig2a_phase_portrait.{fmt}", "Fig. 2(a): reduced phase portrait (L1, Z > 0): energy "
                    "ellipses, the line of equilibria L1 omega + Z v1 = 0 with stable (filled, s > 0) and "
                    f"unstable (empty, s < 0) equilibria, and explicit solutions with arrows. {common}."),
        PaperFigure(f"fig2b_path.{fmt}", "Fig. 2(b): path of the contact point P from the limit circle of "
                    "the past (red) to that of the future (green), turning in opposite directions "
                    f"({asymptotics.past_rotation}, then {asymptotics.limit_rotation}, as the arrows on the "
                    "circles show); the body is drawn during the transition, the dot is its centre of mass. "
                    "Initial data omega0 = "
                    f"{FIG2_INITIAL[0]:g}, v1_0 = {FIG2_INITIAL[1]:g} at t = 0. Radius r = |L1/Z| = "
                    f"{asymptotics.radius:.6g}, distance between the centres d = "
                    f"{asymptotics.center_distance:.6g}. {common}."),
    ]


def _fig3(out: Path, fmt: str):
    captions = []
    for letter, case in zip("abc", FIG3_CASES, strict=True):
        figure = classical_figure(case)
        name = f"fig3{letter}_classical.{fmt}"
        save_figure(figure, out / name)
        angle = float(case.sleigh().asymptotics(case.omega0, case.v10).turning_angle or 0.0)  # Z = 0: defined
        captions.append(PaperFigure(name, f"Fig. 3({letter}): classical sleigh (Z = 0, no fluid), path of the "
                                    f"contact point; turning angle Delta phi = sigma c1 pi = {angle:.6g} "
                                    f"= {angle / np.pi:.4g} pi. {case.describe()}."))
    return captions


def write_paper_figures(out_dir, fmt: str = "png") -> list[PaperFigure]:
    """Write Figs. 1a-b, 2a-b and 3a-c into ``out_dir`` (which must exist) and ``captions.txt``.

    Every file is written atomically; nothing else in ``out_dir`` is touched.

    Returns
    -------
    list of PaperFigure
        The figures written, in the paper's order (``captions.txt`` not included).
    """
    if fmt not in FORMATS:
        raise HydrosleighError(f"format must be one of {', '.join(FORMATS)}, got {fmt!r}")
    out = Path(out_dir)
    figures = _fig1(out, fmt) + _fig2(out, fmt) + _fig3(out, fmt)
    text = "".join(f"{figure.name}\n    {figure.caption}\n\n" for figure in figures)
    atomic_write_text(out / "captions.txt", "Figures of the reference paper, drawn by hydrosleigh\n\n" + text)
    return figures
