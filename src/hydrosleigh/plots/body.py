"""The elliptic sleigh in its body frame (Fig. 1 of the reference paper)."""

from __future__ import annotations

import numpy as np

from ._draw import BODY_COLOR, PATH_COLOR, blade_points, body_outline, figure_and_axes, to_space
from ._files import save_if_asked

__all__ = ["sleigh_diagram"]


def _frame_arrows(ax, length: float):
    ax.update_datalim([(0.0, 0.0), (1.15 * length, 0.0), (0.0, 1.15 * length)])
    for vector, name in (((length, 0.0), r"$\mathbf{E}_1$"), ((0.0, length), r"$\mathbf{E}_2$")):
        ax.annotate("", xy=vector, xytext=(0.0, 0.0),
                    arrowprops=dict(arrowstyle="-|>", color="black", linewidth=1.0))
        ax.annotate(name, xy=vector, xytext=(4, 4), textcoords="offset points")


def _blade_angle_arc(ax, geometry, radius: float):
    """The angle theta, counterclockwise from the major axis direction to E1, drawn at P."""
    from matplotlib.patches import Arc

    start = np.degrees(geometry.orientation)
    theta1, theta2 = sorted((start, 0.0))
    axis = radius * 1.6 * np.array([np.cos(geometry.orientation), np.sin(geometry.orientation)])
    ax.plot([0.0, axis[0]], [0.0, axis[1]], color=BODY_COLOR, linestyle=":", linewidth=1.0)
    ax.add_patch(Arc((0.0, 0.0), 2 * radius, 2 * radius, theta1=theta1, theta2=theta2, color=PATH_COLOR,
                     gid="blade-angle"))
    middle = 0.5 * geometry.orientation
    ax.annotate(r"$\theta$", xy=(1.15 * radius * np.cos(middle), 1.15 * radius * np.sin(middle)),
                color=PATH_COLOR)


def sleigh_diagram(geometry, *, ax=None, title=None, path=None):
    """An elliptic sleigh in its body frame (Fig. 1): outline, major axis, blade at P, E1/E2, theta, centre of mass.

    Parameters
    ----------
    geometry : hydrosleigh.EllipticSleigh
    ax : matplotlib.axes.Axes, optional
    title : str, optional
    path : str or os.PathLike, optional
        Also save the figure there.

    Returns
    -------
    matplotlib.figure.Figure
        The outline is the line with gid ``body-outline``.
    """
    figure, ax = figure_and_axes(ax, figsize=(5.0, 4.0))
    major, minor = geometry.semi_axes
    outline = body_outline(geometry)
    ax.fill(*outline.T, color=BODY_COLOR, alpha=0.15)
    ax.plot(*outline.T, color=BODY_COLOR, linewidth=1.2, gid="body-outline")
    ends = to_space([[-major, 0.0], [major, 0.0]], geometry.orientation, *geometry.center)
    ax.plot(*ends.T, color=BODY_COLOR, linestyle="--", linewidth=0.8, label="major axis")
    ax.plot(*blade_points(0.6 * major).T, color="black", linewidth=3.0, solid_capstyle="butt", label="blade")
    ax.plot(0.0, 0.0, marker="o", markersize=3, color="black")
    ax.annotate("P", xy=(0.0, 0.0), xytext=(-12, -12), textcoords="offset points")
    _frame_arrows(ax, 0.8 * major)
    _blade_angle_arc(ax, geometry, 0.45 * major)
    ax.plot(*geometry.center_of_mass, marker="o", color="black", linestyle="none", label="centre of mass")
    ax.plot(*geometry.center, marker="x", color=BODY_COLOR, linestyle="none", label="centre of the ellipse")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set(xlabel="body $x$ (along the blade)", ylabel="body $y$", title=title or "The elliptic sleigh")
    ax.legend(loc="lower right", fontsize=7)
    return save_if_asked(figure, path)
