"""The Python module's tests (tests/python/CMakeLists.txt runs each file as a ctest, with PYTHONPATH
naming <build>/python). Run by hand from the repository root:

    PYTHONPATH=build/python python3 -m pytest -p no:cacheprovider tests/python
"""
from pathlib import Path

import numpy as np
import pytest

try:
    import criminowl  # noqa: F401  (imported here so that a missing module fails once, clearly)
except ImportError as error:
    raise ImportError(f"criminowl is not importable ({error}): set PYTHONPATH to <build>/python") from error

REPO = Path(__file__).resolve().parents[2]
DATA = Path(__file__).resolve().parent / "data"


@pytest.fixture
def data():
    """tests/python/data: the GLSL files the tests evaluate."""
    return DATA


@pytest.fixture
def repo():
    return REPO


@pytest.fixture
def rng():
    return np.random.default_rng(20240514)


def ulp_distance(value, reference):
    """|value - reference| in units of float32's spacing at the reference (the engine's measure)."""
    reference = np.asarray(reference, dtype=np.float64)
    spacing = np.spacing(np.abs(reference).astype(np.float32)).astype(np.float64)
    return np.abs(np.asarray(value, dtype=np.float64) - reference) / spacing
