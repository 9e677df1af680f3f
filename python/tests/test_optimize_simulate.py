"""Transition probabilities (Sec. 8) and the construction simulator through Python."""

import numpy as np
import pytest

import termes


@pytest.fixture
def structure_and_map():
    structure = termes.generate("random-buildable", 6, seed=3).structure
    result = termes.compile(structure)
    assert result.status == "map"
    return structure, result.map


@pytest.mark.parametrize("method", ["auto", "slsqp", "gradient"])
def test_optimize(structure_and_map, method):
    structure, plain = structure_and_map
    optimised = termes.optimize(structure, plain, method=method, min_probability=0.02)
    assert optimised.has_probabilities and not plain.has_probabilities
    info = optimised.optimization
    assert info["method"] == ("slsqp" if method == "auto" else method)
    assert info["objective"] <= info["initial_objective"]
    assert info["iterations"] >= 1
    # The edges are those of the plain map: only probabilities were added.
    assert np.array_equal(optimised.edges, plain.edges)
    assert termes.validate(structure, optimised).valid
    for node in optimised.to_networkx().nodes:
        out = [p for _, _, p in optimised.to_networkx().out_edges(node, data="probability")
               if p is not None]
        if out:
            assert sum(out) == pytest.approx(1.0, abs=1e-9)
            assert min(out) >= 0.02 - 1e-12


def test_simulate_five_robots(structure_and_map):
    structure, plain = structure_and_map
    optimised = termes.optimize(structure, plain)
    runs = termes.simulate(structure, optimised, robots=5, runs=4, seed=7)
    assert runs.completed
    assert runs.outcomes == ["completed"] * 4
    assert runs.seeds.tolist() == [7, 8, 9, 10]
    for array in (runs.steps, runs.trips, runs.wasted_trips):
        assert isinstance(array, np.ndarray) and array.shape == (4,)
    # Every brick was carried in by one robot: one that left since (a trip that was not wasted)
    # or one of the five still on the structure at the end.
    assert np.all(runs.bricks_attached == structure.brick_count)
    delivered = runs.trips - runs.wasted_trips
    assert np.all(delivered <= structure.brick_count)
    assert np.all(delivered >= structure.brick_count - 5)
    assert np.all(runs.steps > 0)
    # Deterministic for a seed.
    again = termes.simulate(structure, optimised, robots=5, runs=4, seed=7)
    assert np.array_equal(again.steps, runs.steps)
    # The uniform baseline, and one robot, also finish.
    uniform = termes.simulate(structure, optimised, robots=1, runs=2, uniform=True)
    assert uniform.completed and uniform.robots == 1


def test_simulate_step_limit(structure_and_map):
    structure, plain = structure_and_map
    runs = termes.simulate(structure, plain, runs=1, max_steps=3)
    assert runs.outcomes == ["step-limit"] and not runs.completed
    assert runs.steps[0] <= 3
