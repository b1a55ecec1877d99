"""Every kernel through each engine on the same inputs, extreme ones included.

The NumPy engine calls a kernel on arrays; the numba engine calls its compilation
(``hydrosleigh.kernels._jit.compiled``) on the same arrays and, element by element, on scalars (the typing
the compiled loops use). Results agree to 1e-12 relative (or 1e-300 absolute), and non-finite results are
equal (NaN where NaN, the same infinity). Inputs: a generic tensor, ``Z = 1e-160``, ``L1 = 0``, ``Z = 0``,
``L1 = Z = 0``, data on the line of equilibria, at rest, and phases ``|A t|`` up to 1e8.
"""

from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("numba", reason="numba (the [fast] extra) is not installed")

from hydrosleigh import PlanarInertia, batch  # noqa: E402
from hydrosleigh.kernels import drift_series as ds  # noqa: E402
from hydrosleigh.kernels import limit_centres as klc  # noqa: E402
from hydrosleigh.kernels import positions as kp  # noqa: E402
from hydrosleigh.kernels import sleigh as ks  # noqa: E402
from hydrosleigh.kernels import special  # noqa: E402
from hydrosleigh.kernels._jit import compiled  # noqa: E402

RTOL, ATOL = 1e-12, 1e-300
BASE = dict(J=5.0, L1=1.5, L2=0.9, M=6.1, N=14.2, Z=4.4)
TENSORS = [BASE, {**BASE, "Z": 1e-160}, {**BASE, "L1": 0.0}, {**BASE, "Z": 0.0}, {**BASE, "L1": 0.0, "Z": 0.0},
           dict(J=1.0, L1=2.0, L2=-0.2, M=6.1, N=14.2, Z=0.3)]
PHASES = np.array([-1e8, -1e3, -40.5, -2.0, -1e-9, 0.0, 1e-9, 0.7, 40.0, 1e3, 1e8])


def _initial(c):
    """Generic data, data on the line of equilibria L1 omega + Z v1 = 0, and rest."""
    on_line = (-c["Z"] * 0.7, c["L1"] * 0.7) if (c["Z"], c["L1"]) != (0.0, 0.0) else (0.4, 0.2)
    return [(0.3, -1.0), (-1.0, 3.0), on_line, (0.0, 0.0)]


def _cases():
    """Arrays (one entry per tensor, datum and phase) of everything the kernels take."""
    rows = [(c, w, v, s) for c in TENSORS for w, v in _initial(c) for s in PHASES]
    get = lambda key: np.array([c[key] for c, _, _, _ in rows])  # noqa: E731
    J, L1, L2, M, Z = (get(k) for k in ("J", "L1", "L2", "M", "Z"))
    omega0 = np.array([w for _, w, _, _ in rows])
    v10 = np.array([v for _, _, v, _ in rows])
    s = np.array([p for _, _, _, p in rows])
    with np.errstate(divide="ignore", invalid="ignore"):
        D, E, alpha, beta, c1, c2 = ks.solution_constants(J, L1, L2, M, Z)
        H, A, sigma, tau0, _regime = ks.explicit_constants(J, L1, L2, M, Z, D, E, omega0, v10, 1.0)
    return dict(J=J, L1=L1, L2=L2, M=M, Z=Z, D=D, E=E, alpha=alpha, beta=beta, c1=c1, c2=c2, H=H, A=A, sigma=sigma,
                tau0=tau0, omega0=omega0, v10=v10, s=s, sc1=sigma * c1, sc2=sigma * c2, phi0=np.linspace(-2, 3, s.size),
                x0=np.linspace(-1, 1, s.size), y0=np.linspace(2, -2, s.size), line=Z == 0.0, t=s / 7.0)


CASES = _cases()
_e = np.exp(-np.abs(CASES["s"]))
EXTRA = dict(e=_e, e2=_e * _e, a=np.abs(CASES["s"]), tanh=np.tanh(CASES["s"]), sech=special.sech(CASES["s"]),
             tiny_and_huge=np.abs(CASES["s"]) * np.logspace(-300, 300, CASES["s"].size),
             energy_scale=np.exp2(np.linspace(-200, 200, CASES["s"].size).round()))

KERNELS = [
    (special.exp_parts, ("s",)), (special.gd_from, ("s", "e")), (special.log2cosh_from, ("a", "e2")),
    (special.sech_from, ("e", "e2")), (special.log_cosh, ("s",)), (special.sech, ("s",)),
    (special.gudermannian, ("s",)), (special.cosh_minus_cos_over_sinh, ("alpha", "c1")),
    (ks.reduced_determinant, ("J", "L2", "M")), (ks.line_energy, ("J", "L1", "L2", "M", "Z")),
    (ks.solution_constants, ("J", "L1", "L2", "M", "Z")), (ks.kinetic_energy, ("J", "L2", "M", "omega0", "v10")),
    (ks.amplitude, ("H", "D", "E")), (ks.power_of_two_scale, ("tiny_and_huge",)),
    (ks.explicit_constants, ("J", "L1", "L2", "M", "Z", "D", "E", "omega0", "v10", "energy_scale")),
    (ks.unit_velocities, ("alpha", "beta", "sc1", "sc2", "tanh", "sech")),
    (ks.heading, ("s", "sc1", "alpha", "phi0")),
    (ks.heading_offset, ("tau0", "sc1", "alpha", "phi0")), (ks.point_c, ("sigma", "Z", "L1", "D")),
    (ks.body_point, ("x0", "y0", "s", "L1")), (ks.limit_radius, ("L1", "Z")),
    (ks.center_distance, ("D", "Z", "alpha", "c1")), (ks.turning_angle, ("c1", "Z", "L1")),
    (ks.stability_rate, ("E", "D")), (ks.limit_rotation, ("Z",)), (ks.has_invariant_measure, ("L1", "Z")),
    (ks.uniform_motion, ("omega0", "v10", "t", "phi0", "x0", "y0")),
    (ks.asymptotic_fields, ("J", "L1", "L2", "M", "Z")),
    (kp.clamp, ("s",)), (kp.panel_width, ("alpha", "sc1")), (kp.along_heading, ("sech", "s")),
    (kp.c_integrand, ("s", "sc1", "alpha", "phi0")),
    (kp.integrand, ("s", "sc1", "alpha", "phi0", "line", "beta", "sc2")),
    (kp.window_span, ("s", "t", "tau0")),
    (ds.z_of, ("e",)),
    (klc.limit_centre_points, ("A", "s", "sigma", "alpha", "beta", "c1", "c2", "Z", "L1", "D", "phi0", "x0", "y0")),
]


def _args(names):
    return [CASES[n] if n in CASES else EXTRA[n] for n in names]


def _tuple(value):
    return tuple(np.asarray(v, dtype=np.float64) for v in (value if isinstance(value, tuple) else (value,)))


def assert_agree(got, want, label):
    got, want = np.broadcast_arrays(np.asarray(got, dtype=np.float64), np.asarray(want, dtype=np.float64))
    finite = np.isfinite(want)
    assert np.array_equal(np.isfinite(got), finite), f"{label}: finiteness differs"
    assert np.array_equal(got[~finite], want[~finite], equal_nan=True), f"{label}: non-finite values differ"
    np.testing.assert_allclose(got[finite], want[finite], rtol=RTOL, atol=ATOL, err_msg=label)


@pytest.mark.parametrize("kernel, names", KERNELS, ids=[k.__name__ for k, _ in KERNELS])
def test_kernel_agrees_across_engines(kernel, names):
    args = _args(names)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        reference = _tuple(kernel(*args))
    fast = compiled(kernel)
    for k, (got, want) in enumerate(zip(_tuple(fast(*args)), reference, strict=True)):
        assert_agree(got, want, f"{kernel.__name__}[{k}] numba on arrays")
    pick = range(0, args[0].size, 7)
    for i in pick:
        for k, (got, want) in enumerate(zip(_tuple(fast(*(a[i] for a in args))), reference, strict=True)):
            assert_agree(got, want[i], f"{kernel.__name__}[{k}] numba on scalars, case {i}")


def test_scalar_decisions_agree():
    for ratio in (1e-320, 1e-3, 0.5, 1.0, 1.5, 7.2, 1e30):
        for intervals in (1.0, 10.0, 1e4):
            want = kp.grid_layout(ratio, intervals)
            assert compiled(kp.grid_layout)(ratio, intervals) == want
            assert compiled(kp.grid_is_cheaper)(intervals, *want, 80.0, 0.5) == kp.grid_is_cheaper(
                intervals, *want, 80.0, 0.5)
    for t in (np.linspace(-3.0, 5.0, 11), np.array([-1.0, 0.0, 2.5]), np.linspace(-1e22, 1e22, 10_001)):
        assert bool(compiled(kp.uniform)(t)) == bool(kp.uniform(t))


def test_asymptotic_rows_loop_equals_numpy_fields():
    c = CASES
    out = np.empty((14, c["J"].size))
    compiled(ks.asymptotic_rows)(c["J"], c["L1"], c["L2"], c["M"], c["Z"], out)
    with np.errstate(divide="ignore", invalid="ignore"):
        want = ks.asymptotic_fields(c["J"], c["L1"], c["L2"], c["M"], c["Z"])
    for k in range(14):
        assert_agree(out[k], want[k], f"asymptotic_rows[{k}]")


def _matrices():
    return np.array([PlanarInertia(**c).matrix for c in TENSORS for _ in _initial(c)])


def _data():
    pairs = [p for c in TENSORS for p in _initial(c)]
    return np.array([w for w, _ in pairs]), np.array([v for _, v in pairs])


def test_batch_asymptotics_agree_across_engines():
    """Including Z = 1e-160: Theorem 4.2 divides by |Z| after the root in every path (d ~ 1.6e160)."""
    omega0, v10 = _data()
    fast = batch.asymptotics(_matrices(), omega0, v10, engine="numba")
    slow = batch.asymptotics(_matrices(), omega0, v10, engine="numpy")
    for name in batch.ASYMPTOTIC_FIELDS + batch.INITIAL_FIELDS[:5]:
        assert_agree(fast[name], slow[name], name)
    tiny = [i for i, c in enumerate(c for c in TENSORS for _ in _initial(c)) if c["Z"] == 1e-160][0]
    assert 1e160 < slow["center_distance"][tiny] < 1e161
    for name in batch.INITIAL_FIELDS[5:]:  # sampled (NumPy) against integrated (numba): 1e-9 of the scale
        scale = np.maximum(1.0, np.abs(slow["radius"]))
        np.testing.assert_allclose(fast[name] / scale, slow[name] / scale, rtol=0, atol=1e-9, equal_nan=True)


@pytest.mark.parametrize("span", [40.0, 1e8])
def test_batch_trajectories_agree_across_engines(span):
    """Positions on a uniform grid to |A t| = span: 1e-12 of the length scale, plus the conditioning of
    sin(phi) at large phi (4 eps |phi| r: an ulp of phi ~ 1e8 moves P by ~1e-8 r in any implementation)."""
    omega0, v10 = _data()
    t = np.linspace(-span, span, 401)
    fast = batch.trajectories(_matrices(), omega0, v10, t, phi0=0.3, x0=1.0, y0=-2.0, engine="numba")
    slow = batch.trajectories(_matrices(), omega0, v10, t, phi0=0.3, x0=1.0, y0=-2.0, engine="numpy")
    for name in ("omega", "v1", "phi"):
        assert_agree(getattr(fast, name), getattr(slow, name), name)
    radius = np.array([1.0 + abs(c["L1"] / c["Z"]) if c["Z"] else 1.0 + abs(c["L1"]) for c in TENSORS
                       for _ in _initial(c)])[:, None]
    path = 1.0 + np.maximum(np.abs(slow.x), np.abs(slow.y))
    tol = 1e-12 * np.maximum(path, np.minimum(radius, 1e12)) + 4 * np.finfo(float).eps * np.abs(slow.phi) * radius
    for name in ("x", "y"):
        assert np.all(np.abs(getattr(fast, name) - getattr(slow, name)) <= tol), name


def test_auto_does_not_import_numba_for_small_work():
    """Below AUTO_NUMBA_WORK elements engine="auto" runs NumPy without importing numba."""
    import os
    import subprocess
    import sys

    import hydrosleigh

    root = os.path.dirname(os.path.dirname(hydrosleigh.__file__))
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([root, os.environ.get("PYTHONPATH", "")])}
    code = ("import sys, numpy as np, hydrosleigh as hs\n"
            "from hydrosleigh import batch\n"
            "I = hs.PlanarInertia(J=5.0, L1=1.5, L2=0.9, M=6.1, N=14.2, Z=4.4)\n"
            "hs.PlanarSleigh(I).trajectory(0.3, -1.0, np.linspace(-40.0, 40.0, 1001))\n"
            "batch.trajectories(np.array([I.matrix] * 50), 0.3, -1.0, np.linspace(-5.0, 5.0, 201))\n"
            "batch.asymptotics(np.array([I.matrix] * 1000), [0.3] * 1000, [-1.0] * 1000)\n"
            "assert 'numba' not in sys.modules\n")
    subprocess.run([sys.executable, "-c", code], check=True, env=env)


def test_auto_rule_thresholds_by_kind():
    """engine="auto" takes numba from each kind's break-even on, and never for the circulation's records (no
    faster compiled); an explicit engine is kept whatever the work."""
    from hydrosleigh.sleigh.engine import AUTO_NUMBA_WORK, select_engine

    for kind, threshold in AUTO_NUMBA_WORK.items():
        if np.isfinite(threshold):
            assert select_engine("auto", int(threshold) - 1, kind) == "numpy"
            assert select_engine("auto", int(threshold), kind) == "numba"
        else:
            assert select_engine("auto", 10**15, kind) == "numpy"
        assert select_engine("numpy", 10**15, kind) == "numpy" and select_engine("numba", 0, kind) == "numba"
    assert AUTO_NUMBA_WORK["trajectory"] > AUTO_NUMBA_WORK["trajectories"]
