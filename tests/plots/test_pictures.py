"""What the corrected pictures draw (issue 15): true limit lines of Fig. 3, the senses of motion on the limit
circles, circles visible beside the path, the distance label clear of the path, the centre of mass on the
body, and a phase portrait whose every curve is explained. Each check is against an independent
computation (the EPS engine) or the rendered figure."""

import numpy as np
import pytest

from hydrosleigh.plots import FIG3_CASES, classical_figure, path_figure, phase_portrait, sleigh_diagram
from hydrosleigh.plots._draw import FUTURE_COLOR, PAST_COLOR, rotation_sign
from hydrosleigh.plots.animation import animation_figure
from hydrosleigh.plots.classical import limit_headings
from hydrosleigh.plots.paper import FIG1B_SLEIGH, FIG2_SLEIGH, fig2_motion
from hydrosleigh.plots.phase import arc, portrait_states


def _cross(a, b) -> float:
    return float(a[0] * b[1] - a[1] * b[0])


def _annotations(ax, gid):
    return [text for text in ax.texts if text.get_gid() == gid]


def _direction(arrow):
    vector = np.asarray(arrow.xy) - np.asarray(arrow.xyann)
    return vector / np.linalg.norm(vector)


def _far_motion(case, span=25.0):
    """The EPS engine's positions and velocities of P at T = -span, -span + 1e-3, span - 1e-3, span."""
    sleigh = case.sleigh()
    sol = sleigh.solution(case.omega0, case.v10)
    T = np.array([-span, -span + 1e-3, span - 1e-3, span])
    run = sleigh.trajectory(case.omega0, case.v10, sol.time_shift + T / sol.A, method="numeric")
    xy = np.column_stack([run.x, run.y])
    return xy[[0, 3]], np.array([xy[1] - xy[0], xy[3] - xy[2]]), run.phi[[0, 3]]


@pytest.mark.parametrize("case", FIG3_CASES, ids=["1.5pi", "3pi", "5pi"])
def test_fig3_limit_lines_are_the_asymptotes(case):
    figure = classical_figure(case)
    ax = figure.axes[0]
    positions, velocities, phis = _far_motion(case)
    angle = case.sleigh().asymptotics(case.omega0, case.v10).turning_angle  # sigma c1 pi, closed form
    directions = []
    for k, name in enumerate(("past", "future")):
        (line,) = [line for line in ax.get_lines() if line.get_gid() == f"limit-line-{name}"]
        start, end = line.get_xydata()
        direction = (end - start) / np.linalg.norm(end - start)
        directions.append(direction)
        # parallel to the numerically integrated heading far from the transition (sech 25 = 3e-11)
        heading = np.array([np.cos(phis[k]), np.sin(phis[k])])
        assert abs(abs(direction @ heading) - 1.0) < 1e-12
        # and through the numerically integrated position: a tangent at the cut misses it by far
        normal = np.array([-direction[1], direction[0]])
        scale = np.ptp(line.get_xydata()) + 1.0
        assert abs((positions[k] - start) @ normal) < 1e-6 * scale
        # the arrow on the line points the way P moves there
        (arrow,) = _annotations(ax, f"limit-arrow-{name}")
        np.testing.assert_allclose(_direction(arrow), velocities[k] / np.linalg.norm(velocities[k]), atol=1e-6)
        assert abs((np.asarray(arrow.xy) - start) @ normal) < 1e-9 * scale
    # the heading turns by the closed-form turning angle between the lines (the old tangents were 10-35 deg off)
    sol = case.sleigh().solution(case.omega0, case.v10)
    past, future = limit_headings(sol)
    np.testing.assert_allclose(future - past, angle, rtol=1e-12)
    rotated = np.array([np.cos(past + angle), np.sin(past + angle)])
    assert abs(abs(rotated @ directions[1]) - 1.0) < 1e-12
    assert f"{angle / np.pi:.3g}" in ax.get_title()


def _fig2():
    sleigh, trajectory, asymptotics = fig2_motion(600)
    return sleigh, trajectory, asymptotics, path_figure(trajectory, asymptotics, FIG2_SLEIGH)


def test_arrows_give_the_sense_of_motion_on_each_limit_circle():
    sleigh, _, asymptotics, figure = _fig2()
    ax = figure.axes[0]
    sol = sleigh.solution(0.3, -1.0)
    T = np.array([-30.0, -30.0 + 1e-3, 30.0 - 1e-3, 30.0])
    run = sleigh.trajectory(0.3, -1.0, sol.time_shift + T / sol.A, method="numeric")
    xy = np.column_stack([run.x, run.y])
    for k, (name, pair) in enumerate((("past", (0, 1)), ("future", (2, 3)))):
        centre = np.asarray(asymptotics.limit_centers[k])
        velocity = xy[pair[1]] - xy[pair[0]]
        numeric_sense = np.sign(_cross(xy[pair[0]] - centre, velocity))  # independent of the library's names
        arrows = _annotations(ax, f"limit-arrow-{name}")
        assert len(arrows) >= 1
        for arrow in arrows:
            for point in (arrow.xy, arrow.xyann):
                np.testing.assert_allclose(np.hypot(*(np.asarray(point) - centre)), asymptotics.radius, rtol=1e-12)
            assert np.sign(_cross(np.asarray(arrow.xyann) - centre, _direction(arrow))) == numeric_sense
    assert rotation_sign(asymptotics.past_rotation) == -rotation_sign(asymptotics.limit_rotation) != 0.0


def _pixels(figure, dpi=100):
    figure.set_dpi(dpi)
    figure.canvas.draw()
    return np.asarray(figure.canvas.buffer_rgba())[..., :3].astype(float) / 255.0


def test_limit_circles_show_beside_the_path():
    _, _, asymptotics, figure = _fig2()
    ax = figure.axes[0]
    (path,) = [line for line in ax.get_lines() if line.get_gid() == "contact-path"]
    image = _pixels(figure)
    height = image.shape[0]
    for name, colour in (("past", PAST_COLOR), ("future", FUTURE_COLOR)):
        (circle,) = [patch for patch in ax.patches if patch.get_gid() == f"limit-circle-{name}"]
        assert circle.get_zorder() < path.get_zorder() and circle.get_linewidth() >= 4 * path.get_linewidth()
        # just outside the path's line, the band's colour shows all round the circle
        s = np.linspace(0.0, 2.0 * np.pi, 90, endpoint=False)
        ring = np.column_stack([np.cos(s), np.sin(s)])
        centre = ax.transData.transform(circle.center)
        radius = ax.transData.transform(np.add(circle.center, (circle.radius, 0.0)))[0] - centre[0]
        offset = figure.dpi / 72.0 * (path.get_linewidth() / 2.0 + circle.get_linewidth() / 4.0)
        hits = 0
        for sign in (1.0, -1.0):
            for x, y in centre + (radius + sign * offset) * ring:
                r, g, b = image[int(round(height - y)), int(round(x))]
                hits += (r > g + 0.05) if colour == PAST_COLOR else (g > r + 0.05)
        assert hits >= 0.7 * 2 * len(s), (name, hits)


def _label_is_clear(figure, path_xy):
    from matplotlib.path import Path

    ax = figure.axes[0]
    figure.canvas.draw()
    renderer = figure.canvas.get_renderer()
    (label,) = [text for text in ax.texts if text.get_gid() == "center-distance-label"]
    extent = label.get_window_extent(renderer)
    assert not Path(ax.transData.transform(path_xy)).intersects_bbox(extent, filled=False)
    box = ax.get_window_extent(renderer)
    assert box.x0 <= extent.x0 and extent.x1 <= box.x1 and box.y0 <= extent.y0 and extent.y1 <= box.y1
    return label


def test_distance_label_is_off_the_path(motion, body):
    _, trajectory, asymptotics, figure = _fig2()
    label = _label_is_clear(figure, np.column_stack([trajectory.x, trajectory.y]))
    assert label.get_text() == f"d = {asymptotics.center_distance:.4g}"
    trajectory, asymptotics = motion
    figure, *_ = animation_figure(trajectory, asymptotics, body)
    _label_is_clear(figure, np.column_stack([trajectory.x, trajectory.y]))


def _inside(outline_xy, point):
    from matplotlib.path import Path

    return Path(outline_xy).contains_point(point)


def test_centre_of_mass_dot_is_on_the_body():
    for geometry in (FIG2_SLEIGH, FIG1B_SLEIGH):
        ax = sleigh_diagram(geometry).axes[0]
        (outline,) = [line for line in ax.get_lines() if line.get_gid() == "body-outline"]
        (dot,) = [line for line in ax.get_lines() if line.get_label() == "centre of mass"]
        assert _inside(outline.get_xydata(), dot.get_xydata()[0])
    ax = _fig2()[3].axes[0]
    copies = [line for line in ax.get_lines() if line.get_gid() == "body-copy"]
    dots = [line for line in ax.get_lines() if line.get_gid() == "center-of-mass-copy"]
    assert len(copies) == len(dots) > 0
    for outline, dot in zip(copies, dots, strict=True):
        assert _inside(outline.get_xydata(), dot.get_xydata()[0])


def test_report_phase_portrait_explains_every_curve(sleigh):
    state = (0.3, -1.0)
    states = portrait_states(sleigh, state)
    energies = np.array([float(sleigh.energy(*s)) for s in states])
    # three ellipses (sizes 1, 0.5, 1.5), none nearly coinciding, each covered by its two arcs
    levels = np.unique(np.round(energies / energies[0], 12))
    np.testing.assert_allclose(levels, [0.25, 1.0, 2.25], rtol=1e-10)
    for level in levels:
        branches = {sleigh.solution(*s).sigma for s, e in zip(states, energies, strict=True)
                    if abs(e / energies[0] - level) < 1e-9}
        assert branches == {-1, 1}
    figure = phase_portrait(sleigh, states)
    ax = figure.axes[0]
    assert any("energy ellipses" in text.get_text() for text in ax.get_legend().get_texts())
    for k, s in enumerate(states):
        (line,) = [line for line in ax.get_lines() if line.get_gid() == f"phase-trajectory-{k}"]
        np.testing.assert_array_equal(line.get_xdata(), arc(sleigh, *s)[0])
