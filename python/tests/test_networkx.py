"""Maps as networkx graphs: the properties of a valid map, checked by networkx."""

import networkx as nx
import pytest

import termes


def traversable_subgraph(graph):
    return graph.edge_subgraph((u, v) for u, v, t in graph.edges(data="traversable") if t)


@pytest.mark.parametrize("family,size,seed", [("flat", 6, 1), ("random-buildable", 7, 2),
                                              ("random-buildable", 8, 5), ("terrain", 8, 3)])
def test_map_is_a_dag_reached_from_the_start(family, size, seed):
    structure = termes.generate(family, size, seed=seed).structure
    result = termes.compile(structure)
    assert result.status == "map"
    graph = result.map.to_networkx()
    assert isinstance(graph, nx.DiGraph)
    assert graph.number_of_nodes() == structure.location_count
    assert graph.number_of_edges() == len(result.map.edges)
    assert nx.is_directed_acyclic_graph(graph)

    start = structure.start
    assert graph.nodes[start]["start"] and not graph.nodes[start]["exit"]
    exits = [n for n, is_exit in graph.nodes(data="exit") if is_exit]
    assert sorted(exits) == sorted(structure.exits)
    heights = structure.heights
    for (r, c), height in graph.nodes(data="height"):
        assert height == heights[r, c] > 0
    for u, v, traversable in graph.edges(data="traversable"):
        assert traversable == (abs(int(heights[u]) - int(heights[v])) <= 1)

    # Property 4: the start reaches every location along traversable edges; Property 3: every
    # location reaches an exit along them.
    walk = traversable_subgraph(graph)
    assert set(nx.descendants(walk, start)) | {start} == set(graph.nodes)
    for node in graph.nodes:
        if node not in exits:
            assert any(nx.has_path(walk, node, e) for e in exits), node
    # The start has only outgoing edges, the exits only incoming ones.
    assert graph.in_degree(start) == 0
    assert all(graph.out_degree(e) == 0 for e in exits)


def test_probabilities_on_edges(small, small_map):
    assert all("probability" not in d for _, _, d in small_map.to_networkx().edges(data=True))
    graph = termes.optimize(small, small_map, min_probability=0.05).to_networkx()
    for node in graph.nodes:
        out = [d for _, _, d in graph.out_edges(node, data=True) if d["traversable"]]
        if out:
            assert sum(d["probability"] for d in out) == pytest.approx(1.0, abs=1e-9)
            assert all(d["probability"] >= 0.05 - 1e-12 for d in out)
