"""The cheap wrapper around the exact planar trajectory (issue 14) returns what the general paths give.

- ``time_grid``'s one-pass check of an ordinary grid accepts exactly the grids that the full checks accept
  (an independent predicate, written out here), and returns the same array;
- ``PlanarSleigh.trajectory(method="exact")`` is :func:`~hydrosleigh.sleigh.trajectory.exact_state` (the same
  compiled loop: equal arrays with ``engine="numba"``; the general NumPy quadrature, 1e-12 of the length scale,
  with ``engine="numpy"``), with the momenta and the multiplier of the generic EPS engine (1e-12 of
  ``|mu| |xi|``), the constant energy of the explicit solution and zero residual, and the two engines agree;
- the result built without the dataclass ``__init__`` is the one it would build.
"""

from __future__ import annotations

from dataclasses import fields

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from hydrosleigh import PlanarInertia, PlanarSleigh
from hydrosleigh._types import PlanarTrajectory
from hydrosleigh._validate import MAX_MAGNITUDE, ordinary_grid, time_grid
from hydrosleigh.errors import HydrosleighError
from hydrosleigh.sleigh.trajectory import exact_state

from hydro_testing import length_scale

TINY = np.finfo(np.float64).tiny
BASE = dict(J=5.0, L1=1.5, L2=0.9, M=6.1, N=14.2, Z=4.4)
TENSORS = [BASE, {**BASE, "Z": 0.0}, {**BASE, "L1": 0.0}, {**BASE, "Z": 1e-3, "L1": 40.0, "N": 400.0},
           {name: value * 2.0**80 for name, value in BASE.items()}]
IDS = ["generic", "Z=0", "L1=0", "near-classical", "scaled 2^80"]


def _accepted(t: np.ndarray) -> bool:
    """The conditions of ``time_grid``, one by one."""
    with np.errstate(invalid="ignore", over="ignore"):
        steps = np.diff(t)
        return bool(np.all(np.isfinite(t)) and np.all(np.abs(t) <= MAX_MAGNITUDE) and np.all(steps > 0.0)
                    and np.all(steps >= TINY) and not np.any((t != 0.0) & (np.abs(t) < TINY)))


EDGE_GRIDS = [[0.0], [TINY / 2], [-TINY / 2], [TINY], [-TINY, 0.0, TINY], [-TINY / 2, 1.0], [-1.0, -TINY / 2],
              [-1.0, -TINY / 2, 0.0], [-1.0, 0.0, TINY / 2, 1.0], [-1.0, 0.0, TINY, 1.0], [0.0, TINY],
              [0.0, TINY / 2], [-TINY / 2, TINY / 2], [-1.5 * TINY, -TINY / 2], [1.0, 1.0 + 2.2e-16],
              [-MAX_MAGNITUDE, MAX_MAGNITUDE], [0.0, 1e51], [-1e51, 0.0],
              [0.0, np.inf], [-np.inf, 0.0], [0.0, np.nan, 2.0], [np.nan], [np.inf], [1.0, 0.0], [0.0, 0.0],
              [0.0, 2.0, 1.0, 3.0], [0.0, 1.0, np.inf, 3.0], [-3.0, -1.0, 2.0], np.linspace(-30.0, 30.0, 11),
              np.linspace(1.0, 3.0, 11), -np.geomspace(1e-300, 1.0, 7)[::-1], np.geomspace(1e-307, 1.0, 9)]


@pytest.mark.parametrize("t", EDGE_GRIDS, ids=range(len(EDGE_GRIDS)))
def test_one_pass_grid_check_is_the_full_checks(t):
    t = np.array(t, dtype=np.float64)
    assert ordinary_grid(t) == _accepted(t)
    if _accepted(t):
        out = time_grid(t)
        assert np.array_equal(out, t) and out is not t
    else:
        with pytest.raises(HydrosleighError):
            time_grid(t)


@settings(max_examples=200, deadline=None)
@given(st.lists(st.sampled_from([0.0, TINY / 4, TINY, 3e-308, 1e-300, 0.5, 1.0, 1.0 + 2.2e-16, 7.0, 1e50, 2e50,
                                 np.inf, np.nan]), min_size=1, max_size=6),
       st.lists(st.booleans(), min_size=6, max_size=6))
def test_one_pass_grid_check_on_generated_grids(values, negative):
    t = np.array([-v if s else v for v, s in zip(values, negative, strict=False)], dtype=np.float64)
    assert ordinary_grid(t) == _accepted(t)
    assert ordinary_grid(np.sort(t)) == _accepted(np.sort(t))


def _grids(sol):
    A = sol.A if sol.A > 0.0 else 1.0
    return [np.linspace(-30.0, 30.0, 11) / A, np.linspace(-40.0, 40.0, 401) / A, np.linspace(-1e3, 1e3, 201) / A,
            sol.time_shift + np.linspace(3.0, 90.0, 31) / A, np.array([2.5 / A]), np.geomspace(0.01, 50.0, 40) / A]


@pytest.mark.parametrize("engine", ["numpy", "numba"])
@pytest.mark.parametrize("tensor", TENSORS, ids=IDS)
def test_trajectory_is_the_exact_state_with_the_closed_form_reaction(tensor, engine):
    if engine == "numba":
        pytest.importorskip("numba", reason="numba (the [fast] extra) is not installed")
    sleigh = PlanarSleigh(PlanarInertia(**tensor))
    system, length = sleigh.eps_system, length_scale(sleigh.inertia)
    for omega0, v10 in [(0.3, -1.0), (-1.0, 3.0), (-tensor["Z"] * 0.7, tensor["L1"] * 0.7), (0.0, 0.0)]:
        sol = sleigh.solution(omega0, v10, 0.3)
        for t in _grids(sol):
            traj = sleigh.trajectory(omega0, v10, t, phi0=0.3, x0=1.0, y0=-2.0, engine=engine)
            want = exact_state(sol, t, 1.0, -2.0, engine)
            got = (traj.omega, traj.v1, traj.phi, traj.x, traj.y)
            if engine == "numba" or sol.regime != "transition":
                for k in range(5):
                    np.testing.assert_array_equal(got[k], want[k])
            else:
                for k in range(3):
                    np.testing.assert_allclose(got[k], want[k], rtol=1e-12, atol=1e-300)
                tol = 1e-12 * (length + np.maximum(np.abs(want[3]), np.abs(want[4]))) + 4e-16 * np.abs(want[2]) * length
                for k in (3, 4):
                    assert np.all(np.abs(got[k] - want[k]) <= tol)
            mu = system.momentum(traj.xi)
            scale = 1e-300 + np.linalg.norm(mu, axis=1) * np.linalg.norm(traj.xi, axis=1)
            assert np.all(np.abs(traj.mu - mu) <= 1e-12 * scale[:, None])
            assert np.all(np.abs(traj.multipliers - system.multipliers(mu)) <= 1e-12 * scale[:, None])
            assert np.array_equal(traj.t, t) and traj.t is not t
            assert np.all(traj.v2 == 0.0) and traj.energy.shape == t.shape and np.all(traj.energy == sol.energy)
            assert traj.constraint_residual.shape == (t.size, 1) and not np.any(traj.constraint_residual)
            assert traj.method == "exact"


@pytest.mark.parametrize("tensor", TENSORS, ids=IDS)
def test_engines_agree_on_the_whole_trajectory(tensor):
    pytest.importorskip("numba", reason="numba (the [fast] extra) is not installed")
    sleigh = PlanarSleigh(PlanarInertia(**tensor))
    length = length_scale(sleigh.inertia)
    for t in (np.linspace(-30.0, 30.0, 11), np.linspace(-10.0, 10.0, 1001), np.linspace(-1e3, 1e3, 1001)):
        a, b = (sleigh.trajectory(0.3, -1.0, t, engine=e) for e in ("numpy", "numba"))
        for name in ("xi", "mu", "multipliers", "orientation", "energy"):
            np.testing.assert_allclose(getattr(a, name), getattr(b, name), rtol=1e-12, atol=1e-12, err_msg=name)
        tol = 1e-12 * (length + np.abs(a.position)) + 4e-16 * np.abs(a.phi)[:, None] * length
        assert np.all(np.abs(a.position - b.position) <= tol)


def test_result_without_init_is_the_dataclass():
    traj = PlanarSleigh(PlanarInertia(**BASE)).trajectory(0.3, -1.0, np.linspace(-5.0, 5.0, 21), engine="numpy")
    values = {f.name: getattr(traj, f.name) for f in fields(traj)}
    assert type(traj) is PlanarTrajectory and list(vars(traj)) == list(values)
    again = PlanarTrajectory(**values)
    assert vars(again).keys() == vars(traj).keys()
    assert all(getattr(again, name) is value for name, value in values.items())
