"""
Fig. 2(b): from one circle to the other
=======================================

The path of the contact point P of the elliptic sleigh: it comes from the limit circle of the past (red) and
goes to the limit circle of the future (green), turning the other way, as the arrows on the circles show.
The radius is ``|L1/Z|`` (eq. (18)); the centres are the limit positions of the body point C
(Proposition 4.1), at the distance ``d`` of Theorem 4.2. The body is drawn during the transition; the dot is
its centre of mass.
"""

from hydrosleigh.plots import path_figure
from hydrosleigh.plots.paper import FIG2_SLEIGH, fig2_motion

sleigh, trajectory, asymptotics = fig2_motion()
figure = path_figure(trajectory, asymptotics, FIG2_SLEIGH, title="Trajectory of the elliptic sleigh")
print(f"radius {asymptotics.radius:.6g}, distance {asymptotics.center_distance:.6g}, "
      f"past {asymptotics.past_rotation}, future {asymptotics.limit_rotation}")
