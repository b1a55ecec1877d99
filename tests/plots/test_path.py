import numpy as np
import pytest
from PIL import Image

import hydrosleigh as hs
from hydrosleigh.plots import path_figure, save_trajectory_png
from hydrosleigh.plots._draw import BODY_COLOR, body_outline
from hydrosleigh.plots.path import TRANSITION_WINDOW, outline_indices


def test_contact_path_equals_the_trajectory(motion, body, lines_by_gid):
    trajectory, asymptotics = motion
    figure = path_figure(trajectory, asymptotics, body)
    assert len(figure.axes) == 1
    (line,) = lines_by_gid(figure, "contact-path")
    np.testing.assert_array_equal(line.get_xdata(), trajectory.x)
    np.testing.assert_array_equal(line.get_ydata(), trajectory.y)


def test_limit_circles_have_the_computed_radius_and_centres(motion, body, patches_by_gid, lines_by_gid):
    trajectory, asymptotics = motion
    figure = path_figure(trajectory, asymptotics, body)
    for name, centre in zip(("past", "future"), asymptotics.limit_centers, strict=True):
        (circle,) = patches_by_gid(figure, f"limit-circle-{name}")
        assert circle.radius == asymptotics.radius
        np.testing.assert_array_equal(circle.center, centre)
        (marker,) = lines_by_gid(figure, f"limit-center-{name}")
        np.testing.assert_array_equal(marker.get_xydata()[0], centre)
    assert f"d = {asymptotics.center_distance:.4g}" in [text.get_text() for text in figure.axes[0].texts]


def test_drawn_circles_are_where_the_motion_ends_up(sleigh, body, patches_by_gid):
    # independent of the figure code: far from the transition P runs on the drawn circles
    omega0, v10 = 0.3, -1.0
    sol = sleigh.solution(omega0, v10)
    t = sol.time_shift + np.array([-30.0, -25.0, 0.0, 25.0, 30.0]) / sol.A
    numeric = sleigh.trajectory(omega0, v10, t, method="numeric")
    figure = path_figure(numeric, sleigh.asymptotics(omega0, v10), body)
    for name, index in (("past", [0, 1]), ("future", [3, 4])):
        (circle,) = patches_by_gid(figure, f"limit-circle-{name}")
        distance = np.hypot(numeric.x[index] - circle.center[0], numeric.y[index] - circle.center[1])
        np.testing.assert_allclose(distance, circle.radius, rtol=1e-6)


def test_body_outlines_at_intervals_during_the_transition(motion, body):
    trajectory, asymptotics = motion
    figure = path_figure(trajectory, asymptotics, body, outlines=5)
    outlines = [line for line in figure.axes[0].get_lines() if line.get_color() == BODY_COLOR]
    assert len(outlines) == 5
    indices = outline_indices(trajectory, asymptotics, 5)
    phase = asymptotics.A * (trajectory.t[indices] - asymptotics.time_shift)
    assert np.all(np.abs(phase) <= TRANSITION_WINDOW) and len(set(indices)) == 5
    # each outline is the ellipse moved rigidly: from P its nearest and farthest points are B and A away
    for line, index in zip(outlines, indices, strict=True):
        distances = np.hypot(line.get_xdata() - trajectory.x[index], line.get_ydata() - trajectory.y[index])
        np.testing.assert_allclose([distances.min(), distances.max()], [body.semi_axes[1], body.semi_axes[0]],
                                   rtol=1e-3)
    figure = path_figure(trajectory, asymptotics, body, outlines=[0, 10, 20])
    assert len([line for line in figure.axes[0].get_lines() if line.get_color() == BODY_COLOR]) == 3
    # without a transition: evenly over the whole trajectory
    np.testing.assert_array_equal(outline_indices(trajectory, None, 3), [0, 120, 239])


def test_no_circles_without_initial_data_or_for_classical_sleighs(motion, patches_by_gid):
    trajectory, _ = motion
    figure = path_figure(trajectory)
    assert patches_by_gid(figure, "limit-circle-future") == []
    classical = hs.PlanarSleigh(hs.PlanarInertia(J=2.25, L1=1.0, L2=0.0, M=1.0, N=1.0, Z=0.0))
    t = np.linspace(-10.0, 10.0, 50)
    figure = path_figure(classical.trajectory(1.0, 0.0, t), classical.asymptotics(1.0, 0.0))
    assert patches_by_gid(figure, "limit-circle-future") == []


def test_save_trajectory_png(motion, tmp_path):
    trajectory, asymptotics = motion
    target = tmp_path / "trajectory.png"
    target.write_bytes(b"old")
    assert save_trajectory_png(trajectory, asymptotics, target) == target
    with Image.open(target) as image:
        assert image.format == "PNG" and image.size[0] > 100
    assert sorted(p.name for p in tmp_path.iterdir()) == ["trajectory.png"]  # no temporary left


def test_outline_of_a_rigid_sleigh_with_a_planar_shape(lines_by_gid):
    shapes = pytest.importorskip("hydrosleigh.shapes")
    square = shapes.Polygon(vertices=[(-0.5, -0.5), (1.0, -0.5), (1.0, 0.5), (-0.5, 0.5)])
    body = hs.RigidSleigh(mass=2.0, inertia=0.4, center_of_mass=(0.2, 0.1), shape=square, density=0.0)
    outline = body_outline(body)
    assert outline.min(axis=0).tolist() == [-0.5, -0.5] and outline.max(axis=0).tolist() == [1.0, 0.5]
    np.testing.assert_array_equal(outline[0], outline[-1])  # closed
    disc = hs.RigidSleigh(mass=2.0, inertia=0.4, shape=shapes.Circle(radius=0.5, center=(0.3, 0.0)), density=0.0)
    np.testing.assert_allclose(np.hypot(*(body_outline(disc) - [0.3, 0.0]).T), 0.5, rtol=1e-12)
    assert body_outline(hs.RigidSleigh(mass=1.0, inertia=1.0)) is None
    sleigh = hs.PlanarSleigh(body.total_inertia())
    t = np.linspace(-3.0, 3.0, 40)
    figure = path_figure(sleigh.trajectory(1.0, 0.0, t), sleigh.asymptotics(1.0, 0.0), body, outlines=3)
    assert len([line for line in figure.axes[0].get_lines() if line.get_color() == BODY_COLOR]) == 3
