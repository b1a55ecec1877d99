"""The README figure of the blade's realisations (issue 12): ``PYTHONPATH=src python docs/figures/realisations.py``.

(a) paths of P: ideal, friction (chi = 20, 200), vakonomic; (b) the energy near the limit circle with
friction against the law H0 / (1 + t / tau); (c) distance to the ideal sleigh ~ 1/chi and the
slow-manifold error ~ 1/chi^2 on t in [0, 8]; (d) the classical sleigh (Z = 0): energy lost times chi
against the closed form.
"""

from pathlib import Path

import numpy as np

import hydrosleigh as hs
from hydrosleigh.plots._draw import new_figure
from hydrosleigh.plots._files import save_figure

HYDRO = hs.PlanarInertia(J=5.0, L1=1.5, L2=0.9, M=6.1, N=14.2, Z=4.4)
CLASSICAL = hs.PlanarInertia(J=5.0, L1=1.5, L2=0.9, M=6.1, N=7.0, Z=0.0)
DATA = (0.3, -1.0)


def paths(ax):
    t = np.linspace(0.0, 30.0, 1501)
    ax.plot(*hs.PlanarSleigh(HYDRO).trajectory(*DATA, t).position.T, "k-", lw=1.6, label="ideal (constraint)")
    for chi, style in ((20.0, "r--"), (200.0, "m:")):
        traj = hs.FrictionSleigh(HYDRO, friction=chi).trajectory(*DATA, t, method="LSODA")
        ax.plot(traj.x, traj.y, style, lw=1.3, label=f"friction, chi = {chi:g}")
    ax.plot(*hs.VakonomicSleigh(HYDRO).trajectory(*DATA, t).position.T, "b-.", lw=1.2, label="vakonomic")
    ax.set_xlim(-6.0, 1.0)
    ax.set_ylim(-5.0, 2.0)
    ax.set_aspect("equal", adjustable="box")
    ax.set_title("(a) paths of P, t in [0, 30]")
    ax.legend(fontsize=7, loc="lower right")


def energy(ax):
    chi = 10.0
    sleigh = hs.FrictionSleigh(HYDRO, friction=chi)
    t = np.concatenate([[0.0], np.geomspace(0.1, 3000.0, 300)])
    traj = sleigh.trajectory(*DATA, t, method="DOP853", rtol=1e-12, atol=1e-14)
    start = np.searchsorted(t, 50.0)
    law = sleigh.circle_decay(traj.energy[start])
    ax.loglog(t[1:], traj.energy[1:], "r-", lw=1.6, label="friction, chi = 10 (rtol 1e-12)")
    ax.loglog(t[start:], law.energy(t[start:] - t[start]), "k--", lw=1.0, label="H0 / (1 + (t - t0)/tau)")
    ax.loglog(t[start:], law.energy_time_constant / t[start:], "k:", lw=1.0, label="chi E^2 / (4 K^2 t)")
    ax.set_xlabel("t")
    ax.set_ylabel("energy")
    ax.set_title("(b) near the limit circle: H ~ 1/t")
    ax.legend(fontsize=7)


def rates(ax):
    t = np.linspace(0.0, 8.0, 161)
    ideal = hs.PlanarSleigh(HYDRO).trajectory(*DATA, t)
    chis = np.array([1e1, 1e2, 1e3, 1e4, 1e5])
    distance, slow_error = [], []
    for chi in chis:
        sleigh = hs.FrictionSleigh(HYDRO, friction=chi)
        full = sleigh.trajectory(*DATA, t, method="LSODA", rtol=1e-12, atol=1e-14)
        slow = sleigh.trajectory(*DATA, t, method="slow-manifold", rtol=1e-12, atol=1e-14)
        distance.append(np.max(np.abs(full.xi - ideal.xi)))
        slow_error.append(np.max(np.abs(full.xi - slow.xi)))
    ax.loglog(chis, distance, "ro-", label="friction - ideal")
    ax.loglog(chis, slow_error, "bs-", label="friction - slow manifold")
    ax.loglog(chis, distance[2] * 1e3 / chis, "k:", lw=0.8, label="1/chi, 1/chi^2")
    ax.loglog(chis, slow_error[2] * 1e6 / chis**2, "k:", lw=0.8)
    ax.set_xlabel("chi")
    ax.set_ylabel("max |xi - xi_ref| on [0, 8]")
    ax.set_title("(c) the limit chi -> infinity")
    ax.legend(fontsize=7)


def classical(ax):
    data = (0.3, -1.0)
    chis = np.geomspace(10.0, 1e4, 7)
    lost = []
    for chi in chis:
        traj = hs.FrictionSleigh(CLASSICAL, friction=chi).trajectory(*data, [0.0, 100.0], method="LSODA",
                                                                      rtol=1e-12, atol=1e-14)
        lost.append(chi * (traj.energy[0] - traj.energy[-1]))
    predicted = chis[0] * hs.FrictionSleigh(CLASSICAL, friction=chis[0]).straight_line_limit(*data).energy_lost
    ax.semilogx(chis, lost, "ro-", label="chi x energy lost (integration)")
    ax.axhline(predicted, color="k", ls="--", lw=1.0, label="closed form (first order)")
    ax.set_xlabel("chi")
    ax.set_ylabel("chi Delta H")
    ax.set_title("(d) Z = 0: straight-line limit, energy lost")
    ax.legend(fontsize=7)


def main():
    figure, axes = new_figure(2, 2, figsize=(11.0, 9.0))
    for ax, draw in zip(axes.ravel(), (paths, energy, rates, classical), strict=True):
        draw(ax)
    out = Path(__file__).with_suffix(".png")
    save_figure(figure, out, dpi=90)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
