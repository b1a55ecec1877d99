"""
Fig. 3: classical sleighs and their limit lines
===============================================

Without fluid (``Z = 0``) the limit motions are straight lines, and the heading turns by
``Delta phi = sigma c1 pi = sigma pi sqrt(m (I + m a^2)) / (m a)`` between them (end of section 4 of the
reference paper). With ``m = a = 1`` and ``I = 1.25, 8, 24`` the turning angles are 1.5 pi, 3 pi and 5 pi:
0, 1 and 2 loops. The dashed lines are the true asymptotes, from the closed forms; the arrows give the
sense of motion on each. For odd multiples of pi the two lines coincide.
"""

import numpy as np

from hydrosleigh.plots import FIG3_CASES, classical_sleighs

figure = classical_sleighs(FIG3_CASES)
for case in FIG3_CASES:
    angle = case.sleigh().asymptotics(case.omega0, case.v10).turning_angle
    print(f"{case.describe()}: turning angle {angle / np.pi:.4g} pi")
