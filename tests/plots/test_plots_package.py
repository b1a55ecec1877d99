import subprocess
import sys

import pytest


def test_importing_the_package_does_not_import_matplotlib():
    code = "import sys, hydrosleigh, hydrosleigh.plots, hydrosleigh.report; print('matplotlib' in sys.modules)"
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert result.stdout.strip() == "False"


def test_figures_do_not_use_pyplot():
    code = ("import sys; import hydrosleigh as hs; from hydrosleigh.plots import phase_portrait; "
            "from hydrosleigh.plots.paper import FIG2_SLEIGH as b; "
            "f = phase_portrait(hs.PlanarSleigh(b.total_inertia())); "
            "print(type(f.canvas).__name__, 'matplotlib.pyplot' in sys.modules)")
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert result.stdout.split() == ["FigureCanvasAgg", "False"]


@pytest.mark.parametrize("name", ["phase_portrait", "path_figure", "timeseries_figure", "classical_sleighs",
                                  "sleigh_diagram", "animate", "save_trajectory_png", "write_paper_figures"])
def test_public_names(name):
    import hydrosleigh.plots as plots

    assert callable(getattr(plots, name))
    assert getattr(plots, name).__doc__
