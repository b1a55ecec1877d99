"""Drawing helpers shared by the figures: figure creation, body outlines, limit circles.

matplotlib is imported inside the functions only. Figures are :class:`matplotlib.figure.Figure` objects
with an Agg canvas attached: pyplot (and with it any GUI backend or global figure registry) is never
used, so they work headless and are garbage-collected like any other object.
"""

from __future__ import annotations

import numpy as np

from ..lie.se2 import group_matrix
from ..sleigh import EllipticSleigh

PATH_COLOR = "#1f4e79"
PAST_COLOR = "#b03a2e"
FUTURE_COLOR = "#1e8449"
BODY_COLOR = "#7f8c8d"


def new_figure(nrows: int = 1, ncols: int = 1, *, figsize=(6.0, 5.0), **subplot_kw):
    """A new Agg-backed figure and its ``(nrows, ncols)`` array of axes."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    figure = Figure(figsize=figsize, layout="constrained")
    FigureCanvasAgg(figure)
    axes = figure.subplots(nrows, ncols, squeeze=False, subplot_kw=subplot_kw or None)
    return figure, axes


def figure_and_axes(ax, figsize=(6.0, 5.0)):
    """``(figure, ax)``: the given axes' figure, or a new one-axes figure."""
    if ax is not None:
        return ax.figure, ax
    figure, axes = new_figure(figsize=figsize)
    return figure, axes[0, 0]


def to_space(points, phi: float, x: float, y: float) -> np.ndarray:
    """Space coordinates of body points ``points`` (shape (n, 2)) for the configuration ``(phi, x, y)``."""
    g = group_matrix([phi, x, y])
    return np.asarray(points, dtype=np.float64) @ g[:2, :2].T + g[:2, 2]


def body_outline(geometry, samples: int = 120) -> np.ndarray | None:
    """Body coordinates of the outline of ``geometry`` (a closed curve, shape (n, 2)), or ``None``.

    Elliptic sleighs: the centre is ``geometry.center`` and the major axis lies at the angle
    ``geometry.orientation`` (``-blade_angle``) from E1. A :class:`~hydrosleigh.RigidSleigh` with a planar
    ``shape`` (anything with a ``boundary()`` from :mod:`hydrosleigh.shapes`): its boundary curve.
    Otherwise (no shape, or a 3D one) ``None``.
    """
    if isinstance(geometry, EllipticSleigh):
        s = np.linspace(0.0, 2.0 * np.pi, samples)
        major, minor = geometry.semi_axes
        local = np.stack([major * np.cos(s), minor * np.sin(s)], axis=1)
        return to_space(local, geometry.orientation, *geometry.center)
    boundary = getattr(getattr(geometry, "shape", None), "boundary", None)
    return _boundary_points(boundary(), samples) if callable(boundary) else None


def _boundary_points(boundary, samples: int) -> np.ndarray | None:
    """Points of a ``SmoothBoundary`` (``evaluate(t)``, t in [0, 2 pi]) or ``PiecewiseBoundary`` (segments)."""
    if hasattr(boundary, "evaluate"):
        z = boundary.evaluate(np.linspace(0.0, 2.0 * np.pi, samples))[0]
    elif hasattr(boundary, "segments"):
        per_segment = max(2, samples // len(boundary.segments))
        z = np.concatenate([segment(np.linspace(0.0, 1.0, per_segment))[0] for segment in boundary.segments])
        z = np.append(z, z[0])
    else:
        return None
    return np.stack([np.real(z), np.imag(z)], axis=1)


def body_size(geometry) -> float:
    """A length scale of the body: the farthest outline point from P, else the distance to the centre of
    mass, else 1."""
    outline = body_outline(geometry)
    if outline is not None:
        return float(np.max(np.hypot(outline[:, 0], outline[:, 1])))
    com = getattr(geometry, "center_of_mass", None)
    return float(np.hypot(*com)) if com is not None and np.hypot(*com) > 0 else 1.0


def blade_points(length: float) -> np.ndarray:
    """Body coordinates of the blade: a segment of ``length`` along E1 centred at P."""
    return np.array([[-0.5 * length, 0.0], [0.5 * length, 0.0]])


def draw_limit_circles(ax, asymptotics) -> list:
    """Draw the past and future limit circles of the contact point, their centres and the distance.

    Returns the two :class:`matplotlib.patches.Circle` patches (gids ``limit-circle-past`` and
    ``limit-circle-future``), or an empty list when the limits are not circles (``Z = 0``, or no
    initial data).
    """
    from matplotlib.patches import Circle

    if asymptotics is None or asymptotics.limit_centers is None or asymptotics.radius is None:
        return []
    circles = []
    for centre, colour, name in zip(asymptotics.limit_centers, (PAST_COLOR, FUTURE_COLOR), ("past", "future"),
                                    strict=True):
        circle = Circle(centre, asymptotics.radius, fill=False, linestyle="--", linewidth=1.4, color=colour, zorder=3,
                        label=f"limit circle ({name})", gid=f"limit-circle-{name}")
        ax.add_patch(circle)
        ax.plot(*centre, marker="+", markersize=10, color=colour, gid=f"limit-center-{name}")
        circles.append(circle)
    (x0, y0), (x1, y1) = asymptotics.limit_centers
    ax.plot([x0, x1], [y0, y1], linestyle=":", color="black", linewidth=1.0, gid="center-distance")
    ax.annotate(f"d = {asymptotics.center_distance:.4g}", xy=(0.5 * (x0 + x1), 0.5 * (y0 + y1)),
                xytext=(6, 6), textcoords="offset points", fontsize=9)
    return circles


def draw_body(ax, geometry, phi: float, x: float, y: float, *, blade_length: float, alpha: float = 1.0):
    """Draw the body outline (if known), the blade and the centre of mass at ``(phi, x, y)``.

    Returns the list of artists ``[outline or None, blade, centre of mass or None]``, so that an
    animation can update them with :func:`update_body`.
    """
    outline = blade = com = None
    points = body_outline(geometry)
    if points is not None:
        (outline,) = ax.plot(*to_space(points, phi, x, y).T, color=BODY_COLOR, linewidth=1.0, alpha=alpha)
    (blade,) = ax.plot(*to_space(blade_points(blade_length), phi, x, y).T, color="black", linewidth=2.5,
                       alpha=alpha, solid_capstyle="butt")
    if geometry is not None:
        (com,) = ax.plot(*to_space([geometry.center_of_mass], phi, x, y).T, marker="o", markersize=4,
                         color="black", alpha=alpha, linestyle="none")
    return [outline, blade, com]


def update_body(artists, geometry, phi: float, x: float, y: float, *, blade_length: float) -> None:
    """Move the artists returned by :func:`draw_body` to the configuration ``(phi, x, y)``."""
    outline, blade, com = artists
    if outline is not None:
        outline.set_data(*to_space(body_outline(geometry), phi, x, y).T)
    blade.set_data(*to_space(blade_points(blade_length), phi, x, y).T)
    if com is not None:
        com.set_data(*to_space([geometry.center_of_mass], phi, x, y).T)


def sample_indices(count: int, samples: int) -> np.ndarray:
    """``count`` indices spread evenly over ``range(samples)`` (all of them if there are fewer)."""
    return np.unique(np.linspace(0, samples - 1, min(count, samples)).round().astype(int))
