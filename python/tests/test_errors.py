"""Bad input becomes termes.InputError (with where) or ValueError, never a crash."""

import json

import numpy as np
import pytest

import termes


def test_input_error_has_file_line_column():
    with pytest.raises(termes.InputError) as caught:
        termes.Structure.from_text("1S 1\n1 x 1E\n", "bad.txt")
    error = caught.value
    assert isinstance(error, ValueError)
    assert error.file == "bad.txt"
    assert error.line == 2
    assert error.column == 3
    assert str(error).startswith("bad.txt:2:3:")


def test_missing_files(tmp_path):
    with pytest.raises(termes.InputError) as caught:
        termes.Structure.read(str(tmp_path / "absent.txt"))
    assert caught.value.line == 0
    with pytest.raises(termes.InputError):
        termes.read_map(str(tmp_path / "absent.json"))


def test_bad_map_json(small_map):
    with pytest.raises(termes.InputError) as caught:
        termes.Map.from_json("{ not json", "m.json")
    assert caught.value.file == "m.json" and caught.value.line == 1
    document = json.loads(small_map.to_json())
    document["format"] = "termes-map/99"
    with pytest.raises(termes.InputError):
        termes.Map.from_json(json.dumps(document))


def test_bad_heights():
    with pytest.raises(ValueError, match="2-D"):
        termes.Structure.from_heights(np.ones((2, 2, 2), dtype=int), start=(0, 0))
    with pytest.raises(ValueError, match="integers"):
        termes.Structure.from_heights(np.ones((2, 2)) * 1.5, start=(0, 0))
    with pytest.raises(ValueError):
        termes.Structure.from_heights(np.array([[1, -1]]), start=(0, 0))
    with pytest.raises(ValueError, match="not on the"):
        termes.Structure.from_heights(np.ones((2, 2), dtype=int), start=(5, 0))
    with pytest.raises(ValueError, match="not a location"):
        termes.Structure.from_heights(np.array([[1, 0]]), start=(0, 0), exits=[(0, 1)])
    with pytest.raises(ValueError, match="also an exit"):
        termes.Structure.from_heights(np.ones((1, 2), dtype=int), start=(0, 0), exits=[(0, 0)])


def test_malformed_structure_is_refused():
    no_exit = termes.Structure.from_heights(np.ones((2, 2), dtype=int), start=(0, 0))
    assert no_exit.problem
    with pytest.raises(ValueError):
        termes.compile(no_exit)


def test_mismatched_or_invalid_maps(small, small_map):
    other = termes.generate("flat", 5).structure
    with pytest.raises(ValueError, match="grid"):
        termes.validate(other, small_map)
    with pytest.raises(ValueError, match="grid"):
        termes.simulate(other, small_map)
    # The map of another structure of the same size need not be valid for this one: with the
    # middle raised to 5 the tower is cut off from its neighbours (properties 3 and 4).
    steeper = termes.Structure.from_text(small.to_text().replace("3", "5"))
    report = termes.validate(steeper, small_map)
    valid, lines = report
    assert not valid and not report
    assert report.counts[3] >= 1 and report.counts[4] >= 1
    assert lines and lines[0].startswith("property")
    with pytest.raises(ValueError, match="not a valid map"):
        termes.optimize(steeper, small_map)


def test_bad_arguments(small, small_map):
    with pytest.raises(ValueError, match="unknown family"):
        termes.generate("pyramids", 5)
    with pytest.raises(ValueError):
        termes.generate("rafts", 2)
    with pytest.raises(ValueError):
        termes.optimize(small, small_map, method="newton")
    with pytest.raises(ValueError):
        termes.optimize(small, small_map, min_probability=0.9)
    with pytest.raises(ValueError):
        termes.simulate(small, small_map, spacing="loose")
    with pytest.raises(ValueError):
        termes.simulate(small, small_map, robots=0)
    with pytest.raises(TypeError):
        termes.compile("1S 1E")
