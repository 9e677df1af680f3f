"""The structure text format and the termes-map/1 JSON, through Python and back."""

import numpy as np

import termes
from conftest import SMALL


def test_text_round_trip(small):
    assert small.rows == 4 and small.cols == 4
    assert small.start == (0, 0)
    assert small.exits == [(3, 3)]
    assert small.location_count == 16
    assert small.brick_count == int(small.heights.sum()) == 21
    again = termes.Structure.from_text(small.to_text())
    assert again == small
    assert again.to_text() == small.to_text()


def test_heights_array_and_from_heights(small):
    heights = small.heights
    assert heights.shape == (4, 4)
    assert heights[1, 2] == 3 and heights[0, 0] == 1
    built = termes.Structure.from_heights(heights, start=(0, 0), exits=[(3, 3)])
    assert built == small
    # Holes (0) are not locations; lists and other integer dtypes are accepted.
    holed = termes.Structure.from_heights(np.array([[1, 0], [1, 1]], dtype=np.uint8),
                                          start=(0, 0), exits=[(1, 1)])
    assert holed.location_count == 3
    assert holed.heights.tolist() == [[1, 0], [1, 1]]
    assert termes.Structure.from_heights([[1, 1]], start=(0, 0), exits=[(0, 1)]).cols == 2


def test_heights_is_a_copy(small):
    heights = small.heights
    heights[0, 0] = 7
    assert small.heights[0, 0] == 1


def test_structure_file_round_trip(small, tmp_path):
    path = tmp_path / "small.txt"
    small.write(str(path))
    assert termes.Structure.read(str(path)) == small
    path.write_text(SMALL)
    assert termes.Structure.read(str(path)) == small


def test_map_json_round_trip(small, small_map, tmp_path):
    path = tmp_path / "small.json"
    small_map.write(str(path))
    back = termes.read_map(str(path))
    assert back == small_map
    assert back.structure == small
    assert np.array_equal(back.edges, small_map.edges)
    assert termes.Map.from_json(small_map.to_json()) == small_map
    assert not back.has_probabilities


def test_map_json_keeps_probabilities(small, small_map, tmp_path):
    optimised = termes.optimize(small, small_map)
    path = tmp_path / "optimised.json"
    optimised.write(str(path))
    back = termes.read_map(str(path))
    assert back.has_probabilities
    for r1, c1, r2, c2 in back.edges:
        assert abs(back.probability((r1, c1), (r2, c2))
                   - optimised.probability((r1, c1), (r2, c2))) < 1e-12


def test_edges_are_neighbours_in_one_direction(small, small_map):
    edges = small_map.edges
    assert edges.shape[1] == 4
    # A 4 x 4 grid of locations has 2 * 4 * 3 neighbouring pairs, each directed once.
    assert edges.shape[0] == 24
    pairs = set()
    for r1, c1, r2, c2 in edges.tolist():
        assert abs(r1 - r2) + abs(c1 - c2) == 1
        pair = frozenset([(r1, c1), (r2, c2)])
        assert pair not in pairs
        pairs.add(pair)


def test_pictures(small, small_map):
    assert "<svg" in small._repr_svg_()
    svg = small_map._repr_svg_()
    assert "<svg" in svg and svg.rstrip().endswith("</svg>")
    assert "S" in small.to_ascii() and "E" in small.to_ascii()
    assert "<svg" in termes.compile(small)._repr_svg_()
    stuck = termes.compile(termes.generate("rafts", 6).structure, "bfd")
    assert stuck.status == "undecided" and stuck.highlighted
    assert "could not place" in stuck._repr_svg_()
    # The map's arrows appear in its ASCII picture, not in the structure's.
    assert any(arrow in small_map.to_ascii() for arrow in "<>^v")
