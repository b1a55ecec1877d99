"""An animation of the sleigh: the body with its blade, its trail and the limit circles."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..errors import HydrosleighError, OptionalDependencyError
from ..io.atomic import atomic_path
from ._draw import (
    PATH_COLOR,
    body_size,
    draw_body,
    draw_limit_circles,
    new_figure,
    place_distance_label,
    sample_indices,
    update_body,
)

__all__ = ["WRITERS", "animation_figure", "animate"]

WRITERS = {".gif": "pillow", ".mp4": "ffmpeg"}


def _writer(suffix: str, fps: float):
    from matplotlib import animation

    if suffix not in WRITERS:
        raise HydrosleighError(f"animation: output must end in {' or '.join(WRITERS)}, got {suffix or 'no suffix'!r}")
    if suffix == ".gif":
        return animation.PillowWriter(fps=fps)  # type: ignore[arg-type]  # matplotlib takes any positive fps
    if not animation.FFMpegWriter.isAvailable():
        raise OptionalDependencyError("animation: writing .mp4 needs ffmpeg on PATH "
                                      "(e.g. apt-get install ffmpeg); write a .gif instead")
    return animation.FFMpegWriter(fps=fps)  # type: ignore[arg-type]


def _limits(trajectory, asymptotics, margin: float):
    xs, ys = [trajectory.x], [trajectory.y]
    if asymptotics is not None and asymptotics.limit_centers is not None and asymptotics.radius is not None:
        for cx, cy in asymptotics.limit_centers:
            xs.append(np.array([cx - asymptotics.radius, cx + asymptotics.radius]))
            ys.append(np.array([cy - asymptotics.radius, cy + asymptotics.radius]))
    x, y = np.concatenate(xs), np.concatenate(ys)
    return (x.min() - margin, x.max() + margin), (y.min() - margin, y.max() + margin)


def animation_figure(trajectory, asymptotics=None, geometry=None, *, size: float = 5.0):
    """The first frame and the artists to move: ``(figure, body artists, trail line, blade length)``."""
    figure, axes = new_figure(figsize=(size, size))
    ax = axes[0, 0]
    scale = body_size(geometry)
    blade = 0.6 * scale
    circles = draw_limit_circles(ax, asymptotics)
    ax.plot(trajectory.x, trajectory.y, color=PATH_COLOR, linewidth=0.5, alpha=0.25, gid="full-path")
    (trail,) = ax.plot(trajectory.x[:1], trajectory.y[:1], color=PATH_COLOR, linewidth=1.5, gid="trail")
    artists = draw_body(ax, geometry, trajectory.phi[0], trajectory.x[0], trajectory.y[0], blade_length=blade)
    xlim, ylim = _limits(trajectory, asymptotics, 1.1 * scale)
    ax.set(xlim=xlim, ylim=ylim, aspect="equal", xlabel="x", ylabel="y")
    if circles:
        place_distance_label(ax, asymptotics, np.column_stack([trajectory.x, trajectory.y]))
    return figure, artists, trail, blade


def animate(trajectory, asymptotics=None, geometry=None, path="sleigh.gif", *, frames: int = 80,
            fps: float = 15.0, dpi: float = 80.0, size: float = 5.0) -> Path:
    """Write an animation of the motion: the body and blade moving, its trail, the limit circles.

    Parameters
    ----------
    trajectory : hydrosleigh.Trajectory
        A planar trajectory; the frames are ``frames`` of its samples, evenly spaced.
    asymptotics : Asymptotics, optional
        Limit circles are drawn when it has ``limit_centers``.
    geometry : EllipticSleigh or RigidSleigh, optional
        The body outline and centre of mass (otherwise only the blade is drawn).
    path : str or os.PathLike
        ``.gif`` (Pillow) or ``.mp4`` (needs ffmpeg; :class:`OptionalDependencyError` otherwise). Written
        atomically: a temporary file in the same directory, then renamed.
    frames, fps, dpi, size
        Number of frames, frames per second, resolution and the figure's side in inches.

    Returns
    -------
    pathlib.Path
        ``path``.
    """
    if not isinstance(frames, int) or isinstance(frames, bool) or frames < 2:
        raise HydrosleighError(f"animation: frames must be an integer >= 2, got {frames!r}")
    target = Path(path)
    writer = _writer(target.suffix.lower(), fps)
    figure, artists, trail, blade = animation_figure(trajectory, asymptotics, geometry, size=size)
    clock = figure.axes[0].text(0.02, 0.97, "", transform=figure.axes[0].transAxes, va="top", gid="clock")
    figure.canvas.draw()
    figure.set_layout_engine("none")  # the layout is fixed now: no constrained-layout pass per frame
    with atomic_path(target) as temporary, writer.saving(figure, str(temporary), dpi):
        for index in sample_indices(frames, trajectory.t.size):
            clock.set_text(f"t = {trajectory.t[index]:.2f}")
            trail.set_data(trajectory.x[: index + 1], trajectory.y[: index + 1])
            update_body(artists, geometry, trajectory.phi[index], trajectory.x[index], trajectory.y[index],
                        blade_length=blade)
            writer.grab_frame()
    return target
