"""The paper's figures against stored baselines (tests/plots/paper_baselines.py writes them).

The plotted data are compared closely (they come from the library's formulas, not from matplotlib); the
coarse image only loosely, so that other matplotlib versions and fonts pass while a changed layout or a
missing element does not.
"""

import numpy as np
import pytest
from paper_baselines import BASELINE, current


@pytest.fixture(scope="module")
def drawn():
    return current()


@pytest.fixture(scope="module")
def stored():
    with np.load(BASELINE) as data:
        return {key: data[key] for key in data.files}


def test_same_artists_as_the_baseline(drawn, stored):
    assert sorted(drawn) == sorted(stored)


def test_plotted_data_match_the_baseline(drawn, stored):
    for key, value in stored.items():
        if key.endswith("/image"):
            continue
        scale = max(1.0, float(np.max(np.abs(value), initial=0.0)))
        np.testing.assert_allclose(drawn[key], value, rtol=0, atol=1e-7 * scale, err_msg=key)


def test_images_resemble_the_baseline(drawn, stored):
    for key, value in stored.items():
        if not key.endswith("/image"):
            continue
        image = drawn[key]
        assert abs(image.shape[0] - value.shape[0]) <= 1 and abs(image.shape[1] - value.shape[1]) <= 1, key
        h, w = min(image.shape[0], value.shape[0]), min(image.shape[1], value.shape[1])
        difference = np.abs(image[:h, :w] - value[:h, :w])
        assert difference.mean() < 0.03, (key, difference.mean())
