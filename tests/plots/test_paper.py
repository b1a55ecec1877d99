import numpy as np
import pytest
from PIL import Image

from hydrosleigh.errors import HydrosleighError
from hydrosleigh.plots import write_paper_figures
from hydrosleigh.plots.paper import FIG2_SLEIGH, fig2_motion


def test_writes_the_figures_and_captions_only(tmp_path):
    keep = tmp_path / "notes.txt"
    keep.write_text("mine")
    figures = write_paper_figures(tmp_path, "png")
    names = [figure.name for figure in figures]
    assert names == ["fig1a_sleigh.png", "fig1b_sleigh.png", "fig2a_phase_portrait.png", "fig2b_path.png",
                     "fig3a_classical.png", "fig3b_classical.png", "fig3c_classical.png"]
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(names + ["captions.txt", "notes.txt"])
    assert keep.read_text() == "mine"
    for name in names:
        with Image.open(tmp_path / name) as image:
            assert image.format == "PNG"
    captions = (tmp_path / "captions.txt").read_text()
    for name in names:
        assert name in captions
    for text in ("I = 1.25", "I = 8", "I = 24", "= 1.5 pi", "= 3 pi", "= 5 pi", "semi-axes (A, B) = (1.0, 0.5)"):
        assert text in captions


def test_fig2_parameters_match_the_papers_assumptions():
    sleigh, trajectory, asymptotics = fig2_motion(300)
    assert sleigh.inertia.L1 > 0 and sleigh.inertia.Z > 0  # Fig. 2a: L1, Z > 0
    assert asymptotics.regime == "transition"
    assert asymptotics.limit_rotation != asymptotics.past_rotation  # opposite directions (Fig. 2b)
    assert FIG2_SLEIGH.center == (0.0, 0.0)
    assert np.all(np.diff(trajectory.t) > 0)


def test_bad_format(tmp_path):
    with pytest.raises(HydrosleighError, match="format"):
        write_paper_figures(tmp_path, "jpg")
    assert list(tmp_path.iterdir()) == []
