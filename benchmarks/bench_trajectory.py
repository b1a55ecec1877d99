"""Exact planar trajectories against their closed-form floor and against compiled-RHS integrators (issue 14).

Run: ``PYTHONPATH=src python benchmarks/bench_trajectory.py``. The case is the built-in elliptic sleigh from
``(omega0, v10) = (0.3, -1.0)`` on ``linspace(-S, S, m)``. Every time is the median of ``ROUNDS`` rounds after
one warm-up call; all rows of one case are measured in the same run, interleaved round by round:

- the floor: the closed forms (eqs. (20), (22): one ``exp``, ``arctan``, ``log1p``, ``tanh``) and ``cos, sin``
  of the heading at every sample, nothing else, as a NumPy expression and as a compiled loop (the same kernels);
- ``PlanarSleigh.trajectory(engine=...)``: the whole ``PlanarTrajectory`` (velocities, momenta, the multiplier,
  heading, positions, energy);
- numbalsoda's DOP853 (Hairer's Fortran code) with a numba ``cfunc`` right-hand side of the 5-state system, at
  ``rtol 1e-13, atol 1e-15`` (an optional peer: "not installed" without numbalsoda), and SciPy's DOP853 at
  ``rtol 1e-10, atol 1e-12``.

Errors are the largest position error over about 200 of the samples, relative to the limit radius ``|L1/Z|``,
against the mpmath reference of ``_mp_reference.py`` (20 digits; closed forms written out in mpmath and
Gauss--Legendre quadrature of the reconstruction, independent of the code under test).
"""

from __future__ import annotations

import sys

import numpy as np
from _common import interleaved, row, solve_planar
from _mp_reference import reference

from hydrosleigh import PlanarSleigh
from hydrosleigh.kernels import sleigh as ks
from hydrosleigh.kernels._jit import compiled, jit
from hydrosleigh.kernels.sleigh import heading, unit_velocities
from hydrosleigh.scenario import load_scenario

OMEGA0, V10 = 0.3, -1.0
SPANS = (10.0, 30.0, 1000.0)
SIZES = (1001, 100_001)
ROUNDS = 9
PEER_RTOL, PEER_ATOL = 1e-13, 1e-15


def floor_numpy(t, A, tau0, sigma_c1, sigma_c2, alpha, beta, offset):
    T = A * t + tau0
    phi, sech = heading(T, sigma_c1, alpha, offset)
    u_omega, u_v1 = unit_velocities(alpha, beta, sigma_c1, sigma_c2, np.tanh(T), sech)
    return A * u_omega, A * u_v1, phi, np.cos(phi), np.sin(phi)


@jit
def floor_loop(t, A, tau0, sigma_c1, sigma_c2, alpha, beta, offset, out):
    """The closed forms and ``cos, sin`` of the heading at each sample into ``out`` ``(5, m)``."""
    for k in range(t.size):
        T = A * t[k] + tau0
        phi, sech = heading(T, sigma_c1, alpha, offset)
        u_omega, u_v1 = unit_velocities(alpha, beta, sigma_c1, sigma_c2, np.tanh(T), sech)
        out[0, k], out[1, k], out[2, k] = A * u_omega, A * u_v1, phi
        out[3, k], out[4, k] = np.cos(phi), np.sin(phi)


def numbalsoda_peer(inertia):
    """``solve(t) -> (5, m)`` with numbalsoda's DOP853 and a compiled RHS, or ``None`` without numbalsoda."""
    try:
        import numba
        from numbalsoda import dop853, lsoda_sig
    except ImportError:
        return None

    @numba.cfunc(lsoda_sig)
    def rhs(_t, u, du, p):  # p = J, L1, L2, M, Z, D, direction
        w, v, phi, s = u[0], u[1], u[2], p[6]
        factor = (p[1] * w + p[4] * v) / p[5]
        du[0] = s * factor * (p[2] * w - p[3] * v)
        du[1] = s * factor * (p[0] * w - p[2] * v)
        du[2] = s * w
        du[3] = s * v * np.cos(phi)
        du[4] = s * v * np.sin(phi)

    address = rhs.address
    base = [inertia.J, inertia.L1, inertia.L2, inertia.M, inertia.Z, inertia.D]
    forward, backward = np.array(base + [1.0]), np.array(base + [-1.0])
    u0 = np.array([OMEGA0, V10, 0.0, 0.0, 0.0])

    def solve(t):
        out = np.empty((5, t.size))
        ahead, behind = t >= 0.0, t < 0.0
        if ahead.any():
            grid = np.concatenate([[0.0], t[ahead]]) if t[ahead][0] > 0.0 else t[ahead]
            usol, _ = dop853(address, u0, grid, data=forward, rtol=PEER_RTOL, atol=PEER_ATOL, mxstep=10**8)
            out[:, ahead] = usol[grid.size - ahead.sum():].T
        if behind.any():
            grid = np.concatenate([[0.0], -t[behind][::-1]])
            usol, _ = dop853(address, u0, grid, data=backward, rtol=PEER_RTOL, atol=PEER_ATOL, mxstep=10**8)
            out[:, behind] = usol[1:][::-1].T
        return out

    return solve


def _error(x, y, ref, pick, radius) -> float:
    return float(np.max(np.hypot(x[pick] - ref[3], y[pick] - ref[4]))) / radius


def case(sleigh, peer, m: int, span: float, scipy_rounds: int) -> list[dict]:
    inertia = sleigh.inertia
    radius = abs(inertia.L1 / inertia.Z)
    t = np.linspace(-span, span, m)
    pick = np.unique(np.linspace(0, m - 1, 201).round().astype(int))
    ref = reference(inertia, OMEGA0, V10, t[pick])
    sol = sleigh.solution(OMEGA0, V10)
    constants = (sol.A, sol.tau0, sol.sigma * sol.c1, sol.sigma * sol.c2, sol.alpha, sol.beta,
                 float(ks.heading_offset(sol.tau0, sol.sigma * sol.c1, sol.alpha, 0.0)))
    out = np.empty((5, m))
    loop = compiled(floor_loop)
    functions = {
        "floor numpy": lambda: floor_numpy(t, *constants),
        "floor numba": lambda: loop(t, *constants, out),
        "numpy": lambda: sleigh.trajectory(OMEGA0, V10, t, engine="numpy"),
        "numba": lambda: sleigh.trajectory(OMEGA0, V10, t, engine="numba"),
    }
    if peer is not None:
        functions["numbalsoda"] = lambda: peer(t)
    s = interleaved(functions, rounds=ROUNDS)
    scipy_s = interleaved({"scipy": lambda: solve_planar(inertia, OMEGA0, V10, t)}, rounds=scipy_rounds)["scipy"]
    label = f"exact trajectory, {m} samples, span +-{span:g}"
    errors = {}
    for engine in ("numpy", "numba"):
        traj = sleigh.trajectory(OMEGA0, V10, t, engine=engine)
        errors[engine] = f"{_error(traj.x, traj.y, ref, pick, radius):.1e} r"
    scipy_run = solve_planar(inertia, OMEGA0, V10, t)
    scipy_error = f"SciPy DOP853 (rtol 1e-10): {_error(scipy_run[3], scipy_run[4], ref, pick, radius):.1e} r"
    rows = [row(label, "closed forms + sin/cos: floor (numba)", s["floor numba"], "the same floor (NumPy)",
                s["floor numpy"], "the floor kernel", note=f"{1e9 * s['floor numba'] / m:.0f} ns/sample")]
    for engine in ("numpy", "numba"):
        rows.append(row(label, f"PlanarSleigh.trajectory(engine={engine!r})", s[engine], f"floor ({engine})",
                        s[f"floor {engine}"], ">= 0.5x (within 2x of the floor)", errors[engine]))
    target = ">= 5x" if m <= 1001 else ">= 3x"
    for engine in ("numba", "numpy"):
        if peer is None:
            rows.append(row(label, f"PlanarSleigh.trajectory(engine={engine!r})", s[engine],
                            "numbalsoda DOP853 (rtol 1e-13): not installed", s[engine], target, errors[engine]))
            continue
        peer_run = peer(t)
        rows.append(row(label, f"PlanarSleigh.trajectory(engine={engine!r})", s[engine],
                        "numbalsoda DOP853, compiled RHS (rtol 1e-13)", s["numbalsoda"], target, errors[engine],
                        f"numbalsoda: {_error(peer_run[3], peer_run[4], ref, pick, radius):.1e} r"))
    rows.append(row(label, "PlanarSleigh.trajectory(engine='numba')", s["numba"], "SciPy DOP853 (rtol 1e-10)",
                    scipy_s, "faster", errors["numba"], scipy_error + f" ({scipy_rounds} rounds)"))
    return rows


def small(sleigh) -> list[dict]:
    """11 samples: the cost above the Python overhead (the same call at rest, which has no transition)."""
    t = np.linspace(-30.0, 30.0, 11)
    s = interleaved({"rest": lambda: sleigh.trajectory(0.0, 0.0, t, engine="numpy"),
                     "numpy": lambda: sleigh.trajectory(OMEGA0, V10, t, engine="numpy"),
                     "numba": lambda: sleigh.trajectory(OMEGA0, V10, t, engine="numba")}, rounds=200)
    return [row("exact trajectory, 11 samples, span +-30", f"PlanarSleigh.trajectory(engine={e!r})", s[e],
                "the same call at rest (Python overhead)", s["rest"], "<= overhead + 20 us",
                note=f"{1e6 * (s[e] - s['rest']):+.0f} us over the overhead") for e in ("numpy", "numba")]


def big(sleigh) -> list[dict]:
    m, span = 1_000_001, 30.0
    t = np.linspace(-span, span, m)
    sol = sleigh.solution(OMEGA0, V10)
    constants = (sol.A, sol.tau0, sol.sigma * sol.c1, sol.sigma * sol.c2, sol.alpha, sol.beta,
                 float(ks.heading_offset(sol.tau0, sol.sigma * sol.c1, sol.alpha, 0.0)))
    out = np.empty((5, m))
    loop = compiled(floor_loop)
    s = interleaved({"floor numpy": lambda: floor_numpy(t, *constants), "floor numba": lambda: loop(t, *constants, out),
                     "numpy": lambda: sleigh.trajectory(OMEGA0, V10, t, engine="numpy"),
                     "numba": lambda: sleigh.trajectory(OMEGA0, V10, t, engine="numba")}, rounds=7, budget=60.0)
    label = f"exact trajectory, {m} samples, span +-{span:g}"
    return [row(label, f"PlanarSleigh.trajectory(engine={e!r})", s[e], f"floor ({e})", s[f"floor {e}"],
                ">= 0.5x (within 2x of the floor)") for e in ("numpy", "numba")]


def batch_rows() -> list[dict]:
    """``batch.trajectories`` of 10,000 random designs (those of ``bench_batch.py``) on 201 samples: time per case
    against the floor of 201 samples (the closed forms of one case, at 201 x 10,000 samples, per case)."""
    from _common import random_designs

    from hydrosleigh import batch

    cases, m = 10_000, 201
    inertias = random_designs(cases, seed=1)
    rng = np.random.default_rng(2)
    omega0, v10 = rng.uniform(-1.0, 1.0, cases), rng.uniform(-2.0, 2.0, cases)
    t = np.linspace(-20.0, 20.0, m)
    many = np.linspace(-20.0, 20.0, m * cases)
    sleigh = PlanarSleigh(load_scenario(None).inertia)
    sol = sleigh.solution(OMEGA0, V10)
    constants = (sol.A, sol.tau0, sol.sigma * sol.c1, sol.sigma * sol.c2, sol.alpha, sol.beta,
                 float(ks.heading_offset(sol.tau0, sol.sigma * sol.c1, sol.alpha, 0.0)))
    loop = compiled(floor_loop)
    s = interleaved({"floor": lambda: loop(many, *constants, np.empty((5, many.size))),
                     "numba": lambda: batch.trajectories(inertias, omega0, v10, t, engine="numba")}, rounds=7,
                    budget=30.0)
    s.update(interleaved({"numpy": lambda: batch.trajectories(inertias, omega0, v10, t, engine="numpy")}, rounds=3))
    label = f"{cases} exact trajectories, {m} samples (per case)"
    return [row(label, f"batch.trajectories(engine={e!r})", s[e] / cases, "floor (numba), 201 samples",
                s["floor"] / cases, "<= 10 us per case", note=f"{1e6 * s[e] / cases:.1f} us per case")
            for e in ("numba", "numpy")]


def run() -> list[dict]:
    sleigh = PlanarSleigh(load_scenario(None).inertia)
    sleigh.trajectory(OMEGA0, V10, np.linspace(-1.0, 1.0, 11), engine="numba")  # compile or load the cache
    peer = numbalsoda_peer(sleigh.inertia)
    rows = small(sleigh)
    for m in SIZES:
        for span in SPANS:
            rows.extend(case(sleigh, peer, m, span, scipy_rounds=7 if m <= 1001 else 3))
    rows.extend(big(sleigh))
    rows.extend(batch_rows())
    return rows


if __name__ == "__main__":
    from run_all import print_table

    print_table(run())
    sys.exit(0)
