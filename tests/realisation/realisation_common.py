"""Shared inertia tensors and a slope fit for the realisation tests."""

import numpy as np

import hydrosleigh as hs

# the DESIGN.md example tensor (Z != 0) and a classical-like one (Z = 0)
HYDRO = hs.PlanarInertia(J=5.0, L1=1.5, L2=0.9, M=6.1, N=14.2, Z=4.4)
CLASSICAL = hs.PlanarInertia(J=5.0, L1=1.5, L2=0.9, M=6.1, N=7.0, Z=0.0)


def loglog_slope(x, y) -> float:
    """Least-squares slope of log y against log x."""
    return float(np.polyfit(np.log(np.asarray(x, float)), np.log(np.asarray(y, float)), 1)[0])
