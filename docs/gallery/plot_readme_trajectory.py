"""
The README's picture: ``hydrosleigh simulate``
==============================================

``hydrosleigh simulate`` with no scenario runs the built-in example (an elliptic sleigh with semi-axes
(2, 1), blade angle 0.6) and writes this picture as ``hydrosleigh-out/trajectory.png``, next to the
trajectory table and a summary. The same from the library:
"""

from hydrosleigh.io import load_scenario
from hydrosleigh.plots import path_figure

scenario = load_scenario()  # the built-in example
trajectory = scenario.trajectory()
figure = path_figure(trajectory, scenario.asymptotics(), scenario.geometry)
