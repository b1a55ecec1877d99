"""The NumPy engine's blocks of rows: a batch evaluated in many small blocks (and written into the caller's
arrays at scattered rows) equals the same batch in one block, since the quadrature's layout is chosen once
for the whole set. Only the rounding of the BLAS products may differ (a row at the end of a product goes
through another kernel): a few ulp of each trajectory's largest value."""

from __future__ import annotations

import numpy as np
import pytest

import hydrosleigh as hs
from hydrosleigh import batch
from hydrosleigh.sleigh import trajectory, validation

EPS = np.finfo(np.float64).eps
BASE = dict(J=5.0, L1=1.5, L2=0.9, M=6.1, N=14.2, Z=4.4)
TENSORS = [BASE, {**BASE, "Z": 0.0}, {**BASE, "L1": 0.0}, dict(J=1.0, L1=0.05, L2=0.2, M=6.1, N=14.2, Z=0.01),
           dict(J=3.0, L1=0.5, L2=-0.7, M=2.1, N=4.2, Z=-1.3), {**BASE, "Z": 1e-9}]  # the last near-classical
GRIDS = {"uniform": np.linspace(-6.0, 6.0, 61), "general": np.concatenate([-np.geomspace(8.0, 0.01, 20), [0.0],
                                                                           np.geomspace(0.02, 12.0, 25)])}


def _batch():
    rng = np.random.default_rng(11)
    pick = rng.integers(0, len(TENSORS), 90)
    inertias = np.array([hs.PlanarInertia(**TENSORS[i]).matrix for i in pick]) * rng.uniform(0.5, 2.0, (90, 1, 1))
    return inertias, rng.normal(size=90), rng.normal(size=90) * 2.0


@pytest.mark.parametrize("grid", list(GRIDS), ids=list(GRIDS))
def test_small_blocks_equal_one_block(monkeypatch, grid):
    inertias, omega0, v10 = _batch()
    t = GRIDS[grid]
    whole = batch.trajectories(inertias, omega0, v10, t, phi0=0.3, x0=1.0, y0=-2.0, engine="numpy")
    monkeypatch.setattr(trajectory, "BLOCK_SAMPLES", 200)  # 3 or 4 rows per block, the last one shorter
    monkeypatch.setattr(trajectory, "BLOCK_NODES", 1 << 10)
    blocks = batch.trajectories(inertias, omega0, v10, t, phi0=0.3, x0=1.0, y0=-2.0, engine="numpy")
    for name in ("omega", "v1", "phi", "x", "y"):
        a, b = getattr(whole, name), getattr(blocks, name)
        scale = np.max(np.abs(a), axis=1, keepdims=True)
        worst = float(np.max(np.abs(a - b) / np.maximum(scale, 1e-300)))
        assert worst <= 8.0 * EPS, f"{name}: {worst / EPS:.1f} ulp of the row's largest value"


def test_states_written_at_rows_equal_the_returned_ones():
    """transition_states(..., out, rows) writes each solution's state at its row of out, leaving the others."""
    inertias, omega0, v10 = _batch()
    t = GRIDS["uniform"]
    data = batch.asymptotics(inertias, omega0, v10, engine="numpy")
    moving = np.flatnonzero(data["regime"] == 0)
    solution = batch._cases(validation.tensors(inertias), omega0, v10, 0.0, 0.0, 0.0).record(moving)
    returned = trajectory.transition_states(solution, t, "numpy")
    out = [np.full((len(inertias) + 5, t.size), np.nan) for _ in range(5)]
    rows = np.random.default_rng(3).permutation(len(inertias) + 5)[:len(moving)]
    trajectory.transition_states(solution, t, "numpy", out, rows)
    others = np.setdiff1d(np.arange(len(inertias) + 5), rows)
    for got, want in zip(out, returned, strict=True):
        np.testing.assert_array_equal(got[rows], want)
        assert np.isnan(got[others]).all()
