"""termes.repair: the fewest changed locations, each result checked by compile() and validate()."""

import pytest

import termes

# A centre tower two bricks above level ground (the paper's Fig. 1.E): no way in or out.
TOWER = "1S 1 1\n1 3 1\n1 1 1E\n"


def check_repaired(original, result):
    assert result.status == "repaired"
    assert termes.validate(result.structure, result.map).valid
    assert termes.compile(result.structure).status == "map"
    assert result.lower_bound == len(result.changes)
    for (r, c), old, new in result.changes:
        assert original.heights[r, c] == old
        assert result.structure.heights[r, c] == new


def test_one_change():
    s = termes.Structure.from_text(TOWER)
    assert termes.compile(s).status == "unbuildable"
    result = termes.repair(s)
    check_repaired(s, result)
    assert len(result.changes) == 1
    assert result.changes[0][0] == (1, 1)


def test_keep_and_direction():
    s = termes.Structure.from_text(TOWER)
    kept = termes.repair(s, keep=[(1, 1)])
    check_repaired(s, kept)
    assert len(kept.changes) == 2
    assert all(new == 2 for _, _, new in kept.changes)
    raised = termes.repair(s, changes="raise")
    check_repaired(s, raised)
    assert all(new > old for _, old, new in raised.changes)


def test_allow_remove():
    s = termes.Structure.from_text(TOWER)
    raised = termes.repair(s, changes="raise")
    assert len(raised.changes) == 2
    removed = termes.repair(s, changes="raise", allow_remove=True)
    check_repaired(s, removed)
    assert removed.changes == [((1, 1), 3, 0)]
    assert removed.structure.heights[1, 1] == 0


def test_none_within_limit():
    s = termes.Structure.from_text(TOWER)
    result = termes.repair(s, max_changes=1, keep=[(1, 1)])
    assert result.status == "none-within-limit"
    assert result.structure is None and result.map is None
    assert result.lower_bound == 2


def test_buildable_unchanged(small):
    result = termes.repair(small)
    check_repaired(small, result)
    assert result.changes == []
    assert result.structure == small


def test_bad_input():
    s = termes.Structure.from_text(TOWER)
    with pytest.raises(ValueError, match="kept cell"):
        termes.repair(s, keep=[(5, 5)])
    with pytest.raises(ValueError, match="changes"):
        termes.repair(s, changes="sideways")
    with pytest.raises(ValueError, match="not a location"):
        termes.repair(termes.Structure.from_text("1S . 1E\n"), keep=[(0, 1)])
