"""The circulation figures draw what they claim (gids), from the exact motion, and save atomically."""

import numpy as np
import pytest

pytest.importorskip("matplotlib")

from hydrosleigh import PlanarInertia  # noqa: E402
from hydrosleigh.models.circulation import CirculationSleigh  # noqa: E402
from hydrosleigh.plots.circulation import (  # noqa: E402
    circulation_paths_figure,
    circulation_phase_portrait,
    example_circulation_sleighs,
)


def gids(figure):
    return {artist.get_gid() for ax in figure.axes for artist in ax.get_children() if artist.get_gid()}


def test_phase_portrait_has_the_shifted_line_and_the_critical_orbit(tmp_path):
    sleigh = CirculationSleigh(PlanarInertia(J=2.0, L1=0.6, L2=0.2, M=3.0, N=4.0, Z=0.5), circulation=1.0,
                               conformal_center=(0.5, 0.0))
    figure = circulation_phase_portrait(sleigh, path=tmp_path / "phase.png")
    assert {"shifted-line", "tangent-point", "critical-orbit", "orbit-0.25", "orbit-3"} <= gids(figure)
    assert (tmp_path / "phase.png").stat().st_size > 1000
    # the critical orbit lies on the critical energy level
    line = next(a for a in figure.axes[0].get_lines() if a.get_gid() == "critical-orbit")
    omega, v1 = line.get_data()
    assert np.allclose(sleigh.energy(omega, v1), sleigh.critical_energy, rtol=1e-10)


def test_paths_figure_shows_rosette_drift_and_unequal_circles(tmp_path):
    cases = example_circulation_sleighs()
    assert [sleigh.motion(*state) for sleigh, state in cases.values()] == ["periodic", "periodic", "asymptotic"]
    figure = circulation_paths_figure(cases, samples=600, path=tmp_path / "paths.svg")
    expected = {"path-rosette", "drift-center", "path-drift", "drift-velocity", "past-circle", "future-circle"}
    assert expected <= gids(figure)
    data = cases["asymptotic"][0].asymptotics(*cases["asymptotic"][1])
    assert data.past_radius != pytest.approx(data.future_radius, rel=1e-3)
    assert (tmp_path / "paths.svg").read_text().startswith("<?xml")


def test_figures_command_writes_the_circulation_figures(tmp_path, monkeypatch, capsys):
    import hydrosleigh.plots as plots
    from hydrosleigh.cli import main

    monkeypatch.setattr(plots, "write_paper_figures", lambda out, fmt: [])  # only the new ones here
    assert main(["figures", "--out", str(tmp_path), "--format", "svg", "--circulation"]) == 0
    assert {p.name for p in tmp_path.iterdir()} >= {"circulation_phase.svg", "circulation_paths.svg"}
    assert "circulation_paths.svg" in capsys.readouterr().out
