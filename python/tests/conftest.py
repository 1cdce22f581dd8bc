"""Shared inputs of the Python tests: the samples folder, the command line, small synthetic masks."""

import os

import numpy as np
import pytest

SAMPLES = os.environ.get("CURVESMOOTH_SAMPLES_DIR",
                         os.path.join(os.path.dirname(__file__), "..", "..", "samples"))


@pytest.fixture(scope="session")
def samples():
    return SAMPLES


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("CURVESMOOTH_CLI", "")
    if not path or not os.path.exists(path):
        pytest.skip("the command line is not built (CURVESMOOTH_CLI)")
    return path


def blob_mask(size=72, seed=0):
    """A disk with a square hole, an island in the hole, a speck and noise on the edges: every kind of ring."""
    rng = np.random.default_rng(seed)
    y, x = np.mgrid[0:size, 0:size] + 0.5
    c = size / 2
    r = np.hypot(x - c, y - c)
    mask = r < 0.4 * size + rng.normal(0, 0.8, r.shape)
    mask &= ~((abs(x - c) < 0.18 * size) & (abs(y - c) < 0.18 * size))
    mask |= r < 0.07 * size
    mask[2:4, 2:4] = True
    return mask
