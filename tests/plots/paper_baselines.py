"""Baselines of the reference paper's figures: the plotted data of every named artist and a coarse image.

Regenerate after an intended change of a figure with
``PYTHONPATH=src python tests/plots/paper_baselines.py`` (and look at the figures before committing).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

BASELINE = Path(__file__).with_name("baselines") / "paper_figures.npz"
POINTS = 60  # samples kept of each line
IMAGE_DPI = 20
BLOCK = 4  # pixels averaged into one baseline pixel


def paper_figures() -> dict:
    """The figures of ``hydrosleigh figures``, by name, drawn in memory."""
    from hydrosleigh import PlanarSleigh
    from hydrosleigh.plots import classical_figure, path_figure, phase_portrait, sleigh_diagram
    from hydrosleigh.plots.classical import FIG3_CASES
    from hydrosleigh.plots.paper import FIG1B_SLEIGH, FIG2_SLEIGH, fig2_motion

    _, trajectory, asymptotics = fig2_motion()
    figures = {
        "fig1a": sleigh_diagram(FIG2_SLEIGH),
        "fig1b": sleigh_diagram(FIG1B_SLEIGH),
        "fig2a": phase_portrait(PlanarSleigh(FIG2_SLEIGH.total_inertia())),
        "fig2b": path_figure(trajectory, asymptotics, FIG2_SLEIGH),
    }
    figures.update({f"fig3{letter}": classical_figure(case) for letter, case in zip("abc", FIG3_CASES, strict=True)})
    return figures


def figure_data(name: str, figure) -> dict[str, np.ndarray]:
    """``{key: array}``: every line with a gid (downsampled) and every circle patch (centre, radius)."""
    data = {}
    for a, ax in enumerate(figure.axes):
        counts: dict[str, int] = {}
        for line in ax.get_lines():
            gid = line.get_gid()
            if not gid:
                continue
            xy = np.asarray(line.get_xydata(), dtype=np.float64)
            keep = np.unique(np.linspace(0, len(xy) - 1, min(POINTS, len(xy))).round().astype(int))
            counts[gid] = counts.get(gid, 0) + 1
            data[f"{name}/{a}/{gid}/{counts[gid]}"] = xy[keep]
        for patch in ax.patches:
            if patch.get_gid() and hasattr(patch, "radius"):
                data[f"{name}/{a}/{patch.get_gid()}"] = np.array([*patch.center, patch.radius])
    return data


def coarse_image(figure) -> np.ndarray:
    """The figure in grey levels 0..1 at ``IMAGE_DPI``, averaged over ``BLOCK x BLOCK`` pixels."""
    figure.set_dpi(IMAGE_DPI)
    figure.canvas.draw()
    grey = np.asarray(figure.canvas.buffer_rgba())[..., :3].mean(axis=2) / 255.0
    h, w = (grey.shape[0] // BLOCK) * BLOCK, (grey.shape[1] // BLOCK) * BLOCK
    return grey[:h, :w].reshape(h // BLOCK, BLOCK, w // BLOCK, BLOCK).mean(axis=(1, 3))


def current() -> dict[str, np.ndarray]:
    stored = {}
    for name, figure in paper_figures().items():
        stored.update(figure_data(name, figure))
        stored[f"{name}/image"] = coarse_image(figure)
    return stored


if __name__ == "__main__":
    BASELINE.parent.mkdir(exist_ok=True)
    np.savez_compressed(BASELINE, **current())
    print(f"wrote {BASELINE}")
