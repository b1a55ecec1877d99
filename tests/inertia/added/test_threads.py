"""BLAS threads pinned around the dense solve, and restored after it."""

import numpy as np
import pytest

from hydrosleigh.errors import HydrosleighError
from hydrosleigh.inertia.added import _threads
from hydrosleigh.inertia.added._threads import blas_threads, default_blas_threads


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
