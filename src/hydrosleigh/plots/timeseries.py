"""Time series of a planar motion: omega, v1, phi, energy and the constraint residual."""

from __future__ import annotations

from ._draw import PAST_COLOR, PATH_COLOR, new_figure
from ._files import save_if_asked

__all__ = ["PANELS", "timeseries_figure"]

PANELS = (
    ("omega", r"$\omega$"),
    ("v1", r"$v_1$"),
    ("phi", r"$\phi$"),
    ("energy", "energy $H$"),
    ("constraint_residual", r"residual $v_2$"),
)


def _series(trajectory, name):
    values = getattr(trajectory, name)
    return values[:, 0] if values.ndim == 2 else values


def timeseries_figure(trajectory, reference=None, *, path=None):
    """Five stacked panels sharing the time axis: omega, v1, phi, energy, constraint residual.

    Parameters
    ----------
    trajectory : hydrosleigh.Trajectory
        A planar trajectory.
    reference : hydrosleigh.Trajectory, optional
        A second trajectory on the same grid (e.g. the numerical integration of the same initial
        data), drawn dashed for comparison.
    path : str or os.PathLike, optional
        Also save the figure there.

    Returns
    -------
    matplotlib.figure.Figure
        Axes in the order of :data:`PANELS`; in each, the first line is ``trajectory`` (gid
        ``series-<name>``) and the second, if any, ``reference`` (gid ``reference-<name>``).
    """
    figure, axes = new_figure(len(PANELS), 1, figsize=(7.0, 8.0), sharex=True)
    for ax, (name, label) in zip(axes[:, 0], PANELS, strict=True):
        ax.plot(trajectory.t, _series(trajectory, name), color=PATH_COLOR, linewidth=1.2,
                gid=f"series-{name}", label=trajectory.method)
        if reference is not None:
            ax.plot(reference.t, _series(reference, name), color=PAST_COLOR, linewidth=1.0, linestyle="--",
                    gid=f"reference-{name}", label=reference.method)
        ax.set_ylabel(label)
        ax.grid(True, linewidth=0.4, alpha=0.6)
    axes[0, 0].legend(loc="best", fontsize=8)
    axes[-1, 0].set_xlabel("t")
    return save_if_asked(figure, path)
