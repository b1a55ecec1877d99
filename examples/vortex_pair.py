"""A vortex pair passes the bladed body: the body is turned and the pair is carried along.

Run: ``python examples/vortex_pair.py [OUTDIR]`` (default ``docs/images``); writes ``vortex_pair.png``
and ``vortex_pair.gif`` and prints the body's net turn and the energy drift of the run.
"""

import sys
from pathlib import Path

import numpy as np

from hydrosleigh.models.vortices import BladedCylinderWithVortices
from hydrosleigh.plots.vortices import animate_vortices, vortex_figure

body = BladedCylinderWithVortices(radius=1.0, mass=2.0, inertia=0.8, contact_point=(-0.9, 0.0))
pair = [((7.0, 2.6), 2.5), ((7.0, 1.2), -2.5)]  # counterclockwise above, clockwise below: it moves along +x
t = np.linspace(0.0, 16.0, 321)
run = body.simulate(0.0, 1.0, pair, t)  # the contact point starts at the origin, moving along +x

out = Path(sys.argv[1] if len(sys.argv) > 1 else "docs/images")
strengths = [strength for _, strength in pair]
vortex_figure(body, run, strengths, path=out / "vortex_pair.png")
animate_vortices(body, run, strengths, out / "vortex_pair.gif", frames=32, fps=8)
print(f"net turn of the body {run.phi[-1] - run.phi[0]:.4f} rad; energy drift {run.drift('energy'):.1e}")
