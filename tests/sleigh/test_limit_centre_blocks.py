"""The NumPy pass of the limit centres in blocks (``sleigh/centres.py``): a solution's centres do not depend on
the block it shares with others (to a few units in the last place), a block stops once all but ``SPARE`` of
its solutions converged and those late ones run again to convergence, and the solutions the series cannot take
fall back to the quadrature exactly as before."""

import numpy as np
import pytest

from hydrosleigh import PlanarInertia, PlanarSleigh
from hydrosleigh.kernels import _jit
from hydrosleigh.kernels import limit_centres as klc
from hydrosleigh.sleigh import centres, trajectory
from hydrosleigh.sleigh.records import SolutionArrays

from hydro_testing import random_spd

# measured: at most 4 units in the last place of the benchmark's 1e6 records between block layouts
TOLERANCE = 2e-15


def _solutions(n, seed):
    """Transition solutions of random tensors: most converge within 47-59 terms, some take many more, some not
    at all (|alpha| or |c1| of 5 to 70), in a random order."""
    rng = np.random.default_rng(seed)
    records = []
    while len(records) < n:
        sleigh = PlanarSleigh(PlanarInertia.from_matrix(random_spd(rng, 3, 4.0)))
        sol = sleigh.solution(rng.normal(), 2.0 * rng.normal(), rng.uniform(-3.0, 3.0))
        if sol.regime.value == "transition":
            records.append(sol.arrays(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)))
    return SolutionArrays(*(np.concatenate([r.arrays()[k] for r in records]) for k in range(13)))


def _converged(sol):
    """Whether each solution alone (plain floats: the series to its own convergence) takes the series."""
    converged = []
    for i in range(len(sol)):
        *point, ok = klc.limit_centre_points(*(float(a[i]) for a in sol.arrays()))
        converged.append(ok and np.isfinite(point).all() and abs(sol.alpha[i]) + abs(sol.c1[i]) <= klc.SERIES_LIMIT)
    return np.array(converged)


@pytest.fixture(scope="module")
def case():
    """The solutions, the centres from one block run until every solution converged, and the solutions that
    take the series."""
    sol = _solutions(400, 3)
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(centres, "SPARE", 0)
        whole = centres.limit_centres(sol)
    return sol, whole, _converged(sol)


@pytest.mark.parametrize("block, spare", [(4096, 128), (64, 0), (64, 4), (7, 1), (2, 1)])
def test_centres_do_not_depend_on_the_blocks(case, monkeypatch, block, spare):
    """Blocks of other sizes, stopping early or not: the same centres to TOLERANCE of max(1, radius) (the sums
    differ by the terms below TERM_TOLERANCE a block adds after a solution converged), the quadrature's exactly."""
    sol, whole, converged = case
    assert 150 < converged.sum() < len(sol)  # both kinds, shuffled among each other
    monkeypatch.setattr(centres, "BLOCK", block)
    monkeypatch.setattr(centres, "SPARE", spare)
    got = centres.limit_centres(sol)
    scale = np.maximum(1.0, np.abs(sol.L1 / sol.Z))[:, None]
    np.testing.assert_allclose(got[converged] / scale[converged], whole[converged] / scale[converged], rtol=0,
                               atol=TOLERANCE)
    rest = np.flatnonzero(~converged)  # the quadrature, exactly, for the same solutions as with one block
    np.testing.assert_array_equal(got[rest], trajectory.limit_centres(sol.take(rest)))
    np.testing.assert_array_equal(whole[rest], got[rest])


def test_late_solutions_run_again_to_convergence(case, monkeypatch):
    """With blocks of 64 and 4 spare, some blocks stop while a few solutions still need terms: those (and the
    ones the series cannot take) run again with spare = 0, and every late one converges there."""
    sol, _, converged = case
    monkeypatch.setattr(centres, "BLOCK", 64)
    monkeypatch.setattr(centres, "SPARE", 4)
    calls = []
    kernel = klc.limit_centre_points

    def recorded(*args):
        result = kernel(*args)
        calls.append((args[-1], np.asarray(result[-1]).copy()))
        return result

    monkeypatch.setattr(klc, "limit_centre_points", recorded)
    eligible = np.abs(sol.alpha) + np.abs(sol.c1) <= klc.SERIES_LIMIT
    done = centres._series(sol.take(np.flatnonzero(eligible)), "numpy", np.empty((4, int(eligible.sum()))))
    first = np.concatenate([ok for spare, ok in calls if spare == 4])
    again = np.concatenate([ok for spare, ok in calls if spare == 0])
    late = np.flatnonzero(~first & converged[eligible])
    assert late.size > 0 and again.size == (~first).sum()  # some blocks stopped early; only their rest ran again
    assert done[late].all()
    np.testing.assert_array_equal(done, converged[eligible])


def test_every_but_on_scalars_and_arrays():
    values = np.array([True, False, True, False, True])
    assert [_jit.every_but(values, spare) for spare in range(4)] == [False, False, True, True]
    assert _jit.every_but(values[[0, 2]], 0) and _jit.every(values[[0, 2]])
    assert _jit.every_but(True, 0) and not _jit.every_but(False, 0) and _jit.every_but(np.False_, 1)


def test_every_but_compiled():
    pytest.importorskip("numba", reason="numba (the [fast] extra) is not installed")

    @_jit.jit
    def count(values, spare):
        return _jit.every_but(values, spare), _jit.every_but(values[0], spare)

    values = np.array([False, True, True])
    fast = _jit.compiled(count)
    for spare in range(3):
        assert fast(values, spare) == count(values, spare)


def test_evaluate_blocks_gives_the_whole_arrays_values():
    """explicit_constants (float and integer results, a scalar argument) in blocks of 7 over 50 cases, and a
    single block, bit for bit as on the whole arrays."""
    from hydrosleigh.kernels import sleigh as ks
    from hydrosleigh.sleigh.engine import evaluate, evaluate_blocks

    rng = np.random.default_rng(4)
    J, L1, L2, M, Z = (rng.uniform(0.5, 2.0, 50) for _ in range(5))
    D, E = ks.reduced_determinant(J, L2, M), ks.line_energy(J, L1, L2, M, Z)
    args = (J, L1, L2, M, Z, D, E, rng.normal(size=50), rng.normal(size=50), 1.0)
    want = evaluate(ks.explicit_constants, "numpy", *args)
    for block in (7, 50, 64):
        got = evaluate_blocks(ks.explicit_constants, block, *args)
        for a, b in zip(got, want, strict=True):
            assert a.dtype == np.asarray(b).dtype
            np.testing.assert_array_equal(a, b)
