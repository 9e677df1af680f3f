"""Every registered compiler on small structures of every generator family."""

import os
import signal
import threading
import time

import pytest

import termes

COMPILERS = [c["name"] for c in termes.compilers()]
FAMILIES = ["flat", "random-buildable", "random-unbuildable", "rafts", "terrain"]
COMPLETE = {c["name"] for c in termes.compilers() if c["complete"]}


def test_registry():
    entries = termes.compilers()
    assert entries[0]["name"] == termes.default_compiler == "exact"
    assert {"exact", "sat", "bfd", "bfd0", "bfd-planar", "edge-csp", "location-csp"} <= set(COMPILERS)
    for entry in entries:
        assert entry["description"]
        assert isinstance(entry["parameters"], dict)
    assert "phases" in next(e for e in entries if e["name"] == "sat")["parameters"]


@pytest.mark.parametrize("family", FAMILIES)
@pytest.mark.parametrize("compiler", COMPILERS)
def test_every_compiler_on_every_family(compiler, family):
    for size in (5, 6):
        for seed in (1, 2):
            generated = termes.generate(family, size, seed=seed)
            structure = generated.structure
            result = termes.compile(structure, compiler, time_limit=30)
            assert result.compiler == compiler
            assert result.status in ("map", "unbuildable", "undecided")
            assert result.stats["seconds"] >= 0 and result.stats["peak_rss_kb"] > 0
            if result.status == "map":
                valid, lines = termes.validate(structure, result.map)
                assert valid, lines
                assert lines == []
                assert result.map.structure == structure
            else:
                assert result.map is None
                assert result.reason
            if generated.witness is not None:
                # A buildable family: its witness is valid and no compiler may call it unbuildable.
                assert termes.validate(structure, generated.witness).valid
                assert result.status != "unbuildable"
                if compiler in COMPLETE:
                    assert result.status == "map"
            if generated.unbuildable_reason:
                assert result.status != "map"
                if compiler in COMPLETE:
                    assert result.status == "unbuildable"


def test_generate():
    for family in FAMILIES:
        generated = termes.generate(family, 7, seed=5, max_height=4)
        structure, witness = generated
        assert structure == generated.structure
        assert (structure.rows, structure.cols) == (7, 7)
        assert structure.problem == ""
        assert int(structure.heights.max()) <= (4 if family.startswith("random") else 10**6)
        assert (witness is not None) == (family in ("flat", "random-buildable"))
        assert bool(generated.unbuildable_reason) == (family in ("random-unbuildable", "rafts"))
    # Deterministic for a seed, different for another.
    assert termes.generate("terrain", 9, seed=3).structure == termes.generate("terrain", 9, seed=3).structure
    assert termes.generate("terrain", 9, seed=3).structure != termes.generate("terrain", 9, seed=4).structure
    assert len(termes.generate("terrain", 12, exits=3).structure.exits) == 3


def test_parameters_and_limits():
    structure = termes.generate("random-buildable", 6, seed=4).structure
    assert termes.compile(structure, "sat", phases="none").status == "map"
    assert termes.compile(structure, "sat", blocks=True).status == "map"
    assert termes.compile(structure, objective="any").status == "map"
    with pytest.raises(ValueError, match="unknown compiler"):
        termes.compile(structure, "no-such-compiler")
    with pytest.raises(ValueError):
        termes.compile(structure, "bfd", no_such_parameter=1)
    with pytest.raises(ValueError):
        termes.compile(structure, "sat", phases="sideways")
    with pytest.raises(ValueError):
        termes.compile(structure, "bfd", variable_ordering="dom")
    with pytest.raises(ValueError):
        termes.compile(structure, time_limit=-1)


def test_time_limit_stops_a_long_search():
    structure = termes.generate("terrain", 80).structure
    started = time.monotonic()
    result = termes.compile(structure, "edge-csp", time_limit=0.5)
    assert time.monotonic() - started < 10
    assert result.status == "undecided"
    assert "time limit" in result.reason


@pytest.mark.parametrize("compiler", ["edge-csp", "exact"])
def test_ctrl_c_interrupts_compile(compiler):
    # Both run for more than 5 s on these structures; SIGINT after 0.5 s must stop them soon.
    # (exact: seed 2, about 8 s in its SAT phase; seed 1 it decides in 0.04 s by a certificate.)
    if compiler == "edge-csp":
        structure = termes.generate("terrain", 80).structure
    else:
        structure = termes.generate("terrain", 150, seed=2).structure
    # A shell without job control starts background commands with SIGINT ignored, and Python
    # then leaves it so; the test needs Python's usual handler.
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    timer = threading.Timer(0.5, os.kill, (os.getpid(), signal.SIGINT))
    started = time.monotonic()
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            termes.compile(structure, compiler, time_limit=60)
        assert time.monotonic() - started < 5
    finally:
        timer.cancel()
        signal.signal(signal.SIGINT, previous)


def test_compile_releases_the_gil():
    # While one thread compiles, another keeps running Python code.
    structure = termes.generate("terrain", 80).structure
    ticks = []
    stop = threading.Event()

    def tick():
        while not stop.is_set():
            ticks.append(1)
            time.sleep(0.01)

    thread = threading.Thread(target=tick)
    thread.start()
    try:
        termes.compile(structure, "edge-csp", time_limit=0.5)
    finally:
        stop.set()
        thread.join()
    # About 50 in 0.5 s; with the GIL held throughout there would be at most one.
    assert len(ticks) >= 5
