"""The limit cycle of a driven hydrodynamic sleigh: shooting against settling by a long integration.

Run: ``PYTHONPATH=src python benchmarks/bench_drive.py``. Measured: :func:`hydrosleigh.models.cycles.
find_limit_cycle` (5 settling periods from rest, then Newton on the period map with the monodromy from the
variational equations, DOP853 at rtol 1e-12). Baseline: SciPy DOP853 on the reduced equations (plain
floats, rtol 1e-12) from rest, period after period, until the state repeats to 1e-10 -- what one does
without shooting; with Floquet multipliers up to 0.59 that takes about 45 periods.
"""

from __future__ import annotations

import math
import sys

import numpy as np
from _common import best_time, row
from scipy.integrate import solve_ivp

from hydrosleigh import PlanarInertia
from hydrosleigh.models.cycles import find_limit_cycle
from hydrosleigh.models.driven import DrivenSleigh
from hydrosleigh.models.laws import TimeLaw

INERTIA = PlanarInertia(J=5.0, L1=1.5, L2=0.9, M=6.1, N=14.2, Z=4.4)
J_R, AMPLITUDE, FREQUENCY, BIAS, C_W, C_1 = 1.0, 3.0, 1.5, 0.2, 0.5, 1.0


def _settle(tolerance: float = 1e-10, max_periods: int = 500):
    J, L1, L2, M, Z = INERTIA.J - J_R, INERTIA.L1, INERTIA.L2, INERTIA.M, INERTIA.Z
    D = J * M - L2 * L2

    def rhs(t, y):
        w, v = y
        u = BIAS + AMPLITUDE * math.sin(FREQUENCY * t)
        K = L1 * w + Z * v
        fw, f1 = -C_W * w, -C_1 * v
        return [(K * (L2 * w - M * v) + M * (fw - u) + L2 * f1) / D,
                (K * (J * w - L2 * v) + L2 * (fw - u) + J * f1) / D]

    period, state = 2.0 * math.pi / FREQUENCY, np.zeros(2)
    for n in range(max_periods):
        sol = solve_ivp(rhs, (n * period, (n + 1) * period), state, method="DOP853", rtol=1e-12, atol=1e-14)
        new = sol.y[:, -1]
        if np.max(np.abs(new - state)) < tolerance:
            return new, n + 1
        state = new
    return state, max_periods


def run() -> list[dict]:
    sleigh = DrivenSleigh(INERTIA, rotor_inertia=J_R, torque=TimeLaw.sine(AMPLITUDE, FREQUENCY, offset=BIAS),
                          damping=[C_W, C_1])
    seconds, cycle = best_time(lambda: find_limit_cycle(sleigh), repeats=3, budget=10.0)
    baseline_s, (settled, periods) = best_time(_settle, repeats=3, budget=10.0)
    difference = float(np.max(np.abs(np.array(cycle.state) - settled)))
    balance = max(abs(v) for v in cycle.balance.values())
    return [row("limit cycle of a driven hydrodynamic sleigh", "models.cycles.find_limit_cycle (shooting)",
                seconds, f"SciPy DOP853 settling from rest ({periods} periods to 1e-10)", baseline_s, "faster",
                f"|shooting - settled| = {difference:.0e}",
                f"{cycle.iterations} Newton steps, |Floquet| <= {np.max(np.abs(cycle.floquet_multipliers)):.2f}, "
                f"balance laws {balance:.0e}")]


if __name__ == "__main__":
    from run_all import print_table

    print_table(run())
    sys.exit(0)
