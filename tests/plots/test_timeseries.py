import numpy as np

from hydrosleigh.plots import timeseries_figure
from hydrosleigh.plots.timeseries import PANELS


def test_five_panels_with_the_trajectory_data(motion, sleigh, lines_by_gid):
    trajectory, _ = motion
    numeric = sleigh.trajectory(0.3, -1.0, trajectory.t, method="numeric")
    figure = timeseries_figure(trajectory, numeric)
    assert len(figure.axes) == len(PANELS) == 5
    expected = {"omega": trajectory.omega, "v1": trajectory.v1, "phi": trajectory.phi,
                "energy": trajectory.energy, "constraint_residual": trajectory.constraint_residual[:, 0]}
    for ax, (name, _) in zip(figure.axes, PANELS, strict=True):
        (line,) = lines_by_gid(figure, f"series-{name}")
        assert line.axes is ax
        np.testing.assert_array_equal(line.get_xdata(), trajectory.t)
        np.testing.assert_array_equal(line.get_ydata(), expected[name])
        (reference,) = lines_by_gid(figure, f"reference-{name}")
        assert reference.axes is ax
    (reference,) = lines_by_gid(figure, "reference-constraint_residual")
    np.testing.assert_array_equal(reference.get_ydata(), numeric.constraint_residual[:, 0])


def test_without_reference(motion, lines_by_gid, tmp_path):
    trajectory, _ = motion
    figure = timeseries_figure(trajectory, path=tmp_path / "ts.pdf")
    assert lines_by_gid(figure, "reference-omega") == []
    assert (tmp_path / "ts.pdf").read_bytes().startswith(b"%PDF")
