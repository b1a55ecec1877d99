"""BLAS threads pinned around the dense solve, and restored after it."""

import numpy as np
import pytest

from hydrosleigh import _threads
from hydrosleigh._threads import blas_threads, default_blas_threads
from hydrosleigh.errors import HydrosleighError


def test_the_limit_holds_inside_the_block_and_is_restored_after(monkeypatch):
    monkeypatch.setattr(_threads, "_threadpoolctl", lambda: None)  # the ctypes path, threadpoolctl or not
    controls = _threads._openblas_controls()
    if not controls:
        pytest.skip("no OpenBLAS library found in this process")
    before = [get() for get, _ in controls]
    with blas_threads(1):
        assert [get() for get, _ in controls] == [1] * len(controls)
        np.linalg.solve(np.eye(4) + 0.1, np.ones(4))
    assert [get() for get, _ in controls] == before


def test_zero_leaves_the_libraries_alone_and_bad_limits_are_named(monkeypatch):
    with blas_threads(0):
        pass
    with pytest.raises(HydrosleighError, match="blas_threads must be a non-negative integer"):
        blas_threads(-1)
    monkeypatch.setenv("HYDROSLEIGH_BLAS_THREADS", "3")
    assert default_blas_threads() == 3
    monkeypatch.setenv("HYDROSLEIGH_BLAS_THREADS", "many")
    with pytest.raises(HydrosleighError, match="HYDROSLEIGH_BLAS_THREADS"):
        default_blas_threads()
    monkeypatch.delenv("HYDROSLEIGH_BLAS_THREADS")
    assert default_blas_threads() == 1


def test_matmul_pins_only_the_products_openblas_would_split(monkeypatch):
    """``_threads.matmul`` equals ``numpy.matmul`` bit for bit; the BLAS limit is set around a product of
    ``m n k >= OPENBLAS_SPLIT`` and not around a smaller one."""
    calls = []

    class Recorder:
        def __init__(self, limit):
            calls.append(limit)

        def __enter__(self):
            return self

        def __exit__(self, *exc):
            return False

    monkeypatch.setattr(_threads, "_ctypes_limits", Recorder)
    rng = np.random.default_rng(3)
    small = rng.normal(size=(2, 1, 8, 21)), rng.normal(size=(21, 30))
    large = rng.normal(size=(2, 1, 40, 21)), rng.normal(size=(21, 2000))
    for a, b in (small, large):
        assert np.array_equal(_threads.matmul(a, b), np.matmul(a, b))
    assert calls == [1]
    out = np.empty((2, 1, 40, 2000))
    assert _threads.matmul(*large, out=out) is out and np.array_equal(out, np.matmul(*large))
    monkeypatch.setenv("HYDROSLEIGH_BLAS_THREADS", "0")
    _threads.matmul(*large)
    assert calls == [1, 1]


def test_overlapping_blocks_restore_the_libraries_counts(monkeypatch):
    """Blocks in several threads that overlap: the counts come back once the last one ends (each thread restoring
    what it saw left the libraries at 1 thread after a threaded sweep)."""
    import threading

    counts = [4]
    monkeypatch.setattr(_threads, "_openblas_controls",
                        lambda: ((lambda: counts[0], lambda value: counts.__setitem__(0, value)),))
    first, second = threading.Event(), threading.Event()

    def worker(entered, other):
        with _threads._ctypes_limits(1):
            entered.set()
            other.wait(5.0)
            assert counts[0] == 1

    threads = [threading.Thread(target=worker, args=(first, second)),
               threading.Thread(target=worker, args=(second, first))]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    assert counts[0] == 4
    with _threads._ctypes_limits(2):
        with _threads._ctypes_limits(1):
            assert counts[0] == 2  # the outer block's limit holds
    assert counts[0] == 4
