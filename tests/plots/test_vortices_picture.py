"""The vortex picture draws what it says: the body where the run ends, the trail of P, the vortices."""

import numpy as np

from hydrosleigh.models.vortices import BladedCylinderWithVortices
from hydrosleigh.plots.vortices import animate_vortices, vortex_figure


def _run():
    body = BladedCylinderWithVortices(radius=1.0, mass=2.0, inertia=0.8, contact_point=(-0.9, 0.0))
    pair = [((7.0, 2.6), 2.5), ((7.0, 1.2), -2.5)]
    return body, pair, body.simulate(0.0, 1.0, pair, np.linspace(0.0, 4.0, 41))


def _by_gid(ax, gid):
    return [a for a in [*ax.lines, *ax.patches] if a.get_gid() == gid]


def test_vortex_figure_draws_the_final_state(tmp_path):
    body, pair, run = _run()
    figure = vortex_figure(body, run, [g for _, g in pair], path=tmp_path / "v.png")
    ax = figure.axes[0]
    (disc,) = _by_gid(ax, "body")
    np.testing.assert_allclose(disc.center, run.center[-1], atol=1e-12)
    assert disc.radius == body.radius
    (trail,) = _by_gid(ax, "trail")
    contact = run.center[:, 0] + 1j * run.center[:, 1] + complex(*body.contact_point) * np.exp(1j * run.phi)
    np.testing.assert_allclose(trail.get_xdata(), contact.real, atol=1e-12)
    for k, (_, strength) in enumerate(pair):
        (marker,) = _by_gid(ax, f"vortex{k}")
        np.testing.assert_allclose([marker.get_xdata()[0], marker.get_ydata()[0]], run.vortices[-1, k])
        assert marker.get_color() == ("#c0392b" if strength > 0 else "#2c6fbb")  # red counterclockwise
    assert (tmp_path / "v.png").stat().st_size > 10_000


def test_vortex_animation_is_written(tmp_path):
    body, pair, run = _run()
    animate_vortices(body, run, [g for _, g in pair], tmp_path / "v.gif", frames=3, streamlines=False)
    assert (tmp_path / "v.gif").read_bytes()[:6] in (b"GIF89a", b"GIF87a")
