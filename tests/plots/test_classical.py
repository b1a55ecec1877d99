import numpy as np
import pytest

from hydrosleigh.plots import FIG3_CASES, classical_sleighs
from hydrosleigh.plots.classical import classical_motion


@pytest.mark.parametrize(("case", "window"), list(zip(FIG3_CASES, [(0, 2), (2, 4), (4, 6)], strict=True)))
def test_fig3_turning_angles_lie_in_their_windows(case, window):
    # the paper's formula in the absence of fluid, independent of the library's c1
    m, inertia, a = case.mass, case.inertia, case.a
    expected = np.pi * np.sqrt(m * (inertia + m * a**2)) / (m * a)
    angle = case.sleigh().asymptotics(case.omega0, case.v10).turning_angle
    np.testing.assert_allclose(angle, expected, rtol=1e-12)
    assert window[0] * np.pi < angle < window[1] * np.pi
    assert case.omega0 > 0.0  # Fig. 3: omega > 0, the sleigh turns counterclockwise


@pytest.mark.parametrize("case", FIG3_CASES)
def test_heading_turns_by_the_turning_angle_numerically(case):
    sleigh = case.sleigh()
    sol = sleigh.solution(case.omega0, case.v10)
    t = sol.time_shift + np.array([-30.0, 30.0]) / sol.A
    numeric = sleigh.trajectory(case.omega0, case.v10, t, method="numeric")
    turned = numeric.phi[-1] - numeric.phi[0]
    np.testing.assert_allclose(turned, sleigh.asymptotics(case.omega0, case.v10).turning_angle, rtol=1e-8)


def test_three_panels_with_the_paths_and_limit_lines(lines_by_gid):
    figure = classical_sleighs()
    assert len(figure.axes) == 3
    paths = lines_by_gid(figure, "contact-path")
    assert len(paths) == 3
    for ax, path, case in zip(figure.axes, paths, FIG3_CASES, strict=True):
        assert path.axes is ax
        _, trajectory, _ = classical_motion(case)
        np.testing.assert_array_equal(path.get_xdata(), trajectory.x)
        np.testing.assert_array_equal(path.get_ydata(), trajectory.y)
        # the dashed limit line of the future continues the path along the final heading
        (future,) = [line for line in ax.get_lines() if line.get_gid() == "limit-line-future"]
        start, end = future.get_xydata()
        direction = (end - start) / np.linalg.norm(end - start)
        heading = np.array([np.cos(trajectory.phi[-1]), np.sin(trajectory.phi[-1])])
        np.testing.assert_allclose(abs(direction @ heading), 1.0, rtol=1e-12)
        np.testing.assert_allclose(start, [trajectory.x[-1], trajectory.y[-1]])
        assert "\\Delta\\phi" in ax.get_title()
