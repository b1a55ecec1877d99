"""
Fig. 2(a): the reduced phase portrait
=====================================

The reduced equations (eq. (16) of the reference paper) in the plane (omega, v1): energy ellipses (grey),
the line of equilibria ``L1 omega + Z v1 = 0`` with its stable half (filled) and unstable half (empty,
Proposition 3.2, eigenvalue ``-s E / D``), and the explicit solutions (eq. (20)) with arrows in the direction
of time. Each trajectory runs from an unstable to a stable equilibrium on its ellipse.
"""

import hydrosleigh as hs
from hydrosleigh.plots import phase_portrait
from hydrosleigh.plots.paper import FIG2_SLEIGH

sleigh = hs.PlanarSleigh(FIG2_SLEIGH.total_inertia())
figure = phase_portrait(sleigh)
print(sleigh.inertia)
