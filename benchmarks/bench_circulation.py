"""The sleigh with circulation (issue 11): exact trajectories and asymptotic data against SciPy's DOP853.

Run: ``PYTHONPATH=src python benchmarks/bench_circulation.py``. The built-in elliptic sleigh with a
circulation whose shift ``kappa c1`` puts the initial data at half the critical energy (periodic motion)
or at twice it (asymptotic motion). The baseline integrates the 5-state system (omega, v1, phi, x, y)
with ``solve_ivp(method="DOP853", rtol=1e-10, atol=1e-12)``; the reference for the error is DOP853 at
``rtol=1e-13, atol=1e-15``; errors are the largest position error over the samples relative to the size
of the path. The asymptotics row's baseline is the one DOP853 run over a period that the rosette centre
needs (periodic) or the run across the transition that the limit centres need (asymptotic).
"""

from __future__ import annotations

import math
import sys

import numpy as np
from _common import best_time, row
from scipy.integrate import solve_ivp

from hydrosleigh.models.circulation import CirculationSleigh
from hydrosleigh.scenario import load_scenario

OMEGA0, V10 = 0.3, -1.0


def _sleigh(ratio: float) -> CirculationSleigh:
    inertia = load_scenario(None).inertia
    h = 0.5 * (inertia.J * OMEGA0**2 + inertia.M * V10**2 - 2 * inertia.L2 * OMEGA0 * V10)
    chi = math.sqrt(2.0 * (h / ratio) * inertia.E / inertia.D)
    return CirculationSleigh(inertia, circulation=chi / 0.5, density=1.0, conformal_center=(0.5, 0.1))


def _solve(sleigh, t, rtol, atol):
    I, chi = sleigh.inertia, sleigh.chi
    J, L1, L2, M, Z, D = I.J, I.L1, I.L2, I.M, I.Z, I.D

    def rhs(_t, s):
        w, v, phi = s[0], s[1], s[2]
        factor = (L1 * w + Z * v - chi) / D
        return [factor * (L2 * w - M * v), factor * (J * w - L2 * v), w, v * math.cos(phi), v * math.sin(phi)]

    y0 = [OMEGA0, V10, 0.0, 0.0, 0.0]
    parts = []
    back, ahead = t[t < 0.0][::-1], t[t >= 0.0]
    if back.size:
        parts.append(solve_ivp(rhs, (0.0, back[-1]), y0, method="DOP853", t_eval=back, rtol=rtol, atol=atol).y[:, ::-1])
    if ahead.size:
        parts.append(solve_ivp(rhs, (0.0, max(ahead[-1], 1e-300)), y0, method="DOP853", t_eval=ahead, rtol=rtol,
                               atol=atol).y)
    return np.concatenate(parts, axis=1)


def run() -> list[dict]:
    rows = []
    for name, ratio in (("periodic", 0.5), ("asymptotic", 2.0)):
        sleigh = _sleigh(ratio)
        data = sleigh.asymptotics(OMEGA0, V10)
        assert data.motion == name
        prm = sleigh.parameters(OMEGA0, V10)
        span = 5.0 * data.period if name == "periodic" else 40.0 / float(prm.rate)
        t = np.linspace(-span, span, 1001)
        reference = _solve(sleigh, t, 1e-13, 1e-15)
        size = float(np.max(np.hypot(reference[3], reference[4])))

        def error(x, y, ref=reference, size=size):
            return f"{np.max(np.hypot(x - ref[3], y - ref[4])) / size:.1e} of the path"

        baseline_s, scipy_run = best_time(lambda s=sleigh, t=t: _solve(s, t, 1e-10, 1e-12), repeats=3)
        seconds, traj = best_time(lambda s=sleigh, t=t: s.trajectory(OMEGA0, V10, t), repeats=20)
        rows.append(row(f"circulation, {name}, 1001 samples", "CirculationSleigh.trajectory (exact)", seconds,
                        "solve_ivp DOP853 (5 states)", baseline_s, ">= 5x, error <= 1e-10", error(traj.x, traj.y),
                        f"DOP853 itself: {error(scipy_run[3], scipy_run[4])}"))
        window = np.array([0.0, data.period]) if name == "periodic" else np.array([-span, 0.0, span])
        base_s, _ = best_time(lambda s=sleigh, w=window: _solve(s, w, 1e-10, 1e-12), repeats=3)
        asym_s, _ = best_time(lambda s=sleigh: s.asymptotics(OMEGA0, V10), repeats=20)
        rows.append(row(f"circulation, {name}, asymptotic data", "CirculationSleigh.asymptotics", asym_s,
                        "DOP853 over the window it needs", base_s, ">= 10x"))
    return rows


if __name__ == "__main__":
    from run_all import print_table

    print_table(run())
    sys.exit(0)
