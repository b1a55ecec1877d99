"""Classical Chaplygin sleighs (Z = 0) with turning angles in (0, 2pi), (2pi, 4pi), (4pi, 6pi) (Fig. 3)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..sleigh import PlanarSleigh, RigidSleigh
from ._draw import FUTURE_COLOR, PAST_COLOR, new_figure
from ._files import save_if_asked
from .path import path_figure

PHASE_SPAN = 3.5  # the transition is drawn for T = A t + tau0 in [-PHASE_SPAN, PHASE_SPAN]


@dataclass(frozen=True)
class ClassicalCase:
    """A sleigh in vacuum (no fluid, ``Z = 0``) and its initial data at ``t = 0``.

    Without fluid the turning angle is ``sigma pi sqrt(m (I + m a^2)) / (m a)`` (end of section 4 of
    the reference paper); it does not depend on ``b``.
    """

    mass: float
    inertia: float
    a: float
    b: float = 0.0
    omega0: float = 1.0
    v10: float = 0.0

    def body(self) -> RigidSleigh:
        return RigidSleigh(mass=self.mass, inertia=self.inertia, center_of_mass=(self.a, self.b), density=0.0)

    def sleigh(self) -> PlanarSleigh:
        return PlanarSleigh(self.body().total_inertia())

    def describe(self) -> str:
        return (f"m = {self.mass:g}, I = {self.inertia:g}, centre of mass (a, b) = ({self.a:g}, {self.b:g}), "
                f"omega0 = {self.omega0:g}, v1_0 = {self.v10:g}")


# pi sqrt(1 + I / (m a^2)) with m = a = 1: 1.5 pi, 3 pi, 5 pi
FIG3_CASES = (
    ClassicalCase(mass=1.0, inertia=1.25, a=1.0),
    ClassicalCase(mass=1.0, inertia=8.0, a=1.0),
    ClassicalCase(mass=1.0, inertia=24.0, a=1.0),
)


def classical_motion(case: ClassicalCase, samples: int = 1500):
    """``(sleigh, trajectory, asymptotics)`` of ``case`` over its transition (exact trajectory)."""
    sleigh = case.sleigh()
    sol = sleigh.solution(case.omega0, case.v10)
    t = sol.time_shift + np.linspace(-PHASE_SPAN, PHASE_SPAN, samples) / sol.A
    trajectory = sleigh.trajectory(case.omega0, case.v10, t)
    return sleigh, trajectory, sleigh.asymptotics(case.omega0, case.v10)


def _draw_limit_lines(ax, trajectory, length: float):
    """Dashed continuations of the straight limit motions beyond both ends of the drawn path."""
    for index, sign, colour, name in ((0, -1.0, PAST_COLOR, "past"), (-1, 1.0, FUTURE_COLOR, "future")):
        heading = np.array([np.cos(trajectory.phi[index]), np.sin(trajectory.phi[index])])
        start = np.array([trajectory.x[index], trajectory.y[index]])
        end = start + sign * np.sign(trajectory.v1[index]) * length * heading
        ax.plot(*np.stack([start, end]).T, linestyle="--", color=colour, linewidth=1.0,
                gid=f"limit-line-{name}", label=f"limit line ({name})")


def classical_figure(case: ClassicalCase, *, ax=None, path=None):
    """The path of the contact point of one classical sleigh, titled with its turning angle.

    Returns
    -------
    matplotlib.figure.Figure
    """
    sleigh, trajectory, asymptotics = classical_motion(case)
    loops = asymptotics.loops
    title = (f"$\\Delta\\phi = {asymptotics.turning_angle / np.pi:.3g}\\pi$, "
             f"{loops} loop{'' if loops == 1 else 's'} (I = {case.inertia:g})")
    figure = path_figure(trajectory, asymptotics, case.body(), outlines=7, ax=ax, title=title)
    ax = ax if ax is not None else figure.axes[0]
    span = np.ptp(np.concatenate([trajectory.x, trajectory.y]))
    _draw_limit_lines(ax, trajectory, 0.25 * span)
    ax.legend(loc="best", fontsize=7)
    return save_if_asked(figure, path)


def classical_sleighs(cases=FIG3_CASES, *, path=None):
    """Fig. 3: one panel per classical case (by default turning angles 1.5pi, 3pi and 5pi).

    Returns
    -------
    matplotlib.figure.Figure
        One axes per case.
    """
    figure, axes = new_figure(1, len(cases), figsize=(5.0 * len(cases), 5.0))
    for ax, case in zip(axes[0], cases, strict=True):
        classical_figure(case, ax=ax)
    return save_if_asked(figure, path)
