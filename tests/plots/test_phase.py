import numpy as np
import pytest

import hydrosleigh as hs
from hydrosleigh.plots import phase_portrait
from hydrosleigh.plots.phase import arc, default_initial_states


def test_one_axes_and_trajectories_follow_the_explicit_solution(sleigh, lines_by_gid):
    states = default_initial_states(sleigh)
    figure = phase_portrait(sleigh, states)
    assert len(figure.axes) == 1
    for k, state in enumerate(states):
        (line,) = lines_by_gid(figure, f"phase-trajectory-{k}")
        omega, v1 = arc(sleigh, *state)
        np.testing.assert_array_equal(line.get_xdata(), omega)
        np.testing.assert_array_equal(line.get_ydata(), v1)
        # the curve lies on the energy ellipse of its initial state (energy conservation)
        energy = sleigh.energy(line.get_xdata(), line.get_ydata())
        np.testing.assert_allclose(energy, sleigh.energy(*state), rtol=1e-10)
    # two arrows per trajectory
    assert len(figure.axes[0].texts) == 2 * len(states)
    (marks,) = lines_by_gid(figure, "initial-states")
    np.testing.assert_array_equal(marks.get_xydata(), states)


def test_equilibria_stable_half_filled_unstable_half_empty(sleigh, lines_by_gid):
    figure = phase_portrait(sleigh)
    I = sleigh.inertia
    (stable,) = lines_by_gid(figure, "stable-equilibria")
    (unstable,) = lines_by_gid(figure, "unstable-equilibria")
    for line, sign in ((stable, 1.0), (unstable, -1.0)):
        omega, v1 = line.get_xdata(), line.get_ydata()
        np.testing.assert_allclose(I.L1 * omega + I.Z * v1, 0.0, atol=1e-12)
        s = v1 / I.L1  # the parametrisation s (-Z, L1)
        assert np.all(np.sign(s) == sign)
        # the library's stability: eigenvalue -s E / D
        assert all(np.sign(sleigh.equilibrium_eigenvalue(value)) == -sign for value in s)
    assert unstable.get_markerfacecolor() == "white"
    assert stable.get_markerfacecolor() != "white"


def test_arrows_point_forward_in_time(sleigh):
    state = default_initial_states(sleigh)[0]
    figure = phase_portrait(sleigh, [state])
    omega, v1 = arc(sleigh, *state)
    for arrow in figure.axes[0].texts:
        tail, head = np.array(arrow.xyann), np.array(arrow.xy)
        d_omega, d_v1 = sleigh.reduced_rhs(*tail)
        assert np.dot(head - tail, [d_omega, d_v1]) > 0.0


def test_draws_into_given_axes_and_saves(sleigh, tmp_path):
    from hydrosleigh.plots._draw import new_figure

    figure, axes = new_figure(1, 2)
    assert phase_portrait(sleigh, ax=axes[0, 1], path=tmp_path / "p.svg") is figure
    assert len(axes[0, 1].get_lines()) > 0 and len(axes[0, 0].get_lines()) == 0
    assert (tmp_path / "p.svg").read_text().lstrip().startswith("<?xml")


@pytest.mark.parametrize("inertia", [
    hs.PlanarInertia(J=2.25, L1=1.0, L2=0.0, M=1.0, N=1.0, Z=0.0),  # classical sleigh
    hs.PlanarInertia(J=2.0, L1=0.0, L2=0.3, M=1.5, N=1.0, Z=0.0),  # every state an equilibrium
])
def test_degenerate_sleighs(inertia):
    sleigh = hs.PlanarSleigh(inertia)
    figure = phase_portrait(sleigh)
    drawn = [line for line in figure.axes[0].get_lines() if str(line.get_gid()).startswith("phase-trajectory")]
    assert len(drawn) == (6 if inertia.E > 0 else 0)
