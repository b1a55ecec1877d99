"""Type-checked by mypy in .ci/run (not a test module): the public API used as the README and the guides
use it, so that the annotations of the public constructors and functions are checked at their call sites."""

from __future__ import annotations

import numpy as np

import hydrosleigh as hs
from hydrosleigh import batch, shapes
from hydrosleigh.plots import path_figure, phase_portrait


def readme_example() -> float:
    body = hs.EllipticSleigh(semi_axes=(2.0, 1.0), mass=3.0, inertia=1.5, center_of_mass=(0.5, 0.3),
                             blade_angle=0.6, center=(0.0, 0.0), density=1.0)
    inertia: hs.PlanarInertia = body.total_inertia()
    sleigh = hs.PlanarSleigh(inertia)
    t = np.linspace(-40.0, 40.0, 1001)
    trajectory = sleigh.trajectory(0.3, -1.0, t)
    asymptotics = sleigh.asymptotics(0.3, -1.0)
    path_figure(trajectory, asymptotics, body)
    phase_portrait(sleigh)
    six = np.diag([1.0, 2.0, 2.5, 4.0, 4.0, 4.0]) + hs.added_inertia(shapes.Ellipsoid((2.0, 1.0, 0.5))).matrix
    system = hs.EPSSystem("se3", six, constraints=(np.array([0.0, 0.0, 0.0, 0.0, 1.0, 0.0]),))
    run = system.simulate(np.array([0.1, 0.2, 0.3, 1.0, 0.0, 0.2]), np.linspace(0.0, 1.0, 11))
    data = batch.asymptotics(np.array([inertia.matrix]))
    return float(run.energy_drift) + float(np.sum(data["radius"])) + float(trajectory.x[-1])
