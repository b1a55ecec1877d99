"""
Fig. 1: the elliptic sleigh
===========================

The elliptic sleigh in its body frame: the outline, the major axis at the angle theta from the blade, the
blade at the contact point P with the frame E1 (along the blade), E2, and the centre of mass, which lies on
the body. In (a) P is the centre of the ellipse; in (b) it is off the centre, which makes the fluid's
added inertia couple rotation and translation too.
"""

from hydrosleigh.plots import sleigh_diagram
from hydrosleigh.plots.paper import FIG1B_SLEIGH, FIG2_SLEIGH

fig1a = sleigh_diagram(FIG2_SLEIGH, title="(a) P at the centre of the ellipse")
fig1b = sleigh_diagram(FIG1B_SLEIGH, title="(b) P off the centre")
print(FIG2_SLEIGH)
