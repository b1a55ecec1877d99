"""The path of the contact point on the plane (Fig. 2b of the reference paper)."""

from __future__ import annotations

import numpy as np

from ..sleigh.explicit import TRANSITION
from ._draw import (
    PATH_COLOR,
    body_size,
    draw_body,
    draw_limit_circles,
    figure_and_axes,
    place_distance_label,
    sample_indices,
)
from ._files import save_figure, save_if_asked

__all__ = ["TRANSITION_WINDOW", "outline_indices", "path_figure", "save_trajectory_png"]

TRANSITION_WINDOW = 2.5  # default outlines are drawn where |A (t - time_shift)| <= TRANSITION_WINDOW


def outline_indices(trajectory, asymptotics, count: int) -> np.ndarray:
    """``count`` sample indices evenly spaced in time, within the transition when there is one.

    The transition is ``|A (t - time_shift)| <= TRANSITION_WINDOW`` (from ``asymptotics``); outside it the
    body only turns on its limit circles, and copies drawn there would hide the path.
    """
    t = trajectory.t
    if asymptotics is not None and asymptotics.regime == TRANSITION and asymptotics.A:
        window = np.flatnonzero(np.abs(asymptotics.A * (t - asymptotics.time_shift)) <= TRANSITION_WINDOW)
        if window.size >= count:
            return window[sample_indices(count, window.size)]
    return sample_indices(count, t.size)


def path_figure(trajectory, asymptotics=None, geometry=None, *, outlines=7, ax=None, title=None, path=None):
    """The path of the blade's contact point P with the body drawn at intervals (Fig. 2b).

    Parameters
    ----------
    trajectory : hydrosleigh.Trajectory
        A planar trajectory (``.x``, ``.y``, ``.phi``).
    asymptotics : hydrosleigh.sleigh.Asymptotics, optional
        With ``limit_centers`` (computed from initial data with ``Z != 0``), the past and future limit
        circles of P are drawn with arrows in the sense of motion on each, their centres marked and the
        distance ``center_distance`` annotated clear of the path.
    geometry : EllipticSleigh or RigidSleigh, optional
        The body: its outline (ellipses) and its centre of mass (a dot) are drawn ``outlines`` times
        along the path; without it only the blade is drawn.
    outlines : int or sequence of int
        How many copies of the body to draw (see :func:`outline_indices`); or the sample indices at
        which to draw them.
    ax : matplotlib.axes.Axes, optional
    title : str, optional
    path : str or os.PathLike, optional
        Also save the figure there (atomically; the format from the suffix).

    Returns
    -------
    matplotlib.figure.Figure
        The path of P is the line with gid ``contact-path``; the circles are patches with the gids
        ``limit-circle-past`` and ``limit-circle-future``.
    """
    figure, ax = figure_and_axes(ax)
    ax.plot(trajectory.x, trajectory.y, color=PATH_COLOR, linewidth=1.2, gid="contact-path",
            label="contact point P")
    blade = 0.6 * body_size(geometry)
    indices = outline_indices(trajectory, asymptotics, outlines) if isinstance(outlines, int) else outlines
    for index in indices:
        draw_body(ax, geometry, trajectory.phi[index], trajectory.x[index], trajectory.y[index],
                  blade_length=blade, alpha=0.55)
    circles = draw_limit_circles(ax, asymptotics)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set(xlabel="x", ylabel="y", title=title or "Path of the contact point")
    ax.legend(loc="best", fontsize=8)
    if circles:
        place_distance_label(ax, asymptotics, np.column_stack([trajectory.x, trajectory.y]))
    return save_if_asked(figure, path)


def save_trajectory_png(trajectory, asymptotics, path, geometry=None, *, dpi: float = 120):
    """The picture ``hydrosleigh simulate`` writes: :func:`path_figure` saved as PNG at ``path``.

    Parameters
    ----------
    trajectory : hydrosleigh.Trajectory
    asymptotics : Asymptotics or None
    path : str or os.PathLike
        Written atomically.
    geometry : optional
        The body, to draw its outline along the path.
    dpi : float

    Returns
    -------
    pathlib.Path
    """
    figure = path_figure(trajectory, asymptotics, geometry)
    return save_figure(figure, path, format="png", dpi=dpi)
