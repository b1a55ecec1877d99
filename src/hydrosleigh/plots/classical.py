"""Classical Chaplygin sleighs (Z = 0) with turning angles in (0, 2pi), (2pi, 4pi), (4pi, 6pi) (Fig. 3)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..sleigh import PlanarSleigh, RigidSleigh
from ._draw import FUTURE_COLOR, PAST_COLOR, new_figure
from ._files import save_if_asked
from .path import path_figure

__all__ = ["PHASE_SPAN", "FAR_SPAN", "VIEW_SPAN", "ClassicalCase", "FIG3_CASES", "classical_motion",
           "limit_headings", "limit_lines", "classical_figure", "classical_sleighs"]

PHASE_SPAN = 3.5  # the transition is sampled densely for T = A t + tau0 in [-PHASE_SPAN, PHASE_SPAN]
FAR_SPAN = 36.0  # ... and the path continues to |T| = FAR_SPAN, where it is on its limit line to ~e^-36
VIEW_SPAN = 5.0  # the view shows the path for |T| <= VIEW_SPAN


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
    """``(sleigh, trajectory, asymptotics)`` of ``case`` (exact trajectory).

    ``samples`` times are spread evenly over the transition ``|T| <= PHASE_SPAN``; a few more continue the
    path to ``|T| = FAR_SPAN``, where it lies on its limit lines to rounding.
    """
    sleigh = case.sleigh()
    sol = sleigh.solution(case.omega0, case.v10)
    tail = np.linspace(PHASE_SPAN, FAR_SPAN, 40)[1:]
    T = np.concatenate([-tail[::-1], np.linspace(-PHASE_SPAN, PHASE_SPAN, samples), tail])
    trajectory = sleigh.trajectory(case.omega0, case.v10, sol.time_shift + T / sol.A)
    return sleigh, trajectory, sleigh.asymptotics(case.omega0, case.v10)


def limit_headings(sol) -> tuple[float, float]:
    """The headings ``phi(-inf)``, ``phi(+inf)`` of a sleigh with ``Z = 0`` (eq. (22) with ``alpha = 0``).

    With ``alpha = 0``, ``phi = phi0 + sigma c1 (gd(T) - gd(tau0))`` and ``gd(+-inf) = +-pi/2``; the two
    differ by the turning angle ``sigma c1 pi`` (end of section 4 of [1]).

    References
    ----------
    .. [1] Yu. N. Fedorov and L. C. Garcia-Naranjo, "The hydrodynamic Chaplygin sleigh",
       J. Phys. A: Math. Theor. 43 (2010) 434013, arXiv:1004.4484.
    """
    turn = 0.5 * sol.sigma * sol.c1 * np.pi
    base = sol.phi0 - sol.phase_angle(sol.tau0)
    return float(base - turn), float(base + turn)


def limit_lines(case: ClassicalCase, trajectory):
    """The two limit lines ``((point, unit direction of motion), ...)`` for the past and the future.

    Directions from :func:`limit_headings` times the sign of the limit velocity ``v1 -> +-A beta``; each
    line passes through the path's end point on that side (``|T| = FAR_SPAN``, on the line to rounding).
    """
    sol = case.sleigh().solution(case.omega0, case.v10)
    speed = sol.A * float(sol.beta or 0.0)  # beta = D L1 / E is defined whenever Z = 0 and L1 != 0
    lines = []
    for heading, sign, index in zip(limit_headings(sol), (-1.0, 1.0), (0, -1), strict=True):
        direction = np.sign(sign * speed) * np.array([np.cos(heading), np.sin(heading)])
        lines.append((np.array([trajectory.x[index], trajectory.y[index]]), direction))
    return tuple(lines)


def _view(trajectory, sol, margin: float = 0.12):
    """``(xlim, ylim)`` around the path where ``|T| <= VIEW_SPAN``."""
    inside = np.abs(sol.phase(trajectory.t)) <= VIEW_SPAN
    x, y = trajectory.x[inside], trajectory.y[inside]
    pad = margin * max(np.ptp(x), np.ptp(y))
    return (x.min() - pad, x.max() + pad), (y.min() - pad, y.max() + pad)


def _exit_distance(point, direction, view) -> float:
    """How far from ``point`` (inside the view) the ray along ``direction`` leaves the rectangle ``view``."""
    distances = []
    for value, step, (low, high) in zip(point, direction, view, strict=True):
        if step > 0.0:
            distances.append((high - value) / step)
        elif step < 0.0:
            distances.append((low - value) / step)
    return max(0.0, min(distances, default=0.0))


def _draw_limit_lines(ax, case, trajectory, view):
    """The limit lines across the view, dashed, each with an arrow in the sense of motion.

    Each line is drawn from the path's end point on its side (far outside the view) back across the whole
    view (gids ``limit-line-past``, ``limit-line-future``); the arrows are annotations with gids
    ``limit-arrow-past`` / ``limit-arrow-future`` where the line enters / leaves the view.
    """
    (x0, x1), (y0, y1) = view
    centre = np.array([0.5 * (x0 + x1), 0.5 * (y0 + y1)])
    diagonal = np.hypot(x1 - x0, y1 - y0)
    for (point, direction), colour, name, sign in zip(limit_lines(case, trajectory), (PAST_COLOR, FUTURE_COLOR),
                                                      ("past", "future"), (-1.0, 1.0), strict=True):
        outward = sign * direction  # from the view towards the far end point
        reach = abs((point - centre) @ outward) + diagonal
        dashes = (0.0, (4.0, 4.0)) if name == "past" else (4.0, (4.0, 4.0))  # interleaved where they coincide
        ax.plot(*np.stack([point, point - reach * outward]).T, linestyle=dashes, color=colour, linewidth=1.2,
                gid=f"limit-line-{name}", label=f"limit line ({name})", zorder=1.5)
        foot = point + ((centre - point) @ direction) * direction  # the line's point nearest the centre
        head = foot + sign * 0.6 * _exit_distance(foot, sign * direction, view) * direction
        arrow = ax.annotate("", xy=tuple(head), xytext=tuple(head - 0.06 * diagonal * direction), zorder=4,
                            arrowprops=dict(arrowstyle="-|>", color=colour, mutation_scale=14, linewidth=1.2))
        arrow.set_gid(f"limit-arrow-{name}")


def classical_figure(case: ClassicalCase, *, ax=None, path=None):
    """The path of the contact point of one classical sleigh with its two limit lines (Fig. 3).

    The limit lines are the true asymptotes of the path (direction and position from the closed forms,
    :func:`limit_lines`), not tangents where the drawing stops: the angle from the past line to the future
    line is the turning angle ``sigma c1 pi`` in the title.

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
    view = _view(trajectory, sleigh.solution(case.omega0, case.v10))
    _draw_limit_lines(ax, case, trajectory, view)
    ax.set(xlim=view[0], ylim=view[1])
    ax.set_aspect("equal", adjustable="box")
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
