"""The three realisations of the blade on one figure: the paths of P (ideal, friction, vakonomic) and
their distances from the ideal path in time (issue 12; :mod:`hydrosleigh.io.blade`)."""

from __future__ import annotations

import numpy as np

from ._draw import new_figure
from ._files import save_if_asked

__all__ = ["comparison_figure"]

STYLES = {"ideal": ("k", "-"), "friction": ("tab:red", "--"), "vakonomic": ("tab:blue", "-.")}


def comparison_figure(trajectories: dict, *, labels: dict | None = None, title=None, path=None):
    """Left: the paths of the contact point P of each trajectory (name -> trajectory, ``"ideal"`` first);
    right: the distance of each other P from the ideal one against time (log scale).

    ``labels`` maps names to legend labels. The figure is saved atomically when ``path`` is given.
    """
    labels = labels or {}
    figure, axes = new_figure(ncols=2, figsize=(11.0, 4.8))
    left, right = axes[0, 0], axes[0, 1]
    ideal = trajectories["ideal"]
    for name, traj in trajectories.items():
        color, style = STYLES.get(name, ("tab:green", ":"))
        left.plot(traj.x, traj.y, color=color, linestyle=style, linewidth=1.4, label=labels.get(name, name))
        if name != "ideal":
            distance = np.hypot(traj.x - ideal.x, traj.y - ideal.y)
            right.semilogy(traj.t, np.maximum(distance, 1e-16), color=color, linestyle=style,
                           label=labels.get(name, name))
    left.plot(ideal.x[0], ideal.y[0], "ko", markersize=4)
    left.set_aspect("equal", adjustable="datalim")
    left.set_xlabel("x")
    left.set_ylabel("y")
    left.set_title("paths of the contact point P")
    left.legend(loc="best", fontsize=8)
    right.set_xlabel("t")
    right.set_ylabel("|P - P_ideal|")
    right.set_title("distance from the ideal sleigh")
    right.legend(loc="best", fontsize=8)
    if title:
        figure.suptitle(title)
    return save_if_asked(figure, path)
