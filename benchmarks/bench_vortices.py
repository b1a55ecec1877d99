"""A cylinder with 10 point vortices: the library's vectorised right-hand side against a plain-Python one.

Both integrate the same equations (:mod:`hydrosleigh.kernels.vortices`) with SciPy's DOP853 at rtol 1e-12
over the same time span; the baseline evaluates the right-hand side with Python loops over the vortices
(complex arithmetic, no NumPy inside), the way the equations are usually first written. Accuracy: the
energy drift of each run and the largest difference of the final states.
"""

from __future__ import annotations

import math

import numpy as np
from _common import best_time, row
from scipy.integrate import solve_ivp

from hydrosleigh.kernels import vortices as kernel
from hydrosleigh.models.vortices import CylinderWithVortices

RADIUS, MASS, DENSITY, GAMMA0 = 1.0, 2.0, 1.0, 0.5
SPAN = 20.0


def _placements(n: int = 10, seed: int = 3):
    rng = np.random.default_rng(seed)
    angles = np.linspace(0.0, 2 * np.pi, n, endpoint=False) + rng.uniform(-0.2, 0.2, n)
    radii = rng.uniform(2.5, 6.0, n)
    strengths = rng.uniform(0.3, 1.2, n) * rng.choice([-1.0, 1.0], n)
    return [((r * math.cos(a), r * math.sin(a)), g) for r, a, g in zip(radii, angles, strengths, strict=True)]


def _plain_rhs(gammas):
    """The same field with Python loops (complex numbers, no arrays)."""
    n = len(gammas)
    total_mass = MASS + DENSITY * math.pi * RADIUS**2
    c = 1.0 / (2j * math.pi)

    def rhs(_t, y):
        Z, V = complex(y[0], y[1]), complex(y[2], y[3])
        z = [complex(y[4 + k], y[4 + n + k]) for k in range(n)]
        images = [Z + RADIUS**2 / (zk - Z).conjugate() for zk in z]
        dz = []
        for j in range(n):
            zeta = z[j] - Z
            w = RADIUS**2 * V / zeta**2 + GAMMA0 * c / zeta
            for k in range(n):
                if k != j:
                    w += gammas[k] * c / (z[j] - z[k])
                w += gammas[k] * c * (1.0 / zeta - 1.0 / (z[j] - images[k]))
            dz.append(w.conjugate())
        force = GAMMA0 * V
        for k in range(n):
            zeta = z[k] - Z
            force += gammas[k] * (dz[k] + RADIUS**2 * (dz[k] - V).conjugate() / zeta.conjugate() ** 2)
        dV = 1j * DENSITY * force / total_mass
        return [V.real, V.imag, dV.real, dV.imag] + [d.real for d in dz] + [d.imag for d in dz]

    return rhs


def run():
    placements = _placements()
    body = CylinderWithVortices(radius=RADIUS, mass=MASS, density=DENSITY, circulation=GAMMA0)
    t = np.linspace(0.0, SPAN, 201)
    seconds, result = best_time(lambda: body.simulate((0.0, 0.0), (0.3, 0.1), placements, t), repeats=3)
    gammas = [g for _, g in placements]
    y0 = np.concatenate([[0.0, 0.0, 0.3, 0.1], [p[0] for p, _ in placements], [p[1] for p, _ in placements]])
    plain = _plain_rhs(gammas)
    baseline_seconds, reference = best_time(lambda: solve_ivp(plain, (0.0, SPAN), y0, method="DOP853", t_eval=t,
                                                              rtol=1e-12, atol=1e-12), repeats=2)
    parameters = (RADIUS, body.total_mass, DENSITY, GAMMA0, np.array(gammas))
    energy0 = kernel.cylinder_vortex_energy(y0, *parameters)
    plain_drift = abs(kernel.cylinder_vortex_energy(reference.y[:, -1], *parameters) - energy0) / abs(energy0)
    final = np.stack([reference.y[4:14, -1], reference.y[14:, -1]], -1)
    difference = float(np.max(np.abs(result.vortices[-1] - final)))
    return [row("cylinder + 10 vortices, t = 0..20, DOP853 rtol 1e-12", "CylinderWithVortices.simulate (NumPy RHS)",
                seconds, "same equations, plain-Python RHS, DOP853", baseline_seconds, "faster than plain Python",
                accuracy=f"energy drift {result.drift('energy'):.1e} (plain {plain_drift:.1e}); "
                         f"final vortices differ by {difference:.1e}")]


if __name__ == "__main__":
    from run_all import print_table

    print_table(run())
