"""Batch asymptotic data with circulation: every circulation kernel through each engine on extreme inputs,
the batch against the single-case API, zero circulation bit for bit, and bad input.

Inputs: a generic tensor and one with ``L1 = Z = 0`` (``E = 0``: every motion periodic); ``chi = kappa c1``
of 0, 1e-160 and order one; data at rest, periodic (below the critical energy), asymptotic (above it), on
the critical ellipse (``H = H_c`` to rounding), at the tangent point and elsewhere on the shifted line of
equilibria. Engines agree to 1e-12 relative (1e-300 absolute) with non-finite results equal; the batch
equals the single case to 1e-12 (the same kernels; positions relative to the length scale).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from hydrosleigh import PlanarInertia, PlanarSleigh, batch
from hydrosleigh.errors import HydrosleighError
from hydrosleigh.kernels import circulation as kc
from hydrosleigh.kernels import circulation_data as kd
from hydrosleigh.kernels import circulation_regimes as kr
from hydrosleigh.models.circulation_batch import CIRCULATION_FIELDS, MOTIONS, NO_MOTION

RTOL, ATOL = 1e-12, 1e-300
BASE = dict(J=5.0, L1=1.5, L2=0.9, M=6.1, N=14.2, Z=4.4)
TENSORS = [BASE, {**BASE, "L1": 0.0, "Z": 0.0}, dict(J=2.0, L1=0.6, L2=0.2, M=3.0, N=4.0, Z=0.5)]
CHIS = [0.0, 1e-160, 0.7, -2.3]


def _data(c, chi):
    """Initial data of every kind for the tensor ``c`` and ``chi`` (module docstring)."""
    I = PlanarInertia(**c)
    e1w, e1v, e2w, e2v = (float(x) for x in kc.ellipse_basis(I.J, I.L1, I.L2, I.M, I.Z))
    out = [(0.0, 0.0), (0.3, -1.0), (-2.0, 3.5), (1e-3, 2e-3)]
    if I.E > 0.0 and chi != 0.0:
        hc = float(kc.critical_energy(I.J, I.L1, I.L2, I.M, I.Z, chi))
        r = math.sqrt(2.0 * hc)
        tw, tv = (float(x) for x in kc.tangent_point(I.J, I.L1, I.L2, I.M, I.Z, chi))
        out += [(r * (e1w * math.cos(a) + e2w * math.sin(a)), r * (e1v * math.cos(a) + e2v * math.sin(a)))
                for a in (0.3, 2.0, -1.2)]  # on the critical ellipse
        out += [(tw, tv), (tw - 0.8 * I.Z, tv + 0.8 * I.L1), (0.5 * tw, 0.5 * tv), (3.0 * tw, 3.0 * tv)]
    return out


def _records():
    rows = [(c, chi, w, v) for c in TENSORS for chi in CHIS for w, v in _data(c, chi)]
    get = lambda key: np.array([PlanarInertia(**c).as_dict()[key] for c, _, _, _ in rows])  # noqa: E731
    J, L1, L2, M, Z = (get(k) for k in ("J", "L1", "L2", "M", "Z"))
    n = len(rows)
    return dict(J=J, L1=L1, L2=L2, M=M, Z=Z, chi=np.array([r[1] for r in rows]),
                omega0=np.array([r[2] for r in rows]), v10=np.array([r[3] for r in rows]),
                phi0=np.linspace(-2.0, 3.0, n), x0=np.linspace(-1.0, 1.0, n), y0=np.linspace(2.0, -2.0, n))


R = _records()


def _phase():
    with np.errstate(divide="ignore", invalid="ignore"):
        return kc.phase(*(R[k] for k in ("J", "L1", "L2", "M", "Z", "chi", "omega0", "v10")))


P = dict(zip(kc.Parameters._fields, _phase(), strict=True))
P["motion"] = np.asarray(P["motion"], dtype=np.float64)
P["t"] = np.linspace(-7.0, 9.0, R["J"].size)
P["psi"] = P["psi0"] + P["rate"] * P["t"]
P["distance"] = np.full(R["J"].size, np.nan)
P["span"] = np.full(R["J"].size, 2.0 * np.pi)
V = {**R, **P}
PRM = ("A", "nu", "rate", "psi0", "branch", "R0", "e1w", "e1v", "e2w", "e2v")
KERNELS = [
    (kc.critical_energy, ("J", "L1", "L2", "M", "Z", "chi"), ()),
    (kc.ellipse_basis, ("J", "L1", "L2", "M", "Z"), ()),
    (kc.phase, ("J", "L1", "L2", "M", "Z", "chi", "omega0", "v10"), ()),
    (kc.period_of, ("motion", "rate"), ()),
    (kc.rotation_of, ("motion", "A", "nu", "rate", "branch", "R0", "e2w"), ()),
    (kc.limit_states, ("motion", *PRM), ()),
    (kc.limit_radius, ("omega0", "v10"), ()),
    (kr.angle_periodic, ("A", "nu", "rate", "branch", "psi"), ()),
    (kr.angle_asymptotic, ("A", "nu", "rate", "branch", "psi"), ()),
    (kr.angle_critical, ("A", "nu", "rate", "branch", "psi"), ()),
    (kr.quad_periodic, ("A", "nu", "rate", "branch", "psi0", "t"), ()),
    (kr.quad_asymptotic, ("A", "nu", "rate", "branch", "psi0", "t"), ()),
    (kr.quad_critical, ("A", "nu", "rate", "branch", "psi0", "t"), ()),
    (kd.panel_width, ("A", "nu", "rate", "branch", "R0", "e1w", "e2w", "distance"), (True,)),
    (kd.panel_width, ("A", "nu", "rate", "branch", "R0", "e1w", "e2w", "distance"), (False,)),
    (kd.path_panels, ("A", "nu", "rate", "branch", "R0", "e1w", "e2w", "span"), (True,)),
    (kd.path_heading, ("A", "nu", "rate", "psi0", "branch", "R0", "e1w", "e2w", "t"), (True,)),
    (kd.path_heading, ("A", "nu", "rate", "psi0", "branch", "R0", "e1w", "e2w", "t"), (False,)),
    (kd.path_integrand, (*PRM, "psi"), (True,)),
    (kd.path_integrand, (*PRM, "psi"), (False,)),
    (kd.to_plane, ("omega0", "v10", "phi0", "x0", "y0"), ()),
    (kd.drift, ("rate", "psi", "omega0", "v10", "phi0", "x0", "y0"), ()),
    (kd.closed_fields, ("J", "L1", "L2", "M", "Z", "chi", "omega0", "v10", "phi0", "x0", "y0"), ()),
]


# the regime's own formulas take the records of that regime
REGIME_OF = {kr.angle_periodic: kc.PERIODIC, kr.quad_periodic: kc.PERIODIC, kr.angle_asymptotic: kc.ASYMPTOTIC,
             kr.quad_asymptotic: kc.ASYMPTOTIC, kr.angle_critical: kc.CRITICAL, kr.quad_critical: kc.CRITICAL}


def _rows(kernel, lead):
    if kernel in REGIME_OF:
        return np.flatnonzero(P["motion"] == REGIME_OF[kernel])
    if kernel in (kd.path_heading, kd.path_integrand, kd.panel_width, kd.path_panels):
        return np.flatnonzero(P["motion"] == (kc.PERIODIC if lead[0] else kc.ASYMPTOTIC))
    return np.arange(P["motion"].size)


def _tuple(value):
    return tuple(np.asarray(x, dtype=np.float64) for x in (value if isinstance(value, tuple) else (value,)))


def assert_agree(got, want, label, rtol=RTOL):
    got, want = np.broadcast_arrays(np.asarray(got, dtype=np.float64), np.asarray(want, dtype=np.float64))
    finite = np.isfinite(want)
    assert np.array_equal(np.isfinite(got), finite), f"{label}: finiteness differs"
    assert np.array_equal(got[~finite], want[~finite], equal_nan=True), f"{label}: non-finite values differ"
    np.testing.assert_allclose(got[finite], want[finite], rtol=rtol, atol=ATOL, err_msg=label)


def test_inputs_cover_every_motion():
    kinds = {kc.MOTIONS[int(m)] for m in P["motion"]}
    assert kinds == set(kc.MOTIONS)
    assert np.any((R["chi"] == 1e-160) & (P["motion"] == kc.ASYMPTOTIC))


@pytest.mark.parametrize("kernel, names, lead", KERNELS, ids=[f"{k.__name__}{lead}" for k, _, lead in KERNELS])
def test_circulation_kernel_agrees_across_engines(kernel, names, lead):
    pytest.importorskip("numba", reason="numba (the [fast] extra) is not installed")
    from hydrosleigh.kernels._jit import compiled

    rows = _rows(kernel, lead)
    assert rows.size >= 3
    args = [V[n][rows] for n in names]
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        reference = _tuple(kernel(*lead, *args))
    fast = compiled(kernel)
    # numba's engine for circulation is the scalar loop data_rows: each kernel is compiled on scalars there,
    # never on arrays (an array signature would be test-only and costs up to 40 s of compilation per kernel)
    for i in range(args[0].size):
        for k, (got, want) in enumerate(zip(_tuple(fast(*lead, *(a[i] for a in args))), reference, strict=True)):
            assert_agree(got, want[i], f"{kernel.__name__}[{k}] numba on scalars, case {i}")


def test_quadrature_kernels_agree_across_engines():
    """``path_integral`` (one period) and ``asymptotic_centre`` on the records of their motion."""
    pytest.importorskip("numba", reason="numba (the [fast] extra) is not installed")
    from hydrosleigh.kernels._jit import compiled

    for motion, periodic in ((kc.PERIODIC, True), (kc.ASYMPTOTIC, False)):
        rows = np.flatnonzero(P["motion"] == motion)
        p = [P[n][rows] for n in PRM]
        args = (*p, p[3], p[3] + 2.0 * np.pi, 64, kd.NODES, kd.WEIGHTS)
        reference = kd.path_integral(periodic, *args)
        for i in range(rows.size):  # on scalars, as data_rows calls it (see above)
            scalar = compiled(kd.path_integral)(periodic, *(a[i] for a in p), p[3][i], p[3][i] + 2.0 * np.pi, 64,
                                                kd.NODES, kd.WEIGHTS)
            assert_agree(scalar, np.array(reference)[:, i], f"path_integral {motion} scalar {i}")
    rows = np.flatnonzero(P["motion"] == kc.ASYMPTOTIC)
    p = [P[n][rows] for n in PRM]
    for sign in (-1.0, 1.0):
        with np.errstate(divide="ignore", invalid="ignore"):
            reference = kd.asymptotic_centre(sign, *p, 128, kd.NODES, kd.WEIGHTS)
        for i in range(rows.size):
            got = compiled(kd.asymptotic_centre)(sign, *(a[i] for a in p), 128, kd.NODES, kd.WEIGHTS)
            assert_agree(got, np.array(reference)[:, i], f"asymptotic_centre {sign} scalar {i}")


def _batch(engine):
    tensors = np.array([PlanarInertia(J=j, L1=a, L2=b, M=m, N=14.2, Z=z).matrix
                        for j, a, b, m, z in zip(R["J"], R["L1"], R["L2"], R["M"], R["Z"], strict=True)])
    # the tensor of BASE has N = 14.2; the third has N = 4.0 (N does not enter the motion)
    return tensors, batch.asymptotics(tensors, R["omega0"], R["v10"], R["phi0"], R["x0"], R["y0"], engine=engine,
                                      circulation=R["chi"] / 0.5, density=1.0, conformal_center=[0.5, -0.3])


def _length_scale(data):
    """The size of a motion: 1, the limit radius, or the length ``|v10| T`` of one period's path (the
    period's displacement is an oscillatory integral over it)."""
    path = np.nan_to_num(np.hypot(R["omega0"], R["v10"]) * data["period"])
    return np.maximum(np.maximum(1.0, np.nan_to_num(np.abs(data["past_radius"]))), path)


def test_batch_engines_agree():
    pytest.importorskip("numba", reason="numba (the [fast] extra) is not installed")
    _, slow = _batch("numpy")
    _, fast = _batch("numba")
    scale = _length_scale(slow)
    for name in slow:
        if name.endswith(("_x", "_y")) and name.startswith(("past_center", "limit_center", "drift_center")):
            np.testing.assert_allclose(fast[name] / scale, slow[name] / scale, rtol=RTOL, atol=1e-12, equal_nan=True,
                                       err_msg=name)  # 1e-12 relative, or of the length scale near zero
        else:
            assert_agree(fast[name], slow[name], name)


def _single(i):
    c = {k: R[k][i] for k in ("J", "L1", "L2", "M", "Z")}
    sleigh = PlanarSleigh(PlanarInertia(**c, N=14.2), R["chi"][i] / 0.5, 1.0, (0.5, -0.3))
    return sleigh.asymptotics(R["omega0"][i], R["v10"][i], R["phi0"][i], R["x0"][i], R["y0"][i])


def _close(value, want, label, rtol=1e-12, scale=1.0):
    if want is None:
        assert np.isnan(value), f"{label}: {value} where the single case has None"
    else:
        assert abs(value - want) <= rtol * max(abs(want), scale), f"{label}: {value} != {want}"


def test_batch_equals_single_case():
    _, data = _batch("numpy")
    refused = 0
    critical = np.flatnonzero(P["motion"] == kc.CRITICAL)
    swinging = np.flatnonzero((R["chi"] == 1e-160) & (R["L1"] == 0.0) & (P["motion"] == kc.PERIODIC))
    for i in sorted(set(range(0, R["J"].size, 2)) | set(critical[:2]) | set(swinging)):
        try:
            single = _single(i)
        except HydrosleighError as exc:  # more than MAX_PANELS panels: the batch leaves the quadrature's fields nan
            assert "panels" in str(exc) and R["chi"][i] == 1e-160 and R["Z"][i] == R["L1"][i] == 0.0
            assert all(np.isnan(data[f"drift_{name}"][i]) for name in ("center_x", "center_y", "velocity_x",
                                                                         "velocity_y"))
            refused += 1
            continue
        code = int(data["motion"][i])
        assert MOTIONS[code] == single.motion, i
        for name in ("critical_energy", "period", "rotation_per_period", "past_radius", "future_radius", "energy",
                     "A", "time_shift", "radius", "center_distance", "turning_angle"):
            want = getattr(single, name)
            if name == "critical_energy" and want is not None and math.isinf(want):
                want = None
            _close(data[name][i], want, f"{name}[{i}]")
        scale = _length_scale(data)[i]
        for name in ("drift_center", "drift_velocity"):
            pair = getattr(single, name)
            for k, axis in enumerate("xy"):
                _close(data[f"{name}_{axis}"][i], None if pair is None else pair[k], f"{name}_{axis}[{i}]", scale=scale)
        centres = single.limit_centers
        for j, name in enumerate(("past_center", "limit_center")):
            for k, axis in enumerate("xy"):
                want = None if centres is None else centres[j][k]
                _close(data[f"{name}_{axis}"][i], want, f"{name}_{axis}[{i}]", rtol=1e-10, scale=scale)
        senses = {"counterclockwise": 1, "clockwise": -1, None: 0}
        assert data["limit_rotation"][i] == senses[single.limit_rotation]
        assert data["past_rotation"][i] == senses[single.past_rotation]
    assert refused == 3  # E = 0 and chi = 1e-160: the heading swings by ~1e161 radians within a period


def test_zero_circulation_is_bit_for_bit():
    tensors, _ = _batch("numpy")
    plain = batch.asymptotics(tensors, R["omega0"], R["v10"], R["phi0"], R["x0"], R["y0"], engine="numpy")
    zero = batch.asymptotics(tensors, R["omega0"], R["v10"], R["phi0"], R["x0"], R["y0"], engine="numpy",
                             circulation=0.0, conformal_center=(0.3, 0.1))
    off_axis = batch.asymptotics(tensors, R["omega0"], R["v10"], engine="numpy", circulation=2.0,
                                 conformal_center=(0.0, 0.4))  # kappa c1 = 0: c2 does not enter the motion
    bare = batch.asymptotics(tensors, R["omega0"], R["v10"], engine="numpy")
    for name, values in plain.items():
        assert values.dtype == zero[name].dtype and np.array_equal(values, zero[name], equal_nan=True), name
        assert np.array_equal(bare[name], off_axis[name], equal_nan=True), name
    assert set(zero) == set(plain) | set(CIRCULATION_FIELDS)
    assert np.all(zero["critical_energy"] == 0.0)
    moving = plain["regime"] == 0
    assert np.all(zero["motion"][moving] == kc.ASYMPTOTIC)
    assert np.array_equal(zero["past_radius"][moving], plain["radius"][moving], equal_nan=True)


def test_without_initial_data_and_broadcasting():
    inertia = PlanarInertia(**TENSORS[2])
    gammas = np.array([0.0, 1.0, -4.0])
    data = batch.asymptotics(inertia.matrix[None], circulation=gammas, conformal_center=[[0.5, 0.1]] * 3)
    assert list(data["motion"]) == [NO_MOTION] * 3
    for k, gamma in enumerate(gammas):
        single = PlanarSleigh(inertia, gamma, 1.0, (0.5, 0.1)).asymptotics()
        _close(data["critical_energy"][k], single.critical_energy, "critical_energy")
        _close(data["radius"][k], single.radius, "radius")
        assert single.motion is None


@pytest.mark.parametrize("kwargs, field", [
    (dict(circulation=[1.0, np.nan]), "circulation"),
    (dict(circulation=np.inf), "circulation"),
    (dict(circulation=1.0, conformal_center=[0.1, 0.2, 0.3]), "conformal_center"),
    (dict(circulation=1.0, conformal_center=0.4), "conformal_center"),
    (dict(circulation=1.0, conformal_center=[np.nan, 0.0]), "conformal_center"),
    (dict(circulation=1.0, density=-1.0), "density"),
    (dict(circulation=[1.0, 2.0, 3.0]), "broadcast"),
])
def test_bad_input_names_the_field(kwargs, field):
    tensors = np.array([PlanarInertia(**BASE).matrix] * 2)
    with pytest.raises(HydrosleighError, match=field):
        batch.asymptotics(tensors, 0.3, -1.0, **kwargs)
