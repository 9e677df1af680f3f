"""TERMES structures, compilers, maps, transition probabilities and the construction simulator.

A thin Python layer over the C++ libraries of the project (docs/python.md): the extension
``termes._termes`` does the work; this file adds what is more natural in Python (keyword
parameters of the compilers, networkx graphs, writing files).
"""

from ._loading import load_extension as _load_extension

_termes = _load_extension()  # numpy and the C++ extension, or an ImportError saying what to do
from ._termes import (  # noqa: F401  (re-exported API)
    Generated,
    InputError,
    Map,
    Result,
    Simulation,
    Structure,
    Validation,
    compilers,
    default_compiler,
    generate,
    max_height,
    optimize,
    read_map,
    Repair,
    repair,
    simulate,
    validate,
)

__version__ = getattr(_termes, "__version__", "0")

__all__ = [
    "Generated", "InputError", "Map", "Result", "Simulation", "Structure", "Validation",
    "compile", "compilers", "default_compiler", "generate", "max_height", "optimize",
    "read_map", "Repair", "repair", "simulate", "validate",
]


def _parameter_text(name, value):
    # Compiler parameters are strings in C++ (`termes compile --set NAME=VALUE`); Python callers
    # may pass True/False for on/off switches and numbers.
    if isinstance(value, bool):
        return "on" if value else "off"
    if isinstance(value, (str, int, float)):
        return str(value)
    raise TypeError(f"compiler parameter {name}: expected str, bool or a number, "
                    f"not {type(value).__name__}")


def compile(structure, compiler=default_compiler, time_limit=None, node_limit=None, *,
            seed=1, variable_ordering="", value_ordering="", explanation_seconds=None,
            memory_limit_mb=0, **parameters):
    """Runs a registered compiler (see compilers()) on a structure and returns a Result.

    time_limit is in seconds and node_limit in search nodes (None: no limit).
    explanation_seconds bounds the shrinking of an "unbuildable" proof to a set of conflicting
    locations (sat, exact); None: 1 s or twice the decision's time, whichever is longer. The
    result's stats give "seconds" in all and "explanation_seconds" of them. Further keyword
    arguments are the compiler's own parameters, e.g. ``phases="none"`` for sat; names with
    underscores may be given for names with hyphens. The GIL is released while the compiler
    runs, and Ctrl-C stops it (KeyboardInterrupt).
    """
    if not isinstance(structure, Structure):
        raise TypeError(f"compile() needs a termes.Structure, not {type(structure).__name__}")
    if explanation_seconds is not None and not explanation_seconds >= 0:
        raise ValueError("explanation_seconds must be a non-negative number of seconds, or None "
                         "(auto)")
    known = {}
    for entry in compilers():
        if entry["name"] == compiler:
            known = entry["parameters"]
    texts = {}
    for name, value in parameters.items():
        # A parameter spelt with underscores (a Python identifier) means the hyphenated one.
        key = name if name in known or name.replace("_", "-") not in known else name.replace("_", "-")
        texts[key] = _parameter_text(name, value)
    return _termes._compile(
        structure, compiler,
        0.0 if time_limit is None else float(time_limit),
        0 if node_limit is None else int(node_limit),
        int(seed), texts, variable_ordering, value_ordering,
        -1.0 if explanation_seconds is None else float(explanation_seconds),
        int(memory_limit_mb))


def _map_to_networkx(self):
    """A networkx.DiGraph of the map: nodes (r, c) with attributes height, start and exit;
    edges with attribute traversable (heights differ by at most one) and, if the map has
    transition probabilities, probability (on the edges that have one)."""
    import networkx  # only needed here; the rest of the module works without it

    structure = self.structure
    heights = structure.heights
    start = structure.start
    exits = set(structure.exits)
    graph = networkx.DiGraph()
    for r, c in zip(*heights.nonzero()):  # the locations, row by row
        cell = (int(r), int(c))
        graph.add_node(cell, height=int(heights[cell]), start=cell == start, exit=cell in exits)
    edges, traversable, probability = self._edge_data()
    for k in range(len(edges)):
        r1, c1, r2, c2 = (int(x) for x in edges[k])
        attributes = {"traversable": bool(traversable[k])}
        if probability is not None and probability[k] == probability[k]:  # not NaN
            attributes["probability"] = float(probability[k])
        graph.add_edge((r1, c1), (r2, c2), **attributes)
    return graph


def _map_write(self, path):
    """Writes the map as termes-map/1 JSON (read it back with termes.read_map)."""
    with open(path, "w", encoding="utf-8") as out:
        out.write(self.to_json())


def _structure_write(self, path):
    """Writes the structure in the text format (read it back with Structure.read)."""
    with open(path, "w", encoding="utf-8") as out:
        out.write(self.to_text())


Map.to_networkx = _map_to_networkx
Map.write = _map_write
Structure.write = _structure_write
