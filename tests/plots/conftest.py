import numpy as np
import pytest

import hydrosleigh as hs
from hydrosleigh.plots.paper import FIG2_INITIAL, FIG2_SLEIGH


@pytest.fixture(scope="session")
def body():
    return FIG2_SLEIGH


@pytest.fixture(scope="session")
def sleigh(body):
    return hs.PlanarSleigh(body.total_inertia())


@pytest.fixture(scope="session")
def motion(sleigh):
    """A short exact trajectory spanning the transition and its asymptotic data."""
    sol = sleigh.solution(*FIG2_INITIAL)
    t = sol.time_shift + np.linspace(-8.0, 8.0, 240) / sol.A
    return sleigh.trajectory(*FIG2_INITIAL, t), sleigh.asymptotics(*FIG2_INITIAL)


def _lines_by_gid(figure, gid):
    return [line for ax in figure.axes for line in ax.get_lines() if line.get_gid() == gid]


def _patches_by_gid(figure, gid):
    return [patch for ax in figure.axes for patch in ax.patches if patch.get_gid() == gid]


@pytest.fixture
def lines_by_gid():
    """``lines_by_gid(figure, gid)``: the Line2D artists of a figure with that gid."""
    return _lines_by_gid


@pytest.fixture
def patches_by_gid():
    """``patches_by_gid(figure, gid)``: the patches of a figure with that gid."""
    return _patches_by_gid
