"""Scale invariance, one validation for the single-case and batch paths, and bounded memory (issue 10, items
3, 4 and 8).

The reduced equations (eq. (16) of the reference paper) are homogeneous of degree 0 in the tensor: c I moves
exactly as I, only the energy (and D ~ c^2, E ~ c^3) scale. Tensors are normalised by a power of two inside,
so the motion is the same over 1e-150 .. 1e50 (entries beyond MAX_MAGNITUDE = 1e50 are refused, as
velocities are, with the same message in both paths).
"""

from __future__ import annotations

import tracemalloc

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from hydrosleigh import PlanarInertia, PlanarSleigh, batch
from hydrosleigh.errors import HydrosleighError, InertiaError
from hydrosleigh.sleigh import center_distance, limit_radius, solution_constants

BASE = dict(J=5.0, L1=1.5, L2=0.9, M=6.1, N=14.2, Z=4.4)
TENSORS = [BASE, {**BASE, "Z": 0.0}, {**BASE, "L1": 0.0}, {**BASE, "L1": 0.0, "Z": 0.0}]
T = np.linspace(-30.0, 30.0, 61)
SCALE_FREE = ("alpha", "beta", "c1", "c2", "radius", "center_point", "center_distance", "turning_angle", "loops",
              "limit_rotation", "past_rotation", "has_invariant_measure", "A", "sigma", "time_shift", "regime",
              "limit_centers")


def _close(a, b, label, rtol=1e-12, atol=1e-12):
    if a is None or b is None or isinstance(a, str | bool):
        assert a == b, label
    else:
        np.testing.assert_allclose(np.asarray(a, float), np.asarray(b, float), rtol=rtol, atol=atol, err_msg=label)


def _check_scale(c, fields, w=0.3, v=-1.0):
    reference = PlanarSleigh(PlanarInertia(**fields))
    scaled_matrix = c * PlanarInertia(**fields).matrix
    if np.max(np.abs(scaled_matrix)) > 1e50:
        with pytest.raises(InertiaError, match="at most 1e\\+50"):
            PlanarSleigh(scaled_matrix)
        with pytest.raises(InertiaError, match="at most 1e\\+50"):
            batch.trajectories(scaled_matrix[None], w, v, T)
        return
    sleigh = PlanarSleigh(scaled_matrix)
    one, other = reference.solution(w, v), sleigh.solution(w, v)
    for name in ("A", "tau0", "sigma", "alpha", "beta", "c1", "c2", "regime", "time_shift"):
        _close(getattr(other, name), getattr(one, name), name)
    # the energy to 1e-12, or where the reference's is subnormal (velocities ~1e-160) to the few ulps it has
    _close(other.energy, c * one.energy, "energy", atol=16 * c * np.finfo(float).smallest_subnormal)
    a, b = reference.trajectory(w, v, T), sleigh.trajectory(w, v, T)
    for name in ("omega", "v1", "phi", "x", "y"):
        _close(getattr(b, name), getattr(a, name), f"trajectory.{name}")
    _close(sleigh.reduced_rhs(w, v), reference.reduced_rhs(w, v), "reduced_rhs")
    for function in (center_distance, limit_radius, solution_constants):
        x, y = function(sleigh.inertia), function(reference.inertia)
        for key in (y or {}) if isinstance(y, dict) else ():
            _close(x[key], y[key], key)
        if not isinstance(y, dict):
            _close(x, y, function.__name__)
    run = batch.trajectories(scaled_matrix[None], w, v, T)
    for name in ("omega", "v1", "phi", "x", "y"):
        _close(getattr(run, name)[0], getattr(a, name), f"batch.{name}")
    tiny, huge = np.finfo(float).tiny, np.finfo(float).max
    D, E = c**2 * PlanarInertia(**fields).D, c**3 * PlanarInertia(**fields).E
    if tiny <= D <= huge and (fields["L1"] == fields["Z"] == 0.0 or tiny <= E <= huge):
        want, got = reference.asymptotics(w, v).as_dict(), sleigh.asymptotics(w, v).as_dict()
        for name in SCALE_FREE:
            _close(got[name], want[name], f"asymptotics.{name}")
        data = batch.asymptotics(scaled_matrix[None], [w], [v])
        _close(data["center_distance"][0], np.nan if want["center_distance"] is None else want["center_distance"],
               "batch center_distance")
    else:  # D ~ c^2 or E ~ c^3 beyond float64: refused by name in both paths
        with pytest.raises(InertiaError, match="not representable"):
            sleigh.asymptotics(w, v)
        with pytest.raises(InertiaError, match="not representable"):
            batch.asymptotics(scaled_matrix[None])


@pytest.mark.parametrize("c", [1e-150, 3.7e-120, 1e-90, 1e-30, 2.0**-7, 1.0, 7.0, 1e30, 1e48, 1e90, 1e150])
@pytest.mark.parametrize("fields", TENSORS, ids=["generic", "Z=0", "L1=0", "L1=Z=0"])
def test_motion_is_the_same_at_every_scale(c, fields):
    _check_scale(c, fields)


@settings(max_examples=25, deadline=None)
@given(st.floats(-150.0, 150.0), st.floats(-3.0, 3.0), st.floats(-3.0, 3.0))
def test_scale_invariance_property(exponent, w, v):
    if any(x != 0.0 and abs(x) < np.finfo(float).tiny for x in (w, v)):  # refused (the test below)
        with pytest.raises(HydrosleighError, match="subnormal"):
            PlanarSleigh(PlanarInertia(**BASE)).solution(w, v)
        return
    _check_scale(10.0**exponent, BASE, w, v)


def test_subnormal_velocities_are_refused_by_every_explicit_path():
    """A nonzero subnormal omega0 or v10 has lost its digits, and the explicit solution divides by an amplitude
    of its size: v10 = 5e-324 gave tau0 off by 4e-4 and a trajectory ended in an IndexError (found by the scale
    property above). Every explicit path refuses it, naming the field; 0 and the smallest normal number pass."""
    sleigh, matrix = PlanarSleigh(PlanarInertia(**BASE)), PlanarInertia(**BASE).matrix
    single = (sleigh.solution, lambda w, v: sleigh.trajectory(w, v, T), sleigh.asymptotics)
    many = (lambda w, v: batch.trajectories(matrix[None], w, v, T), lambda w, v: batch.asymptotics(matrix[None], w, v))
    for w, v, field in ((0.0, 5e-324, "v10"), (-1e-310, 0.3, "omega0")):
        for call in single:
            with pytest.raises(HydrosleighError, match=f"{field} must be 0 or at least .* subnormal"):
                call(w, v)
        for call in many:
            with pytest.raises(HydrosleighError, match=rf"{field}\[0\] must be 0 or at least .* subnormal"):
                call(w, v)
    tiny = np.finfo(float).tiny
    assert sleigh.solution(0.0, tiny).regime == "transition"
    assert np.all(np.isfinite(sleigh.trajectory(0.0, tiny, T).x))


def test_huge_velocities_are_refused_in_both_paths():
    I = PlanarInertia(**BASE).matrix
    with pytest.raises(HydrosleighError, match="omega0.*at most"):
        PlanarSleigh(I).trajectory(1e200, 0.0, T)
    with pytest.raises(HydrosleighError, match=r"omega0\[0\].*at most"):
        batch.trajectories(I[None], 1e200, 0.0, T)
    with pytest.raises(HydrosleighError, match=r"omega0\[0\].*at most"):
        batch.asymptotics(I[None], omega0=[1e200], v10=[0.0])


@pytest.mark.parametrize("engine", ["numpy", "numba"])
def test_huge_tensors_are_refused_in_every_engine(engine):
    if engine == "numba":
        pytest.importorskip("numba")
    I = 1e200 * PlanarInertia(**BASE).matrix
    with pytest.raises(InertiaError, match=r"inertias\[0\].*at most"):
        batch.trajectories(I[None], 0.3, -1.0, T, engine=engine)
    with pytest.raises(InertiaError, match=r"inertias\[0\].*at most"):
        batch.asymptotics(I[None], engine=engine)


@pytest.mark.parametrize("engine", ["numpy", "numba"])
def test_long_uniform_grids_at_huge_times(engine):
    """1e4 samples with |t| up to 1e22 on a uniform grid: finite, on the limit circles, in both engines."""
    if engine == "numba":
        pytest.importorskip("numba")
    I = PlanarInertia(**BASE)
    t = np.linspace(-1e22, 1e22, 10_001)
    run = batch.trajectories(I.matrix[None], 0.3, -1.0, t, engine=engine)
    assert np.all(np.isfinite(run.x)) and np.all(np.isfinite(run.phi))
    a = PlanarSleigh(I).asymptotics(0.3, -1.0)
    far = np.hypot(run.x[0, -1] - a.limit_centers[1][0], run.y[0, -1] - a.limit_centers[1][1])
    assert far == pytest.approx(a.radius, rel=1e-6)


def test_times_beyond_float64_are_refused():
    """Refused by the time grid's bound, or (past it) by the check that every output is finite."""
    I = PlanarInertia(**BASE).matrix
    with pytest.raises(HydrosleighError, match="t must be at most|not representable"):
        batch.trajectories(I[None], 3e40, 0.0, [0.0, 1e300])
    run = batch.trajectories(I[None], 1e50, 0.0, [-1e50, 0.0, 1e50])
    assert np.all(np.isfinite(run.phi)) and np.all(np.isfinite(run.x))


def test_output_size_is_checked_before_computing():
    I = PlanarInertia(**BASE).matrix
    message = r"37\.3 GiB \(5 arrays of 1000000 x 1000.*max_bytes = 2 GiB.*iter_trajectories"
    with pytest.raises(HydrosleighError, match=message):
        batch.trajectories(np.broadcast_to(I, (10**6, 3, 3)), 0.3, -1.0, np.linspace(0.0, 1.0, 1000))
    with pytest.raises(HydrosleighError, match="max_bytes"):
        batch.trajectories(np.broadcast_to(I, (100, 3, 3)), 0.3, -1.0, np.linspace(0.0, 1.0, 100), max_bytes=1000)


def test_streamed_chunks_equal_the_whole_and_bound_the_peak(monkeypatch):
    """iter_trajectories: the chunks are the rows of trajectories(); while streaming, the traced peak stays
    within four chunks' output plus the quadrature's workspace (at most 16 arrays of NODE_BUDGET floats),
    far below the whole output."""
    from hydrosleigh.sleigh import trajectory

    monkeypatch.setattr(trajectory, "NODE_BUDGET", 1 << 14)
    rng = np.random.default_rng(5)
    n, m = 4000, 400
    inertias = np.broadcast_to(PlanarInertia(**BASE).matrix, (n, 3, 3)) * rng.uniform(0.5, 2.0, (n, 1, 1))
    omega0, v10 = rng.normal(size=n), rng.normal(size=n)
    t = np.linspace(-10.0, 10.0, m)
    whole = batch.trajectories(inertias[:400], omega0[:400], v10[:400], t, engine="numpy")
    tracemalloc.start()
    try:
        for rows, chunk in batch.iter_trajectories(inertias, omega0, v10, t, engine="numpy", cases_per_chunk=200):
            if rows.start < 400:
                np.testing.assert_allclose(chunk.x, whole.x[rows], rtol=0, atol=1e-12)
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    chunk = 5 * 8 * 200 * m
    assert peak < 4 * chunk + 16 * 8 * (1 << 14) < 0.25 * 5 * 8 * n * m


@pytest.mark.parametrize("w, v", [(2.97e-160, 0.0), (0.0, -1e-170), (3e-155, 2e-155), (1e-100, 1e-100)])
def test_tiny_velocities_keep_the_amplitude(w, v):
    """A is homogeneous of degree one in the velocities: data scaled by 1e-160 (H ~ 1e-320 would be subnormal,
    found by the scale-invariance property) give A scaled by the same factor to 1e-15, the same tau0, sigma and
    regime, not a loss of precision or a false rest."""
    sleigh = PlanarSleigh(PlanarInertia(**BASE))
    unit = max(abs(w), abs(v))
    one, small = sleigh.solution(w / unit, v / unit), sleigh.solution(w, v)
    assert small.regime == one.regime
    np.testing.assert_allclose(small.A, one.A * unit, rtol=1e-15)
    for name in ("tau0", "sigma"):
        np.testing.assert_allclose(getattr(small, name), getattr(one, name), rtol=1e-14, atol=1e-15)


def test_tiny_velocities_on_a_huge_tensor_keep_the_energy():
    """Velocities ~1e-160 on a tensor scaled by 1e45: the energy ~1e-274 is a normal number, computed without the
    subnormal intermediate of the normalised tensor (1e-14 against the formula with the factors regrouped)."""
    fields = dict(BASE)
    w, v, c = 2.97e-160, -1.3e-160, 1e45
    sleigh = PlanarSleigh(c * PlanarInertia(**fields).matrix)
    J, L2, M = fields["J"], fields["L2"], fields["M"]
    unit = 1e160
    want = 0.5 * (J * (w * unit) ** 2 + M * (v * unit) ** 2 - 2.0 * L2 * (w * unit) * (v * unit)) * c / unit / unit
    np.testing.assert_allclose(sleigh.solution(w, v).energy, want, rtol=1e-14)
    np.testing.assert_allclose(batch.asymptotics(sleigh.inertia.matrix[None], [w], [v])["energy"][0], want,
                               rtol=1e-14)
