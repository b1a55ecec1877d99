"""An independent reference for the tests of the sleigh with circulation: DOP853 on the reduced
equations with the reconstruction (omega, v1, phi, x, y), forwards and backwards from t = 0."""

import numpy as np
from scipy.integrate import solve_ivp

from hydrosleigh import PlanarInertia
from hydrosleigh.models.circulation import CirculationSleigh

from hydro_testing import random_spd


def reference(sleigh, omega0, v10, t, rtol=1e-12, atol=1e-13):
    """``(N, 5)`` samples of omega, v1, phi, x, y at ``t`` (phi0 = x0 = y0 = 0)."""

    def rhs(_t, y):
        d_omega, d_v1 = sleigh.reduced_rhs(y[0], y[1])
        return [d_omega, d_v1, y[0], y[1] * np.cos(y[2]), y[1] * np.sin(y[2])]

    t = np.asarray(t, dtype=float)
    out = np.empty((t.size, 5))
    for mask in (t >= 0, t < 0):
        if not mask.any():
            continue
        index = np.flatnonzero(mask)[np.argsort(np.abs(t[mask]))]
        sol = solve_ivp(rhs, (0.0, t[index[-1]]), [omega0, v10, 0.0, 0.0, 0.0], t_eval=t[index], rtol=rtol,
                        atol=atol, method="DOP853")
        out[index] = sol.y.T
    return out


def sleigh_at_energy_ratio(rng, ratio, omega0, v10, density=1.0):
    """A random sleigh whose shift chi = kappa c1 puts (omega0, v10) at ``ratio`` times the critical
    energy (``H = ratio H_c``); the sign of the circulation is random."""
    inertia = PlanarInertia.from_matrix(random_spd(rng, 3))
    h = 0.5 * (inertia.J * omega0**2 + inertia.M * v10**2 - 2 * inertia.L2 * omega0 * v10)
    chi = np.sqrt(2.0 * (h / ratio) * inertia.E / inertia.D) * rng.choice([-1.0, 1.0])
    c1, c2 = 0.8, rng.normal()
    return CirculationSleigh(inertia, circulation=chi / (c1 * density), density=density, conformal_center=(c1, c2))
