"""The reduced phase portrait in the (omega, v1) plane (Fig. 2a of the reference paper)."""

from __future__ import annotations

import numpy as np

from ..sleigh.explicit import TRANSITION
from ._draw import FUTURE_COLOR, PAST_COLOR, PATH_COLOR, figure_and_axes
from ._files import save_if_asked

__all__ = ["ENERGY_COLOR", "PHASE_SPAN", "default_initial_states", "portrait_states", "arc", "phase_portrait"]

ENERGY_COLOR = "0.75"
PHASE_SPAN = 9.0  # each arc is drawn for T = A t + tau0 in [-PHASE_SPAN, PHASE_SPAN]


def default_initial_states(sleigh, count: int = 3, scale: float = 1.0):
    """Initial states off the line of equilibria: ``k scale n`` for ``k = +-1..count``.

    ``n = (L1, Z) / |(L1, Z)|`` is the unit normal of the line ``L1 omega + Z v1 = 0``; the two signs give
    the two arcs (``sigma = +-1``) of each energy ellipse.
    """
    I = sleigh.inertia
    normal = np.array([I.L1, I.Z])
    length = np.hypot(*normal)
    normal = normal / length if length > 0.0 else np.array([1.0, 0.0])
    return [tuple(sign * k * scale * normal) for k in range(1, count + 1) for sign in (1.0, -1.0)]


def portrait_states(sleigh, state, sizes=(0.5, 1.5)):
    """The initial states of a portrait through ``state``: both arcs of its energy ellipse and both arcs of
    ellipses ``sizes`` times as large (energies ``sizes**2`` times ``H(state)``).

    ``-state`` lies on the same ellipse (``H`` is even) on the other side of the line of equilibria, so each
    ellipse drawn is covered by its two arcs (``sigma = +-1``) and no two drawn ellipses nearly coincide.
    Returns ``[state]`` alone when it has no energy.
    """
    state = tuple(float(value) for value in state)
    energy = float(sleigh.energy(*state))
    if not energy > 0.0:
        return [state]
    I = sleigh.inertia
    normal = np.array([I.L1, I.Z])
    normal = normal / np.hypot(*normal) if np.hypot(*normal) > 0.0 else np.array([1.0, 0.0])
    unit = float(np.sqrt(energy / sleigh.energy(*normal)))
    others = [tuple(sign * size * unit * normal) for size in sizes for sign in (1.0, -1.0)]
    return [state, (-state[0], -state[1]), *others]


def arc(sleigh, omega0: float, v10: float, samples: int = 400):
    """``(omega, v1)`` along the explicit solution through ``(omega0, v10)``, or ``None`` off a transition."""
    sol = sleigh.solution(omega0, v10)
    if sol.regime != TRANSITION:
        return None
    t = sol.time_shift + np.linspace(-PHASE_SPAN, PHASE_SPAN, samples) / sol.A
    return sol.omega(t), sol.v1(t)


def _arrow(ax, omega, v1, index, colour):
    ax.annotate("", xy=(omega[index + 1], v1[index + 1]), xytext=(omega[index], v1[index]),
                arrowprops=dict(arrowstyle="-|>", color=colour, mutation_scale=14, linewidth=0))


def _draw_equilibria(ax, sleigh, extent: float, markers: int):
    I = sleigh.inertia
    step = extent / np.hypot(I.Z, I.L1) / markers
    s = step * np.arange(1, markers + 1)
    stable = sleigh.equilibrium_line(s)
    unstable = sleigh.equilibrium_line(-s)
    line = sleigh.equilibrium_line(np.array([-1.0, 1.0]) * step * (markers + 0.5))
    ax.plot(*line, color="black", linewidth=0.8, gid="equilibrium-line")
    ax.plot(*stable, linestyle="none", marker="o", color=FUTURE_COLOR, gid="stable-equilibria",
            label="stable equilibria (s > 0)")
    ax.plot(*unstable, linestyle="none", marker="o", markerfacecolor="white", color=PAST_COLOR,
            gid="unstable-equilibria", label="unstable equilibria (s < 0)")


def _draw_energy_levels(ax, sleigh, levels, extent: float):
    grid = np.linspace(-extent, extent, 301)
    omega, v1 = np.meshgrid(grid, grid)
    ax.contour(omega, v1, sleigh.energy(omega, v1), levels=sorted(set(levels)), colors=ENERGY_COLOR,
               linewidths=0.8)
    ax.plot([], [], color=ENERGY_COLOR, linewidth=0.8, gid="energy-legend",
            label="energy ellipses H = const (each is two solutions)")


def phase_portrait(sleigh, initial_states=None, *, ax=None, equilibrium_markers: int = 6, path=None):
    """The reduced phase portrait of a sleigh (the reference paper's Fig. 2a).

    Energy ellipses ``H = const`` through the given states (grey, named in the legend; each ellipse is the
    union of the two arcs of opposite branches, drawn where their states are given), the line of equilibria
    ``L1 omega + Z v1 = 0`` with its stable half ``s > 0`` (filled markers) and unstable half ``s < 0``
    (empty markers), and the explicit solutions through the states with arrows in the direction of
    time. Every transition runs from an unstable to a stable equilibrium on its ellipse.

    Parameters
    ----------
    sleigh : hydrosleigh.PlanarSleigh
    initial_states : sequence of (omega, v1), optional
        Defaults to :func:`default_initial_states`.
    ax : matplotlib.axes.Axes, optional
        Draw into these axes instead of a new figure.
    equilibrium_markers : int
        Markers on each half of the line of equilibria.
    path : str or os.PathLike, optional
        Also save the figure there (atomically; the format from the suffix).

    Returns
    -------
    matplotlib.figure.Figure
        Trajectory lines carry the gid ``phase-trajectory-<k>`` in the order of ``initial_states``.
    """
    figure, ax = figure_and_axes(ax)
    states = default_initial_states(sleigh) if initial_states is None else list(initial_states)
    arcs = [arc(sleigh, *state) for state in states]
    drawn = [a for a in arcs if a is not None]
    extent = 1.15 * max([np.max(np.abs(np.concatenate(a))) for a in drawn] + [np.max(np.abs(states), initial=1.0)])
    if drawn:
        _draw_energy_levels(ax, sleigh, [float(sleigh.energy(*state)) for state in states], extent)
    if sleigh.inertia.E > 0.0:
        _draw_equilibria(ax, sleigh, extent, equilibrium_markers)
    for k, curve in enumerate(arcs):
        if curve is None:
            continue
        ax.plot(*curve, color=PATH_COLOR, linewidth=1.3, gid=f"phase-trajectory-{k}")
        for index in (len(curve[0]) // 3, 2 * len(curve[0]) // 3):
            _arrow(ax, curve[0], curve[1], index, PATH_COLOR)
    ax.plot(*np.asarray(states, dtype=np.float64).reshape(-1, 2).T, linestyle="none", marker=".", color="black",
            gid="initial-states", label="initial states (t = 0)")
    ax.set(xlim=(-extent, extent), ylim=(-extent, extent), xlabel=r"$\omega$", ylabel=r"$v_1$",
           title="Reduced phase portrait")
    ax.axhline(0.0, color="0.85", linewidth=0.5, zorder=0)
    ax.axvline(0.0, color="0.85", linewidth=0.5, zorder=0)
    ax.legend(loc="upper right", fontsize=8)
    return save_if_asked(figure, path)
