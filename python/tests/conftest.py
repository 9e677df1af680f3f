"""Shared fixtures of the Python tests (run by ctest as python_tests, see python/CMakeLists.txt)."""

import pytest

import termes

# A small buildable structure with a raised middle: some edges are too steep to walk.
SMALL = """\
1S 1 1 1
1  2 3 1
1  2 2 1
1  1 1 1E
"""


@pytest.fixture
def small():
    return termes.Structure.from_text(SMALL)


@pytest.fixture
def small_map(small):
    result = termes.compile(small)
    assert result.status == "map"
    return result.map
