"""Shared helpers of the benchmarks: best-of and median timing, the 5-state planar system for SciPy, test designs."""

from __future__ import annotations

import math
import statistics
import time

import numpy as np
from scipy.integrate import solve_ivp

RTOL, ATOL = 1e-10, 1e-12  # the SciPy baseline's tolerances (DOP853)


def best_time(function, repeats: int = 5, budget: float = 2.0):
    """Smallest wall time of ``repeats`` calls (fewer if they exceed ``budget`` seconds) and the last value."""
    best, value, spent = math.inf, None, 0.0
    for _ in range(repeats):
        start = time.perf_counter()
        value = function()
        elapsed = time.perf_counter() - start
        best, spent = min(best, elapsed), spent + elapsed
        if spent > budget:
            break
    return best, value


def interleaved(functions: dict, rounds: int, budget: float = 20.0) -> dict:
    """Median wall time of each function over ``rounds`` rounds (fewer past ``budget`` s), run one after the other
    in every round; a warm-up call first."""
    times = {name: [] for name in functions}
    for function in functions.values():
        function()
    started = time.perf_counter()
    for _ in range(rounds):
        for name, function in functions.items():
            start = time.perf_counter()
            function()
            times[name].append(time.perf_counter() - start)
        if time.perf_counter() - started > budget:
            break
    return {name: statistics.median(values) for name, values in times.items()}


def planar_rhs(inertia):
    """The reduced equations (eq. (16) of the reference paper) and the reconstruction
    (eq. (17)) on the 5-state ``(omega, v1, phi, x, y)``, in plain floats."""
    # float(): the same Python floats whatever type a revision's PlanarInertia returns (NumPy scalars made the
    # same right-hand side 1.6x slower in round 1's tree, and the baseline must not depend on the tree timed)
    J, L1, L2, M, Z, D = (float(getattr(inertia, name)) for name in ("J", "L1", "L2", "M", "Z", "D"))
    cos, sin = math.cos, math.sin

    def rhs(_t, s):
        w, v, phi = s[0], s[1], s[2]
        factor = (L1 * w + Z * v) / D
        return [factor * (L2 * w - M * v), factor * (J * w - L2 * v), w, v * cos(phi), v * sin(phi)]

    return rhs


def solve_planar(inertia, omega0, v10, t, rtol=RTOL, atol=ATOL):
    """SciPy DOP853 from the state at t = 0, backwards and forwards: ``(5, len(t))``."""
    rhs = planar_rhs(inertia)
    y0 = [omega0, v10, 0.0, 0.0, 0.0]
    parts = []
    back = t[t < 0.0][::-1]
    if back.size:
        parts.append(solve_ivp(rhs, (0.0, back[-1]), y0, method="DOP853", t_eval=back, rtol=rtol,
                               atol=atol).y[:, ::-1])
    if np.any(t == 0.0):
        parts.append(np.array(y0)[:, None])
    ahead = t[t > 0.0]
    if ahead.size:
        parts.append(solve_ivp(rhs, (0.0, ahead[-1]), y0, method="DOP853", t_eval=ahead, rtol=rtol,
                               atol=atol).y)
    return np.concatenate(parts, axis=1)


def random_designs(n: int, seed: int = 0) -> np.ndarray:
    """``n`` symmetric positive-definite tensors around the built-in example's (entries +-30 %)."""
    from hydrosleigh.scenario import load_scenario

    base = load_scenario(None).inertia.matrix
    rng = np.random.default_rng(seed)
    out = np.empty((0, 3, 3))
    while out.shape[0] < n:
        noise = rng.uniform(0.7, 1.3, (2 * n, 3, 3))
        candidates = base * 0.5 * (noise + noise.transpose(0, 2, 1))
        good = np.all(np.linalg.eigvalsh(candidates) > 1e-3, axis=1)
        out = np.concatenate([out, candidates[good]])
    return out[:n]


def row(benchmark, measured, seconds, baseline, baseline_seconds, target, accuracy="", note=""):
    return {"benchmark": benchmark, "measured": measured, "seconds": seconds, "baseline": baseline,
            "baseline_seconds": baseline_seconds, "ratio": baseline_seconds / seconds, "target": target,
            "accuracy": accuracy, "note": note}
