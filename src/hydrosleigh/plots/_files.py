"""Atomic file output for figures and animations (text and bytes: :mod:`hydrosleigh._atomic`)."""

from __future__ import annotations

import io
from pathlib import Path

from ..io.atomic import atomic_write_bytes


def figure_bytes(figure, format: str = "png", dpi: float | None = None) -> bytes:
    """The figure rendered in ``format`` (``png``, ``svg``, ``pdf``...)."""
    buffer = io.BytesIO()
    figure.savefig(buffer, format=format, **({} if dpi is None else {"dpi": dpi}))
    return buffer.getvalue()


def save_figure(figure, path, *, format: str | None = None, dpi: float | None = None) -> Path:
    """Save a matplotlib ``figure`` to ``path`` atomically and return the path.

    Parameters
    ----------
    figure : matplotlib.figure.Figure
    path : str or os.PathLike
    format : str, optional
        ``"png"``, ``"svg"``, ``"pdf"``...; by default from the suffix of ``path`` (PNG without one).
    dpi : float, optional
        Resolution of raster output (matplotlib's default when omitted).
    """
    return atomic_write_bytes(path, figure_bytes(figure, format or Path(path).suffix.lstrip(".") or "png", dpi))


def save_if_asked(figure, path):
    """Save ``figure`` to ``path`` (atomically) unless ``path`` is ``None``; return the figure."""
    if path is not None:
        save_figure(figure, path)
    return figure
