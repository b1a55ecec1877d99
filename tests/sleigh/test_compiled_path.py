"""The compiled engine's one-call path for one exact trajectory (``sleigh.compiled_path``).

- It gives the fields of the general path (``explicit_solution`` then ``exact_fields`` with the same engine):
  the same kernels, up to the last bit of ``tau0`` (the C library's ``arcsinh`` against NumPy's), so 1e-13
  relative for the velocities, momenta and multiplier, and the position tolerance of ``test_fast_paths``;
- it is taken where it applies and declines everything else (which then takes the general path), bad input
  included, so that every error is the general path's, in its order;
- its grid check (``kernels.samples.ordinary_grid``) accepts exactly the grids that ``time_grid`` accepts.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from hydrosleigh import PlanarInertia, PlanarSleigh
from hydrosleigh._validate import MAX_MAGNITUDE, SMALLEST_NORMAL, time_grid
from hydrosleigh.errors import HydrosleighError
from hydrosleigh.kernels import samples as ksm
from hydrosleigh.sleigh import compiled_path, trajectory

from hydro_testing import length_scale

pytest.importorskip("numba", reason="numba (the [fast] extra) is not installed")

BASE = dict(J=5.0, L1=1.5, L2=0.9, M=6.1, N=14.2, Z=4.4)
TENSORS = [BASE, {**BASE, "Z": 1e-160}, {**BASE, "L1": 0.0}, {**BASE, "Z": 0.0},
           dict(J=1.0, L1=2.0, L2=-0.2, M=6.1, N=14.2, Z=0.3), dict(J=2.0, L1=40.0, L2=0.3, M=3.0, N=1000.0, Z=0.01),
           {name: 1e30 * value for name, value in BASE.items()}]  # normalised by a power of two
IDS = ["generic", "Z=1e-160", "L1=0", "Z=0", "other", "near-classical", "scale 1e30"]
INITIAL = [(0.3, -1.0), (-1.0, 3.0), (1e-3, 2.0)]


def _grids(A, centre):
    return [np.linspace(-40.0, 40.0, 401) / A, np.linspace(-1e3, 1e3, 1001) / A, np.linspace(-1e8, 1e8, 201) / A,
            centre + np.linspace(3.0, 90.0, 301) / A, centre + np.linspace(-50.0, -45.0, 7) / A, np.array([2.5 / A]),
            np.array([-1.0, 1.5]) / A, np.linspace(-30.0, 30.0, 11) / A]


def _general(sleigh, omega0, v10, t, phi0, x0, y0):
    """The fields of the general path with the compiled engine."""
    sol = sleigh.solution(omega0, v10, phi0)
    xi, mu, multipliers, phi, position = trajectory.exact_fields(sol, t, x0, y0, "numba")
    return dict(xi=xi, mu=mu, multipliers=multipliers, orientation=phi, position=position, energy=sol.energy)


@pytest.mark.parametrize("tensor", TENSORS, ids=IDS)
def test_one_call_equals_the_general_path(tensor):
    sleigh = PlanarSleigh(PlanarInertia(**tensor))
    length = length_scale(sleigh.inertia)
    taken = 0
    for omega0, v10 in INITIAL:
        sol = sleigh.solution(omega0, v10, 0.3)
        for t in _grids(sol.A, sol.time_shift):
            constants = compiled_path.kernel_constants(sleigh.inertia)
            result = None if constants is None else compiled_path.trajectory(constants, omega0, v10, t, 0.3, 1.0,
                                                                             -2.0, "numba")
            if result is None:
                continue
            fields = {name: getattr(result, name) for name in ("t", "xi", "mu", "multipliers", "orientation",
                                                               "position", "energy", "constraint_residual")}
            taken += 1
            want = _general(sleigh, omega0, v10, t, 0.3, 1.0, -2.0)
            np.testing.assert_array_equal(fields["t"], t)
            np.testing.assert_allclose(fields["energy"], want["energy"], rtol=1e-15, atol=0.0)
            assert not np.any(fields["xi"][:, 2]) and not np.any(fields["constraint_residual"])
            for name in ("xi", "mu", "multipliers"):
                scale = 1e-300 + np.max(np.abs(want[name]), axis=1, keepdims=True)
                assert np.all(np.abs(fields[name] - want[name]) <= 1e-13 * scale), name
            phi = want["orientation"]
            np.testing.assert_allclose(fields["orientation"], phi, rtol=1e-13, atol=1e-13)
            position = want["position"]
            tol = 1e-12 * (length + np.abs(position)) + 4e-16 * np.abs(phi)[:, None] * length
            assert np.all(np.abs(fields["position"] - position) <= tol)
            traj = sleigh.trajectory(omega0, v10, t, phi0=0.3, x0=1.0, y0=-2.0, engine="numba")
            for name, values in fields.items():
                np.testing.assert_array_equal(getattr(traj, name), values, err_msg=name)
    n = sleigh.inertia.normalised
    _D, _E, _alpha, beta, _c1, c2 = sleigh.inertia.normalised_constants
    near = trajectory.near_classical(beta, c2, n.Z, n.L1)
    assert near == (tensor["L1"] == 40.0 or tensor["Z"] == 1e-160)
    assert (taken == 0) if near else (taken >= 20)  # near-classical tensors take the general path


def _read_only(t):
    t = t.copy()
    t.flags.writeable = False
    return t


def test_declines_what_it_does_not_take():
    sleigh = PlanarSleigh(PlanarInertia(**BASE))
    constants, t = compiled_path.kernel_constants(sleigh.inertia), np.linspace(-3.0, 3.0, 31)
    take = compiled_path.trajectory
    assert take(constants, 0.3, -1.0, t, 0.0, 0.0, 0.0, "numba") is not None
    assert take(constants, np.float64(0.3), -1, t, 0, 0, 0.0, "numba") is not None  # int and numpy.float64
    declined = [
        (0.3, -1.0, t, "numpy"), (0.3, -1.0, t, "auto"),  # 31 samples: auto is NumPy
        (0.3, -1.0, list(t), "numba"), (0.3, -1.0, t.astype(np.float32), "numba"),
        (0.3, -1.0, np.linspace(-3.0, 3.0, 61)[::2], "numba"),  # not contiguous
        (0.3, -1.0, _read_only(t), "numba"),  # numba would compile a version for read-only arrays
        (0.3, -1.0, np.array([-1.0, 0.0, 2.0]), "numba"),  # not equally spaced
        (0.3, -1.0, np.array([0.0, np.nan, 2.0]), "numba"), (0.3, -1.0, np.array([1.0, 0.5]), "numba"),
        ("0.3", -1.0, t, "numba"), (True, -1.0, t, "numba"), (np.nan, -1.0, t, "numba"), (0.3, 1e51, t, "numba"),
        (5e-324, -1.0, t, "numba"), (0.3, 10**400, t, "numba"),
        (0.0, 0.0, t, "numba"),  # rest
        (-BASE["Z"] * 0.7, BASE["L1"] * 0.7, t, "numba"),  # on the line of equilibria
        (1e200, 1e200, t, "numba"),
    ]
    for omega0, v10, grid, engine in declined:
        assert take(constants, omega0, v10, grid, 0.0, 0.0, 0.0, engine) is None, (omega0, v10, engine)
    for phi0, x0, y0 in (("0", 0.0, 0.0), (0.0, np.inf, 0.0), (0.0, 0.0, None)):
        assert take(constants, 0.3, -1.0, t, phi0, x0, y0, "numba") is None


def test_errors_are_the_general_paths():
    """Declined input takes the general path: the error names the same field as without the compiled path."""
    sleigh = PlanarSleigh(PlanarInertia(**BASE))
    cases = [((np.nan, -1.0, np.array([1.0, 0.5])), "t"), ((np.nan, -1.0, np.linspace(0, 1, 5)), "omega0"),
             ((0.3, 5e-324, np.linspace(0, 1, 5)), "v10"), ((0.3, -1.0, np.array([0.0, 5e-324])), "t"),
             ((1e200, 1e200, np.linspace(0, 1, 5)), "omega0")]
    for (omega0, v10, t), field in cases:
        with pytest.raises(HydrosleighError, match=f"^{field}"):
            sleigh.trajectory(omega0, v10, t, engine="numba")
    with pytest.raises(HydrosleighError, match="^x0"):
        sleigh.trajectory(0.3, -1.0, np.linspace(0, 1, 5), x0="1", engine="numba")


def test_result_owns_its_times():
    sleigh = PlanarSleigh(PlanarInertia(**BASE))
    t = np.linspace(-3.0, 3.0, 31)
    traj = sleigh.trajectory(0.3, -1.0, t, engine="numba")
    t[0] = -100.0
    assert traj.t[0] == -3.0


GRIDS = [np.array([0.0]), np.array([5e-324]), np.array([-1e-310, 0.0]), np.array([0.0, 1e-300]),
         np.array([0.0, 5e-324]), np.array([-5e-324, 5e-324]), np.array([1.0, 1.0]), np.array([2.0, 1.0]),
         np.array([0.0, np.inf]), np.array([-np.inf, 0.0]), np.array([0.0, np.inf, np.inf, 1.0]),
         np.array([0.0, np.nan, 1.0]), np.array([-1e50, 1e50]), np.array([-1.1e50, 0.0]), np.linspace(-3, 3, 7),
         np.array([-2.0, -1e-320, 1.0]), np.array([1e-320, 1.0]), np.array([-1.0, 0.0, 2.2250738585072014e-308])]


def _accepted(t) -> bool:
    try:
        time_grid(t)
    except HydrosleighError:
        return False
    return True


@pytest.mark.parametrize("t", GRIDS, ids=range(len(GRIDS)))
def test_grid_check_accepts_what_time_grid_accepts(t):
    from hydrosleigh.kernels._jit import compiled

    with np.errstate(invalid="ignore"):
        plain = ksm.ordinary_grid(t, MAX_MAGNITUDE, SMALLEST_NORMAL)
    assert plain == compiled(ksm.ordinary_grid)(t, MAX_MAGNITUDE, SMALLEST_NORMAL) == _accepted(t)


VALUES = st.one_of(st.floats(allow_nan=True, allow_infinity=True, width=64),
                   st.sampled_from([0.0, -0.0, 5e-324, -5e-324, 1e-310, 2.2250738585072014e-308, 1e50, -1e50,
                                    1.0000001e50]))


@settings(max_examples=300, deadline=None)
@given(st.lists(VALUES, min_size=1, max_size=6), st.booleans())
def test_grid_check_property(values, sort):
    from hydrosleigh.kernels._jit import compiled

    t = np.array(sorted(values) if sort and not any(np.isnan(values)) else values, dtype=np.float64)
    assert bool(compiled(ksm.ordinary_grid)(t, MAX_MAGNITUDE, SMALLEST_NORMAL)) == _accepted(t)


def test_one_call_kernel_in_python_equals_compiled():
    """The kernel run as Python (the same source, uncompiled) and compiled: 1e-13 relative per row."""
    from hydrosleigh.kernels._jit import compiled
    from hydrosleigh.sleigh import quadrature as q

    sleigh = PlanarSleigh(PlanarInertia(**BASE))
    constants = compiled_path.kernel_constants(sleigh.inertia)
    t = np.linspace(-6.0, 9.0, 31)
    blocks = []
    for kernel in (ksm.explicit_grid_fields, compiled(ksm.explicit_grid_fields)):
        block = np.empty((13, t.size))
        assert kernel(*constants, 0.3, -1.0, 0.2, 1.0, -2.0, t, MAX_MAGNITUDE, SMALLEST_NORMAL, q.NODES, q.WEIGHTS,
                      q.ANTIDERIVATIVE_T, block)
        blocks.append(block)
    scale = np.max(np.abs(blocks[1]), axis=1, keepdims=True)
    assert np.all(np.abs(blocks[0] - blocks[1]) <= 1e-13 * scale)


@settings(max_examples=60, deadline=None)
@given(st.integers(0, 2**32 - 1), st.floats(-5.0, 5.0, allow_subnormal=False),
       st.floats(-5.0, 5.0, allow_subnormal=False), st.sampled_from([11, 201, 1001]),
       st.sampled_from([3.0, 40.0, 1e3]))
def test_one_call_agrees_with_the_numpy_engine(seed, omega0, v10, m, span):
    """Random tensors and data: the compiled one call against the NumPy engine, every field, 1e-12 (of ``|xi|``,
    ``|mu|`` and ``|mu||xi|`` for the velocities, momenta and multiplier; of the length scale, plus an ulp of
    the heading's size, for the positions)."""
    from hydro_testing import random_spd

    sleigh = PlanarSleigh(random_spd(np.random.default_rng(seed), 3))
    t = np.linspace(-span, span, m)
    fast = sleigh.trajectory(omega0, v10, t, phi0=0.4, x0=-1.0, y0=2.0, engine="numba")
    plain = sleigh.trajectory(omega0, v10, t, phi0=0.4, x0=-1.0, y0=2.0, engine="numpy")
    np.testing.assert_array_equal(fast.t, plain.t)
    np.testing.assert_allclose(fast.energy, plain.energy, rtol=1e-14, atol=0.0)
    # largest components, not norms: a norm of velocities ~1e-259 underflows to 0
    speed = np.max(np.abs(plain.xi), axis=1, keepdims=True)
    momentum = np.max(np.abs(plain.mu), axis=1, keepdims=True)
    # the multiplier against |mu||xi|, its natural size (it crosses zero), as in the EPS-engine test
    for name, scale in (("xi", speed), ("mu", momentum), ("multipliers", momentum * speed)):
        assert np.all(np.abs(getattr(fast, name) - getattr(plain, name)) <= 1e-12 * scale), name
    np.testing.assert_allclose(fast.orientation, plain.orientation, rtol=1e-12, atol=1e-12)
    length = length_scale(sleigh.inertia)
    # the engines sum different panels (NumPy to T_CUT, numba to the series' window): their rounding grows with
    # the count of panels, one per 3 / (|alpha| + |c1|) of T (random tensors reach |alpha| + |c1| ~ 200)
    _D, _E, alpha, _beta, c1, _c2 = sleigh.inertia.normalised_constants
    panels = max(1.0, (abs(alpha) + abs(c1)) / 8.0) if np.isfinite(alpha) else 1.0
    tol = panels * 1e-12 * (length + np.abs(plain.position)) + 4e-16 * np.abs(plain.orientation)[:, None] * length
    assert np.all(np.abs(fast.position - plain.position) <= tol)
