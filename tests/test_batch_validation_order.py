"""The batch path without initial data as restructured for speed (issue 9's benchmark criterion): the error of a
batch with several bad tensors names the same row whatever the NumPy pass's block size; the outputs do not
depend on how the rows are split into blocks, are separate rows of their shared blocks, and the shortcut for
exactly symmetric rows gives the symmetrised means bit for bit; the single-case API stays as quiet as the batch."""

import numpy as np
import pytest

from hydrosleigh import batch
from hydrosleigh.errors import InertiaError
from hydrosleigh.sleigh import PlanarInertia, PlanarSleigh
from hydrosleigh.sleigh import validation as v

BASE = PlanarInertia(J=2.0, L1=0.4, L2=-0.3, M=3.0, N=4.0, Z=0.5).matrix
ENGINES = ["numpy", pytest.param("numba", marks=pytest.mark.skipif(
    not __import__("hydrosleigh.kernels._jit", fromlist=["numba_available"]).numba_available(),
    reason="numba (the [fast] extra) is not installed"))]


def _designs(n, seed=0):
    rng = np.random.default_rng(seed)
    noise = rng.uniform(0.9, 1.1, (n, 3, 3))
    return BASE * 0.5 * (noise + noise.transpose(0, 2, 1))


def _spoil(tensors, row, kind):
    if kind == "nan":
        tensors[row, 1, 2] = np.nan
    elif kind == "large":
        tensors[row, 2, 2] = 2e50
    elif kind == "asymmetric":
        tensors[row, 0, 1] += 1e-6
    elif kind == "indefinite":
        tensors[row] = np.diag([1.0, -1.0, 2.0])


# (row, fault) pairs and the message expected: the first block of ORDER_BLOCK rows with a fault names it, by
# kind in the order finite, magnitude, symmetry, definiteness (the order of the 4096-row blocks of round 2)
CASES = [
    (((100, "asymmetric"), (5000, "nan")), r"inertias\[100\] is not symmetric"),
    (((100, "indefinite"), (5000, "asymmetric")), r"inertias\[100\] is not positive definite"),
    (((4000, "indefinite"), (9000, "large")), r"inertias\[4000\] is not positive definite"),
    (((4100, "asymmetric"), (5000, "nan")), r"inertias\[5000\] must be finite"),
    (((12287, "large"), (12288, "indefinite")), r"inertias\[12287\] must be at most"),
    (((16383, "indefinite"), (16384, "nan")), r"inertias\[16383\] is not positive definite"),
    (((300, "indefinite"), (301, "nan")), r"inertias\[301\] must be finite"),
]


@pytest.mark.parametrize("engine", ENGINES)
@pytest.mark.parametrize("faults, message", CASES)
def test_first_faulty_block_names_the_error(engine, faults, message):
    tensors = _designs(20_000)
    for row, kind in faults:
        _spoil(tensors, row, kind)
    with pytest.raises(InertiaError, match=message):
        batch.asymptotics(tensors, engine=engine)


def test_error_does_not_depend_on_the_block_size(monkeypatch):
    tensors = _designs(20_000, seed=1)
    _spoil(tensors, 4100, "asymmetric")
    _spoil(tensors, 5000, "nan")
    for size in (v.ORDER_BLOCK, 2 * v.ORDER_BLOCK, v.BLOCK):
        monkeypatch.setattr(v, "BLOCK", size)
        with pytest.raises(InertiaError, match=r"inertias\[5000\] must be finite"):
            batch.asymptotics(tensors, engine="numpy")


def test_fields_do_not_depend_on_the_block_size(monkeypatch):
    tensors = _designs(10_000, seed=2)
    tensors[::7, 1, 2] = tensors[::7, 2, 1] = 0.0  # Z = 0: the classical-like rows
    tensors[5::11] *= 1e-30  # rows that are normalised by a power of two
    want = batch.asymptotics(tensors, engine="numpy")
    monkeypatch.setattr(v, "BLOCK", 1000)
    got = batch.asymptotics(tensors, engine="numpy")
    for name in batch.ASYMPTOTIC_FIELDS:
        assert got[name].dtype == want[name].dtype, name
        np.testing.assert_array_equal(got[name], want[name], err_msg=name)


@pytest.mark.parametrize("engine", ENGINES)
def test_fields_are_separate_rows(engine):
    """The fields share two blocks (one allocation) but no two of them overlap, and writing into one leaves
    the others as they were."""
    out = batch.asymptotics(_designs(50, seed=3), engine=engine)
    before = {name: value.copy() for name, value in out.items()}
    out["alpha"][:] = 7.0
    out["past_rotation"][:] = 0
    for name, value in out.items():
        if name not in ("alpha", "past_rotation"):
            np.testing.assert_array_equal(value, before[name], err_msg=name)
        assert value.shape == (50,) and value.flags.c_contiguous, name
    assert out["has_invariant_measure"].dtype == np.bool_ and out["limit_rotation"].dtype == np.int8
    assert out["past_rotation"].dtype == np.int8


def test_symmetric_rows_give_the_symmetrised_means_exactly():
    """For exactly symmetric rows, :meth:`NormalisedTensors.fill` copies ``L1, -L2, Z`` instead of taking the
    means ``(a + b) / 2``: the same bits, signed zeros and subnormals included, at every scale."""
    rows = _designs(64, seed=4).reshape(-1, 9)
    rows[:8, [1, 3]] = 0.0
    rows[8:16, [1, 3]] = -0.0
    rows[16:24, [2, 6]] = -0.0
    rows[24:32, [5, 7]] = 5e-324
    rows[32:40] *= 1e-40  # normalised by a power of two
    rows[40:48, [1, 3]] = -1e-310
    for symmetric in (True, False):
        t = v.NormalisedTensors(64)
        t.fill(rows, slice(0, 64), symmetric=symmetric)
        got = np.array([getattr(t, name) for name in t.NAMES])
        if symmetric:
            fast = got
        else:
            np.testing.assert_array_equal(fast, got)
            assert np.array_equal(np.signbit(fast), np.signbit(got))


def test_single_case_asymptotics_warn_of_nothing_the_batch_does_not():
    """A classical-like tensor (``Z = 0``) with ``|L1| ~ 1e-154``: ``c1^2`` in the discarded branch of
    Theorem 4.2 overflows; the single-case API evaluates the kernel with the NumPy engine's error state, so
    no RuntimeWarning escapes, and it gives the batch's values."""
    import warnings

    from hydrosleigh import PlanarSleigh

    tensor = np.array([[2.0, 0.0, 1e-154], [0.0, 3.0, 0.0], [1e-154, 0.0, 4.0]])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        single = PlanarSleigh(PlanarInertia.from_matrix(tensor)).asymptotics()
        many = batch.asymptotics(tensor[None], engine="numpy")
    assert single.center_distance is None and np.isnan(many["center_distance"][0])
    assert single.turning_angle == many["turning_angle"][0] and single.loops == many["loops"][0]


@pytest.mark.parametrize("engine", ["numpy", "numba"])
def test_a_subnormal_line_energy_is_refused_by_every_path(engine):
    """``Z = 0, L1 = -1e-160`` at unit scale: ``E = M L1^2 = 3e-320`` is subnormal and has lost digits (``c1`` came
    out 1.1e-5 wrong, a trajectory's positions 3e-6). Single-case asymptotics refused it with a message about the
    scale, while trajectories, single and batch, and batch asymptotics at unit scale returned the wrong values;
    every path now refuses it with one message, naming the index in a batch."""
    if engine == "numba":
        pytest.importorskip("numba", reason="numba (the [fast] extra) is not installed")
    bad = np.array([[2.0, 0.0, -1e-160], [0.0, 3.0, 0.0], [-1e-160, 0.0, 4.0]])
    good = np.array([[2.0, -0.3, 0.4], [-0.3, 3.0, 0.5], [0.4, 0.5, 4.0]])
    sleigh = PlanarSleigh(PlanarInertia.from_matrix(bad))
    for single in (sleigh.asymptotics, lambda: sleigh.trajectory(0.3, -1.0, [0.0, 1.0]),
                   lambda: sleigh.solution(0.3, 1.0)):
        with pytest.raises(InertiaError, match="inertia: L1 and Z are too small beside the diagonal"):
            single()
    both = np.array([good, bad])
    for call in (lambda: batch.asymptotics(both, engine=engine),
                 lambda: batch.asymptotics(both, 0.3, -1.0, engine=engine),
                 lambda: batch.trajectories(both, 0.3, -1.0, np.linspace(-1.0, 1.0, 5), engine=engine)):
        with pytest.raises(InertiaError, match=r"inertias\[1\]: L1 and Z are too small beside the diagonal"):
            call()
    classical = np.array([[2.0, -0.3, 0.4], [-0.3, 3.0, 0.0], [0.4, 0.0, 4.0]])  # Z = 0, E = M L1^2 normal
    assert np.isfinite(batch.asymptotics(np.array([good, classical]), engine=engine)["c1"]).all()


def test_a_numba_row_does_not_depend_on_the_other_rows():
    """With ``engine="numba"`` a row that passes the compiled checks keeps the compiled fields, whatever the other
    rows are: a row that needs the NumPy checks (here one at another scale) used to send the whole batch through
    the NumPy fields, so an ordinary row's result changed in its last bits with its neighbours."""
    pytest.importorskip("numba", reason="numba (the [fast] extra) is not installed")
    rng = np.random.default_rng(11)
    a = rng.normal(size=(2000, 3, 3))  # the engines differ in the last bit of about 1% of center_distance
    ordinary = np.einsum("nij,nkj->nik", a, a) + 3.0 * np.eye(3)
    alone = batch.asymptotics(ordinary, engine="numba")
    mixed = batch.asymptotics(np.concatenate([ordinary, 1e30 * ordinary[:1]]), engine="numba")
    for name, values in alone.items():
        assert np.array_equal(mixed[name][:2000], values, equal_nan=True), name
