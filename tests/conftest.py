import numpy as np
import pytest


def random_spd(rng: np.random.Generator, n: int, condition: float = 20.0) -> np.ndarray:
    """A random symmetric positive-definite matrix with eigenvalues in [1, condition]."""
    q, _ = np.linalg.qr(rng.normal(size=(n, n)))
    return q @ np.diag(rng.uniform(1.0, condition, size=n)) @ q.T


@pytest.fixture
def rng():
    return np.random.default_rng(20261212)
