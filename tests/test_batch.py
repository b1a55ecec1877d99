"""Batch trajectories and asymptotic data against the single-case results (1e-12)."""

from __future__ import annotations

import numpy as np
import pytest

import hydrosleigh as hs
from hydrosleigh import batch
from hydrosleigh.errors import HydrosleighError, InertiaError

TOL = 1e-12
BASE = dict(J=5.0, L1=1.5, L2=0.9, M=6.1, N=14.2, Z=4.4)
# generic, Z = 0 (classical), L1 = 0, both (invariant measure), small Z, fast rotation
CASES = [
    BASE,
    {**BASE, "Z": 0.0},
    {**BASE, "L1": 0.0},
    {**BASE, "L1": 0.0, "Z": 0.0},
    dict(J=1.0, L1=0.05, L2=0.2, M=6.1, N=14.2, Z=0.01),
    dict(J=1.0, L1=2.0, L2=-0.2, M=6.1, N=14.2, Z=0.3),
    dict(J=3.0, L1=0.5, L2=-0.7, M=2.1, N=4.2, Z=-1.3),
]
INITIAL = [(0.3, -1.0), (2.0, 0.5), (-1.0, 3.0), (0.0, 0.0)]


def _matrix(c):
    return hs.PlanarInertia(**c).matrix


def _on_line(c):
    """A state on the line of equilibria L1 omega + Z v1 = 0 (uniform motion)."""
    return (-c["Z"] * 0.7, c["L1"] * 0.7) if (c["Z"], c["L1"]) != (0.0, 0.0) else (0.4, 0.2)


def _all_cases():
    rows = []
    for c in CASES:
        for w, v in INITIAL + [_on_line(c)]:
            rows.append((c, w, v))
    return rows


def _scale(c):
    return max(1.0, abs(c["L1"] / c["Z"]) if c["Z"] else abs(c["L1"]))


@pytest.mark.parametrize("t", [np.linspace(-40.0, 40.0, 401), np.linspace(-3.0, 70.0, 300),
                               np.array([-500.0, -2.0, 0.0, 0.5, 7.0, 1e4]), np.array([3.0])])
def test_trajectories_equal_single_case(t):
    rows = _all_cases()
    inertias = np.array([_matrix(c) for c, _, _ in rows])
    omega0 = np.array([w for _, w, _ in rows])
    v10 = np.array([v for _, _, v in rows])
    phi0 = np.linspace(-1.0, 2.0, len(rows))
    x0, y0 = 0.25, -0.5
    out = batch.trajectories(inertias, omega0, v10, t, phi0=phi0, x0=x0, y0=y0)
    assert out.omega.shape == (len(rows), t.size)
    for i, (c, w, v) in enumerate(rows):
        single = hs.PlanarSleigh(hs.PlanarInertia(**c)).trajectory(w, v, t, phi0=phi0[i], x0=x0, y0=y0)
        scale = _scale(c) * max(1.0, float(np.max(np.abs(t))) * (abs(w) + abs(v)))
        for name in ("omega", "v1", "phi"):
            np.testing.assert_allclose(getattr(out, name)[i], getattr(single, name), rtol=TOL, atol=TOL,
                                       err_msg=f"{name} case {i} {c}")
        for name in ("x", "y"):
            np.testing.assert_allclose(getattr(out, name)[i], getattr(single, name), rtol=0, atol=TOL * scale,
                                       err_msg=f"{name} case {i} {c}")
        sol = hs.PlanarSleigh(hs.PlanarInertia(**c)).solution(w, v)
        assert batch.REGIMES[out.regime[i]] == sol.regime
        assert out.A[i] == pytest.approx(sol.A, rel=TOL, abs=TOL)
        assert out.time_shift[i] == pytest.approx(sol.time_shift, rel=TOL, abs=TOL)


def _as_number(value):
    if value is None:
        return np.nan
    if isinstance(value, str):
        return {"counterclockwise": 1, "clockwise": -1}[value]
    return float(value)


def test_asymptotics_equal_single_case():
    rows = _all_cases()
    inertias = np.array([_matrix(c) for c, _, _ in rows])
    omega0 = np.array([w for _, w, _ in rows])
    v10 = np.array([v for _, _, v in rows])
    free = batch.asymptotics(inertias)
    full = batch.asymptotics(inertias, omega0, v10, phi0=0.3, x0=1.0, y0=-2.0)
    assert set(batch.ASYMPTOTIC_FIELDS) <= set(free)
    assert set(batch.ASYMPTOTIC_FIELDS + batch.INITIAL_FIELDS) <= set(full)
    for i, (c, w, v) in enumerate(rows):
        sleigh = hs.PlanarSleigh(hs.PlanarInertia(**c))
        for data, single in ((free, sleigh.asymptotics()), (full, sleigh.asymptotics(w, v, 0.3, 1.0, -2.0))):
            d = single.as_dict()
            d["center_point_x"], d["center_point_y"] = d["center_point"] or (None, None)
            if data is full:
                d["regime"] = batch.REGIMES.index(d["regime"])
                past, future = d["limit_centers"] or ((None, None), (None, None))
                d.update(past_center_x=past[0], past_center_y=past[1],
                         limit_center_x=future[0], limit_center_y=future[1])
            for name in data:
                want = _as_number(d[name]) if not name.endswith("rotation") or d[name] else 0.0
                got = float(data[name][i])
                if name.endswith(("center_x", "center_y")):
                    # the batch samples C at T = +-(T_CUT + 1); see test_limit_centers_far_from_transition
                    np.testing.assert_allclose(got, want, atol=1e-9 * _scale(c), err_msg=f"{name} {i}")
                    continue
                np.testing.assert_allclose(got, want, rtol=TOL, atol=TOL, err_msg=f"{name} case {i} {c}")


def test_limit_centers_far_from_transition():
    """The future centre is where C rests: far beyond the transition the position is on that circle."""
    I = hs.PlanarInertia(**BASE)
    for w, v in [(0.3, -1.0), (-1.0, 3.0), (5.0, -0.2)]:
        data = batch.asymptotics(I.matrix[None], [w], [v])
        sol = hs.PlanarSleigh(I).solution(w, v)
        for sign, key in ((-1.0, "past"), (1.0, "limit")):
            t = np.array([(sign * 60.0 - sol.tau0) / sol.A])
            far = batch.trajectories(I.matrix[None], [w], [v], np.sort(np.append(t, 0.0)))
            k = 0 if sign < 0 else 1
            centre = np.array([data[f"{key}_center_x"][0], data[f"{key}_center_y"][0]])
            r = np.hypot(far.x[0, k] - centre[0], far.y[0, k] - centre[1])
            assert r == pytest.approx(abs(I.L1 / I.Z), abs=1e-12)


def test_mixed_regimes_and_large_batch_consistent_with_chunks():
    rng = np.random.default_rng(3)
    n = 700
    inertias = np.array([_matrix(CASES[i % len(CASES)]) for i in range(n)])
    inertias[:, 0, 0] *= rng.uniform(0.5, 2.0, n)
    omega0, v10 = rng.normal(size=n), rng.normal(size=n)
    t = np.linspace(-10.0, 10.0, 401)  # many cases: several chunks
    out = batch.trajectories(inertias, omega0, v10, t)
    for i in rng.choice(n, 12, replace=False):
        one = batch.trajectories(inertias[i:i + 1], omega0[i:i + 1], v10[i:i + 1], t)
        np.testing.assert_allclose(out.x[i], one.x[0], atol=1e-12 * max(1.0, np.max(np.abs(one.x[0]))))
        np.testing.assert_allclose(out.phi[i], one.phi[0], atol=1e-12)


def test_positions_match_numerical_integration():
    """Independent check of the quadrature: DOP853 at tight tolerance on the 5-state system."""
    from scipy.integrate import solve_ivp

    I = hs.PlanarInertia(**BASE)
    t = np.linspace(0.0, 30.0, 301)
    out = batch.trajectories(I.matrix[None], [0.3], [-1.0], t)
    sleigh = hs.PlanarSleigh(I)

    def rhs(_t, s):
        dw, dv = sleigh.reduced_rhs(s[0], s[1])
        return [dw, dv, s[0], s[1] * np.cos(s[2]), s[1] * np.sin(s[2])]

    ref = solve_ivp(rhs, (0.0, 30.0), [0.3, -1.0, 0.0, 0.0, 0.0], method="DOP853", t_eval=t,
                    rtol=1e-13, atol=1e-14)
    error = np.max(np.hypot(out.x[0] - ref.y[3], out.y[0] - ref.y[4]))
    assert error <= 1e-10 * abs(I.L1 / I.Z)


@pytest.mark.parametrize(
    "inertias, match",
    [
        (np.eye(3), r"shape \(n, 3, 3\)"),
        (np.array([np.eye(3), [[1.0, 2.0, 0.0], [2.0, 1.0, 0.0], [0.0, 0.0, 1.0]]]), r"inertias\[1\].*positive"),
        (np.array([np.eye(3), np.eye(3), [[1.0, 0.5, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]]),
         r"inertias\[2\].*symmetric"),
        (np.array([np.eye(3), np.full((3, 3), np.nan)]), r"inertias\[1\].*finite"),
        (np.array([np.diag([1.0, 1.0, 1e-12])]), r"inertias\[0\].*positive"),
        ("abc", "array of numbers"),
    ],
)
def test_bad_inertias_name_the_index(inertias, match):
    with pytest.raises(InertiaError, match=match):
        batch.asymptotics(inertias)


def test_spd_criterion_matches_single_case():
    """Near-singular tensors are accepted or rejected exactly as PlanarInertia.from_matrix does."""
    for eps in (1e-9, 2e-10, 1e-10, 5e-11):
        m = np.diag([1.0, 1.0, eps])
        try:
            hs.PlanarInertia.from_matrix(m)
            single_ok = True
        except InertiaError:
            single_ok = False
        try:
            batch.inertia_components(m[None])
            batch_ok = True
        except InertiaError:
            batch_ok = False
        assert single_ok == batch_ok


def test_bad_initial_data():
    I = np.array([hs.PlanarInertia(**BASE).matrix] * 3)
    with pytest.raises(HydrosleighError, match=r"omega0 must be a number or have shape \(3,\)"):
        batch.trajectories(I, [1.0, 2.0], [1.0, 2.0, 3.0], [0.0, 1.0])
    with pytest.raises(HydrosleighError, match=r"v10\[1\] must be finite"):
        batch.trajectories(I, 1.0, [1.0, np.inf, 3.0], [0.0, 1.0])
    with pytest.raises(HydrosleighError, match="strictly increasing"):
        batch.trajectories(I, 1.0, 1.0, [1.0, 0.0])
    with pytest.raises(HydrosleighError, match="both omega0 and v10"):
        batch.asymptotics(I, omega0=[1.0, 1.0, 1.0])


def test_numba_kernel_equals_numpy_path():
    pytest.importorskip("numba", reason="numba (the [fast] extra) is not installed")
    rng = np.random.default_rng(11)
    rows = [_matrix(c) for c in CASES] * 40
    inertias = np.array(rows) * rng.uniform(0.8, 1.2, (len(rows), 1, 1))
    inertias = 0.5 * (inertias + inertias.transpose(0, 2, 1))
    fast = batch.asymptotics(inertias, engine="numba")
    slow = batch.asymptotics(inertias, engine="numpy")
    for name in batch.ASYMPTOTIC_FIELDS:
        np.testing.assert_allclose(np.asarray(fast[name], float), np.asarray(slow[name], float), rtol=1e-14,
                                   atol=0, equal_nan=True, err_msg=name)
    bad = inertias.copy()
    bad[37] = np.diag([1.0, 1.0, -1.0])
    with pytest.raises(InertiaError, match=r"inertias\[37\].*positive"):
        batch.asymptotics(bad, engine="numba")


def test_unknown_engine():
    with pytest.raises(HydrosleighError, match="engine"):
        batch.asymptotics(np.eye(3)[None], engine="cuda")


@pytest.mark.parametrize("t", [np.linspace(-40.0, 40.0, 401), np.linspace(-3.0, 900.0, 50), np.array([-5.0, 0.0, 2.0])])
def test_numba_trajectories_equal_numpy_path(t):
    pytest.importorskip("numba", reason="numba (the [fast] extra) is not installed")
    rows = _all_cases()
    inertias = np.array([_matrix(c) for c, _, _ in rows])
    omega0 = np.array([w for _, w, _ in rows])
    v10 = np.array([v for _, _, v in rows])
    fast = batch.trajectories(inertias, omega0, v10, t, phi0=0.4, x0=1.0, y0=2.0, engine="numba")
    slow = batch.trajectories(inertias, omega0, v10, t, phi0=0.4, x0=1.0, y0=2.0, engine="numpy")
    for name in ("omega", "v1", "phi", "x", "y"):
        scale = max(1.0, float(np.max(np.abs(getattr(slow, name)))))
        np.testing.assert_allclose(getattr(fast, name), getattr(slow, name), rtol=0, atol=1e-12 * scale, err_msg=name)


def test_mixed_panel_needs_run_in_bounded_groups(monkeypatch):
    """One fast-turning sleigh (|alpha| + |c1| ~ 270) among ordinary ones: grouped by panel need, the batch
    stays within the node budget and equals the single-case results."""
    from hydrosleigh.sleigh import trajectory

    monkeypatch.setattr(trajectory, "NODE_BUDGET", 1 << 16)
    fast = hs.PlanarInertia(J=5.0, L1=0.02, L2=0.9, M=6.1, N=14.2, Z=0.02).matrix
    inertias = np.array([_matrix(BASE)] * 40 + [fast] + [_matrix(CASES[5])] * 20)
    omega0, v10 = np.full(61, 0.3), np.full(61, -1.0)
    data = batch.asymptotics(inertias, omega0, v10, engine="numpy")
    t = np.linspace(-5.0, 5.0, 101)
    run = batch.trajectories(inertias, omega0, v10, t, engine="numpy")
    for i in (0, 40, 60):
        one = batch.asymptotics(inertias[i:i + 1], omega0[i:i + 1], v10[i:i + 1], engine="numpy")
        for name in ("limit_center_x", "limit_center_y", "past_center_x"):
            assert data[name][i] == pytest.approx(one[name][0], abs=1e-12)
        single = hs.PlanarSleigh(hs.PlanarInertia.from_matrix(inertias[i])).trajectory(0.3, -1.0, t)
        np.testing.assert_allclose(run.x[i], single.x, atol=1e-12)


def test_numba_limit_centres_equal_numpy_path():
    pytest.importorskip("numba", reason="numba (the [fast] extra) is not installed")
    rows = _all_cases()
    inertias = np.array([_matrix(c) for c, _, _ in rows])
    omega0 = np.array([w for _, w, _ in rows])
    v10 = np.array([v for _, _, v in rows])
    fast = batch.asymptotics(inertias, omega0, v10, phi0=0.2, x0=-1.0, y0=0.5, engine="numba")
    slow = batch.asymptotics(inertias, omega0, v10, phi0=0.2, x0=-1.0, y0=0.5, engine="numpy")
    for name in batch.INITIAL_FIELDS[5:]:
        np.testing.assert_allclose(fast[name], slow[name], rtol=1e-12, atol=1e-12, equal_nan=True, err_msg=name)


def test_without_numba(monkeypatch):
    """engine='numba' names the missing extra; 'auto' falls back to NumPy."""
    import sys

    from hydrosleigh.errors import OptionalDependencyError
    from hydrosleigh.kernels import _jit

    monkeypatch.setitem(sys.modules, "numba", None)
    _jit.numba_available.cache_clear()
    _jit.compiled.cache_clear()
    try:
        inertias = np.array([_matrix(BASE)] * 3)
        with pytest.raises(OptionalDependencyError, match=r"hydrosleigh\[fast\]"):
            batch.asymptotics(inertias, engine="numba")
        with pytest.raises(OptionalDependencyError, match=r"hydrosleigh\[fast\]"):
            batch.trajectories(inertias, 0.3, -1.0, np.linspace(-1.0, 1.0, 5), engine="numba")
        assert not _jit.numba_available()
        auto = batch.trajectories(inertias, 0.3, -1.0, np.linspace(-1.0, 1.0, 5))
        np.testing.assert_allclose(auto.x[0], hs.PlanarSleigh(hs.PlanarInertia(**BASE)).trajectory(
            0.3, -1.0, np.linspace(-1.0, 1.0, 5)).x, atol=1e-12)
    finally:
        _jit.numba_available.cache_clear()
        _jit.compiled.cache_clear()


def test_batch_asymptotics_against_independent_integration():
    """Batch fields against the EPS engine (DOP853, rtol 1e-12), not against the single-case code.

    For Z != 0: the limit centres are the positions of C = P + (L1/Z) (sin phi, -cos phi) at |T| = 45
    (Proposition 4.1 of [1]; C is frozen there to 1e-18), their distance is Theorem 4.2's, and on each
    limit circle |P - centre| is the radius. For Z = 0 the turning angle is the integrated change of phi.
    The energy is 1/2 xi^T I xi of the initial velocity. Tolerances: 1e-8 of the length scale, 1e-9 of angles.
    """
    cases = [(BASE, 0.3, -1.0), (CASES[5], -1.0, 3.0), (CASES[6], 2.0, 0.5), (CASES[1], 0.2, 1.0)]
    for c, w, v in cases:
        I = hs.PlanarInertia(**c)
        data = batch.asymptotics(I.matrix[None], [w], [v])
        system = hs.EPSSystem.planar_sleigh(I.matrix)
        assert float(data["energy"][0]) == pytest.approx(0.5 * np.array([w, v, 0.0]) @ I.matrix @ [w, v, 0.0],
                                                         rel=1e-13)
        # integrate far enough both ways that the transition is over (|A t| >= 45 beyond the centre)
        A = float(data["A"][0])
        centre_t = float(-data["tau0"][0] / A) if "tau0" in data else hs.PlanarSleigh(I).solution(w, v).time_shift
        t = np.array([centre_t - 45.0 / A, 0.0, centre_t + 45.0 / A])
        run = system.simulate([w, v, 0.0], np.unique(t), rtol=1e-12, atol=1e-14)
        if c["Z"] == 0.0:
            assert float(data["turning_angle"][0]) == pytest.approx(run.phi[-1] - run.phi[0], rel=1e-9)
            continue
        offset = c["L1"] / c["Z"]
        cx = run.x + offset * np.sin(run.phi)
        cy = run.y - offset * np.cos(run.phi)
        scale = abs(offset)
        past = np.array([data["past_center_x"][0], data["past_center_y"][0]])
        future = np.array([data["limit_center_x"][0], data["limit_center_y"][0]])
        np.testing.assert_allclose(past, [cx[0], cy[0]], atol=1e-8 * scale)
        np.testing.assert_allclose(future, [cx[-1], cy[-1]], atol=1e-8 * scale)
        assert float(data["center_distance"][0]) == pytest.approx(np.hypot(cx[-1] - cx[0], cy[-1] - cy[0]), rel=1e-7)
        assert float(data["radius"][0]) == pytest.approx(np.hypot(run.x[-1] - future[0], run.y[-1] - future[1]),
                                                         rel=1e-8)
