"""The per-tensor table of the drift of C (``sleigh.drift_table``) and the NumPy engine's one-call trajectory
(``sleigh.single_path.trajectory``).

The table is checked against mpmath quadrature (30 digits) of its integral, the drift it gives against SciPy's
adaptive quadrature of the integrand with the offset and the sign, and the trajectories that use it against the
Gauss panels they used before and against the general path.
"""

from __future__ import annotations

import math

import mpmath
import numpy as np
import pytest
from scipy import integrate

from hydrosleigh import PlanarInertia, PlanarSleigh
from hydrosleigh.errors import HydrosleighError
from hydrosleigh.kernels import sleigh as ks
from hydrosleigh.scenario import load_scenario
from hydrosleigh.sleigh import drift_table as dt
from hydrosleigh.sleigh import single_path

FIELDS = ("t", "xi", "mu", "multipliers", "orientation", "position", "energy", "constraint_residual")
PAIRS = [(0.8747799378723629, -1.605951715825694), (0.0, 1.3), (3.0, -7.0), (-20.0, 15.0)]


def _mp_F(c1, alpha, T):
    """``int_0^T sech s e^{i (c1 gd s + alpha log(2 cosh s))} ds`` by mpmath, on unit pieces."""
    mpmath.mp.dps = 30

    def f(s):
        return mpmath.sech(s) * mpmath.expj(c1 * 2 * mpmath.atan(mpmath.tanh(s / 2))
                                             + alpha * mpmath.log(2 * mpmath.cosh(s)))

    if T == 0.0:
        return 0j
    points = [math.copysign(p, T) for p in [0.0, *np.arange(0.5, abs(T), 0.5).tolist(), abs(T)]]
    return complex(mpmath.quad(f, points))


@pytest.mark.parametrize(("c1", "alpha"), PAIRS)
def test_table_matches_mpmath_quadrature(c1, alpha):
    table = dt.drift_table(c1, alpha)
    T = np.array([0.0, 1e-12, -3e-7, 0.3, -0.7, 2.5, -5.1, 11.3, -19.9, 33.0, -39.99, 40.0, 55.0, -1e8])
    values = table.values(T)
    for k, time in enumerate(T):
        expected = _mp_F(c1, alpha, min(max(float(time), -40.0), 40.0))  # frozen beyond T_CUT
        # tolerance: 1e-15 absolute on |F| <~ 3 (interpolation ~1e-20, rounding of the sums ~1e-16)
        assert abs(complex(values[0, k], values[1, k]) - expected) < 1e-15, time
    assert np.max(np.abs(values[:, 0])) < 1e-16  # F(0) = 0 at an edge (the panel's polynomial at -1: rounding)


@pytest.mark.parametrize(("c1", "alpha"), PAIRS)
@pytest.mark.parametrize("sigma", [1.0, -1.0])
def test_drift_matches_adaptive_quadrature_of_the_integrand(c1, alpha, sigma):
    # the drift from tau0 with the offset and the sign (c = sigma c1 through F(-T) = -F(-T) of c1): against
    # SciPy's QUADPACK on the integrand of kernels.positions written out here
    table = dt.drift_table(c1, alpha)
    tau0, offset = -0.8, 1.1
    T = np.array([-30.0, -4.0, -0.8, 0.0, 0.5, 3.0, 25.0])
    drift = table.drift(T, tau0, sigma, offset)

    def component(part):
        def f(s):
            phi = sigma * c1 * 2.0 * math.atan(math.tanh(s / 2.0)) + alpha * math.log(2.0 * math.cosh(s)) + offset
            return (math.cos(phi) if part == 0 else math.sin(phi)) / math.cosh(s)
        return f

    for k, end in enumerate(T):
        for part in (0, 1):
            expected = integrate.quad(component(part), tau0, end, epsabs=1e-14, epsrel=1e-12, limit=500)[0]
            assert drift[part, k] == pytest.approx(expected, abs=3e-14)  # tolerance: QUADPACK's, on |drift| <~ 3
    assert np.all(drift[:, 2] == 0.0)  # T = tau0: no drift, exactly


def test_table_layout_and_limits():
    table = dt.drift_table(*PAIRS[0])
    assert math.log2(table.half) == round(math.log2(table.half))  # a power of two: exact local coordinates
    assert table.half <= dt.MAX_HALF_WIDTH and table.half * (abs(PAIRS[0][0]) + abs(PAIRS[0][1])) <= 0.25
    assert 2 * table.edges * 2 * table.half >= 80.0 and table.coefficients.shape[1:] == (2, 2 * table.edges)
    assert 6 <= table.coefficients.shape[0] <= dt.NODES_PER_PANEL + 1 and not table.coefficients.flags.writeable
    assert dt.drift_table(*PAIRS[0]) is table  # built once per tensor
    assert dt.drift_table(200.0, -100.0) is None  # more than MAX_PANELS panels: the Gauss panels per call
    assert dt.drift_table(math.inf, 1.0) is None
    with pytest.raises(ValueError, match="non-finite"):
        dt.DriftTable(1.0, 1.0, 0.5, 1, np.full((3, 2, 2), np.nan))


SLEIGHS = {
    "example": load_scenario(None).inertia,
    "turning": PlanarInertia(J=5.0, L1=1.5, L2=0.9, M=6.1, N=14.2, Z=4.4),
    "L1 = 0": PlanarInertia(J=5.0, L1=0.0, L2=0.9, M=6.1, N=14.2, Z=4.4),
    "fast phase": PlanarInertia(J=0.3, L1=2.0, L2=0.1, M=9.0, N=30.0, Z=0.4),
}


def _general(sleigh, *args, **kwargs):
    """The same trajectory through the general path (explicit_solution, exact_fields)."""
    keep = single_path.trajectory
    single_path.trajectory = lambda *a: None
    try:
        return sleigh.trajectory(*args, **kwargs)
    finally:
        single_path.trajectory = keep


@pytest.mark.parametrize("name", sorted(SLEIGHS))
@pytest.mark.parametrize("grid", [(-30.0, 30.0, 11), (-40.0, 40.0, 1001), (0.0, 7.0, 64), (-1e4, 1e4, 2001)])
def test_table_positions_agree_with_the_gauss_panels(name, grid, monkeypatch):
    sleigh = PlanarSleigh(SLEIGHS[name])
    t = np.linspace(*grid)
    table = sleigh.trajectory(0.3, -1.0, t, 0.4, 1.0, -2.0, engine="numpy")
    monkeypatch.setattr(single_path, "TABLE_SAMPLES", 0)
    panels = sleigh.trajectory(0.3, -1.0, t, 0.4, 1.0, -2.0, engine="numpy")
    radius = max(1.0, abs(sleigh.inertia.L1 / sleigh.inertia.Z))
    # tolerance: both are exact to ~1e-14 of the radius (benchmarks/bench_trajectory.py against mpmath)
    assert np.max(np.abs(table.position - panels.position)) < 1e-13 * radius
    for field in ("xi", "mu", "multipliers", "orientation"):
        assert np.array_equal(getattr(table, field), getattr(panels, field)), field
    if t[0] == 0.0:  # no drift at t = 0 (F(tau0) - F(tau0) = 0): P(0) is (x0, y0) to the rounding of C's offset
        assert np.max(np.abs(table.position[0] - [1.0, -2.0])) <= 4e-16 * radius


@pytest.mark.parametrize(("omega0", "v10"), [(0.3, -1.0), (0.0, 0.0), (-2.0, 0.7), (1, 2)])
@pytest.mark.parametrize("kind", ["plain", "strided", "read-only"])
def test_one_call_path_is_the_general_path(omega0, v10, kind):
    sleigh = PlanarSleigh(SLEIGHS["example"])
    t = np.linspace(-20.0, 20.0, 81 if kind != "strided" else 161)
    if kind == "strided":
        t = t[::2]
    elif kind == "read-only":
        t.flags.writeable = False
    fast = sleigh.trajectory(omega0, v10, t, 0.25, -1.0, 3.0, engine="numpy")
    general = _general(sleigh, omega0, v10, t, 0.25, -1.0, 3.0, engine="numpy")
    for field in FIELDS:
        a, b = getattr(fast, field), getattr(general, field)
        assert a.shape == b.shape and a.dtype == b.dtype and np.array_equal(a, b), field
    assert not np.shares_memory(fast.t, t) and fast.method == "exact"  # the result owns its times


@pytest.mark.parametrize("factor", [1e30, 3e-30])
def test_one_call_path_of_a_scaled_tensor(factor):
    # tensors are normalised by a power of two inside: the energy must be the given tensor's
    sleigh = PlanarSleigh(PlanarInertia.from_matrix(factor * SLEIGHS["example"].matrix))
    assert sleigh._one_call_constants[11] != 1.0  # the normalising scale (1 inside [2^-64, 2^64])
    t = np.linspace(-20.0, 20.0, 81)
    for data in ((0.3, -1.0), (0.0, 0.0)):
        fast = sleigh.trajectory(*data, t, engine="numpy")
        general = _general(sleigh, *data, t, engine="numpy")
        for field in FIELDS:
            assert np.array_equal(getattr(fast, field), getattr(general, field)), field
        assert fast.energy[0] == pytest.approx(float(sleigh.energy(*data)), rel=1e-14, abs=0.0)


def test_one_call_path_takes_equilibria_and_the_all_equilibria_tensor():
    inertia = SLEIGHS["turning"]
    sleigh = PlanarSleigh(inertia)
    on_line = (inertia.Z, -inertia.L1)  # L1 omega + Z v1 = 0: an equilibrium (uniform circle)
    free = PlanarSleigh(PlanarInertia(J=5.0, L1=0.0, L2=0.9, M=6.1, N=14.2, Z=0.0))
    t = np.linspace(-5.0, 5.0, 21) ** 3  # any grid: uniform motions need no equal spacing
    for sl, data in ((sleigh, on_line), (free, (0.3, -1.0))):
        assert sl.solution(*data).regime != "transition"
        assert single_path.trajectory(sl._one_call_constants, *data, t, 0.1, 0.0, 0.0, "numpy") is not None
        fast, general = sl.trajectory(*data, t, 0.1, engine="numpy"), _general(sl, *data, t, 0.1, engine="numpy")
        for field in FIELDS:
            assert np.array_equal(getattr(fast, field), getattr(general, field)), field


def test_one_call_path_declines_what_it_does_not_take():
    sleigh = PlanarSleigh(SLEIGHS["example"])
    constants, t = sleigh._one_call_constants, np.linspace(-3.0, 3.0, 31)
    take = single_path.trajectory
    assert take(constants, 0.3, -1.0, t, 0.0, 0.0, 0.0, "numpy") is not None
    assert take(constants, 0.3, -1.0, t, 0.0, 0.0, 0.0, "auto") is not None  # auto: NumPy for this work
    assert take(constants, 0.3, -1.0, t, 0.0, 0.0, 0.0, "numba") is None
    assert take(constants, 0.3, -1.0, t ** 3, 0.0, 0.0, 0.0, "numpy") is None  # a transition, unequal steps
    assert take(constants, 0.3, -1.0, t.tolist(), 0.0, 0.0, 0.0, "numpy") is None
    assert take(constants, 0.3, -1.0, t.astype(np.float32), 0.0, 0.0, 0.0, "numpy") is None
    assert take(constants, 0.3, -1.0, t[:1], 0.0, 0.0, 0.0, "numpy") is None
    assert take(constants, 0.3, -1.0, t[::-1], 0.0, 0.0, 0.0, "numpy") is None
    for bad in (math.nan, math.inf, 1e300, 5e-324, True, "1", np.float32(0.3)):
        assert take(constants, bad, -1.0, t, 0.0, 0.0, 0.0, "numpy") is None
    classical = PlanarSleigh(PlanarInertia(J=5.0, L1=1.5, L2=0.9, M=6.1, N=14.2, Z=0.0))
    assert take(classical._one_call_constants, 0.3, -1.0, t, 0.0, 0.0, 0.0, "numpy") is None  # Z = 0


@pytest.mark.parametrize(("args", "message"), [
    ((math.nan, -1.0), "omega0 must be finite"), ((0.3, 5e-324), "v10 must be 0 or at least"),
    ((0.3, "x"), "v10 must be a real number"), ((1e300, 1e300), "at most"),
])
def test_errors_are_the_general_paths(args, message):
    sleigh = PlanarSleigh(SLEIGHS["example"])
    with pytest.raises(HydrosleighError, match=message):
        sleigh.trajectory(*args, np.linspace(-3.0, 3.0, 31), engine="numpy")
    with pytest.raises(HydrosleighError, match="strictly increasing"):
        sleigh.trajectory(0.3, -1.0, np.array([0.0, 1.0, 1.0]), engine="numpy")


def test_heading_offset_is_the_one_the_table_rotates_by():
    # the drift of the general path's kernels equals the table's: offset and sign as single_states passes them
    sleigh = PlanarSleigh(SLEIGHS["turning"])
    sol = sleigh.solution(-0.4, 2.0, 0.3)
    offset = float(ks.heading_offset(sol.tau0, sol.sigma * sol.c1, sol.alpha, 0.3))
    table = dt.drift_table(sol.c1, sol.alpha)
    T = sol.A * np.linspace(-5.0, 5.0, 11) + sol.tau0
    drift = table.drift(T, sol.tau0, float(sol.sigma), offset)
    mp = [_mp_F(sol.sigma * sol.c1, sol.alpha, float(x)) - _mp_F(sol.sigma * sol.c1, sol.alpha, sol.tau0) for x in T]
    expected = np.array(mp) * complex(math.cos(offset), math.sin(offset))
    assert np.max(np.abs(drift[0] + 1j * drift[1] - expected)) < 2e-15  # tolerance: two table values, rotated


@pytest.mark.parametrize("name", sorted(SLEIGHS))
def test_ends_of_the_drift_curve_are_theorem_4_2_apart(name):
    # the limit centres are C at T = -+inf: sqrt(D)/|Z| |F(inf) - F(-inf)| is eq. (25) (docs/theory.rst)
    inertia = SLEIGHS[name]
    n = inertia.normalised
    D, _E, alpha, _beta, c1, _c2 = inertia.normalised_constants
    ends = dt.drift_table(float(c1), float(alpha)).values(np.array([-40.0, 40.0]))
    span = math.hypot(ends[0, 1] - ends[0, 0], ends[1, 1] - ends[1, 0])
    expected = float(ks.center_distance(D, n.Z, alpha, c1))
    assert math.sqrt(D) / abs(n.Z) * span == pytest.approx(expected, rel=1e-13)  # tolerance: F to 5e-16


def test_a_trajectory_does_not_depend_on_when_its_table_was_built():
    # the table is a cache: built afresh (after eviction) it gives the same bits
    sleigh = PlanarSleigh(SLEIGHS["turning"])
    t = np.linspace(-10.0, 10.0, 101)
    dt.drift_table.cache_clear()
    first = sleigh.trajectory(0.3, -1.0, t, engine="numpy")
    again = sleigh.trajectory(0.3, -1.0, t, engine="numpy")
    for k in range(dt.drift_table.cache_info().maxsize + 1):  # evict it
        dt.drift_table(0.5 + k, 1.0)
    rebuilt = sleigh.trajectory(0.3, -1.0, t, engine="numpy")
    for field in FIELDS:
        assert np.array_equal(getattr(first, field), getattr(again, field))
        assert np.array_equal(getattr(first, field), getattr(rebuilt, field))


def test_gauss_panels_are_accurate_between_their_edges():
    # Panels 1.5 wide (half-width 0.75 against the poles of sech at +-i pi/2) made the running integral 2.8e-14
    # off between the panel edges, and the positions of this slowly turning sleigh 3.7e-14 off with both
    # engines; at most 1 wide, as the table is, 1e-15 and 2e-15. The Gauss-panel drift against mpmath, and the
    # compiled engine's positions against the table's (5e-16 off mpmath on this case)
    sleigh = PlanarSleigh(SLEIGHS["turning"])
    sol = sleigh.solution(-0.004, -0.30)
    t = np.linspace(0.0, 7.0, 64)
    T = sol.A * t + sol.tau0
    sigma_c1 = sol.sigma * sol.c1
    offset = float(ks.heading_offset(sol.tau0, sigma_c1, sol.alpha, 0.0))
    drift = single_path._drift(t, T, (sol.A, sol.tau0, sol.alpha, sol.beta, sigma_c1, sol.sigma * sol.c2, offset))
    rotation = complex(math.cos(offset), math.sin(offset))
    for k in range(0, 64, 3):
        expected = sol.sigma * rotation * (_mp_F(sigma_c1 * sol.sigma, sol.alpha, sol.sigma * float(T[k]))
                                           - _mp_F(sigma_c1 * sol.sigma, sol.alpha, sol.sigma * sol.tau0))
        assert abs(complex(drift[0, k], drift[1, k]) - expected) < 3e-15  # tolerance: a few ulp of |drift| <~ 1
    table = sleigh.trajectory(-0.004, -0.30, t, engine="numpy")
    pytest.importorskip("numba", reason="numba (the [fast] extra) is not installed")
    compiled = sleigh.trajectory(-0.004, -0.30, t, engine="numba")
    radius = max(1.0, abs(sleigh.inertia.L1 / sleigh.inertia.Z))
    assert np.max(np.abs(compiled.position - table.position)) < 5e-15 * radius
