"""Figures and animations of the planar sleigh (matplotlib, imported lazily).

Importing this package does not import matplotlib: each function imports it when called. Figures are
:class:`matplotlib.figure.Figure` objects with an Agg canvas of their own; pyplot is never used, so no GUI
backend or display is needed and nothing is registered globally. Every function takes library objects
(:class:`~hydrosleigh.PlanarSleigh`, :class:`~hydrosleigh.Trajectory`, ``Asymptotics``, the geometry)
and returns the figure; a file is written only when a ``path`` is given, atomically.

- :func:`phase_portrait`: the reduced phase portrait (the reference paper's Fig. 2a);
- :func:`path_figure`: the path of the contact point with the body and the limit circles (Fig. 2b);
- :func:`classical_sleighs`, :func:`classical_figure`: classical sleighs, Z = 0 (Fig. 3a-c);
- :func:`sleigh_diagram`: the elliptic sleigh in its body frame (Fig. 1);
- :func:`timeseries_figure`: omega, v1, phi, energy and the constraint residual against time;
- :func:`animate`: a GIF (Pillow) or MP4 (ffmpeg) of the moving body;
- :func:`save_trajectory_png`: the picture of ``hydrosleigh simulate``;
- :func:`write_paper_figures`: all the paper's figures and a captions file.
"""

from .animation import animate
from .body import sleigh_diagram
from .classical import FIG3_CASES, ClassicalCase, classical_figure, classical_sleighs
from .paper import write_paper_figures
from .path import path_figure, save_trajectory_png
from .phase import phase_portrait
from .timeseries import timeseries_figure

__all__ = [
    "FIG3_CASES",
    "ClassicalCase",
    "animate",
    "classical_figure",
    "classical_sleighs",
    "path_figure",
    "phase_portrait",
    "save_trajectory_png",
    "sleigh_diagram",
    "timeseries_figure",
    "write_paper_figures",
]
