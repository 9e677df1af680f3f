#!/usr/bin/env python3
"""Times termes-decay's Location-CSP on flat N x N structures (start top-left, exit bottom-right),
for the side-by-side timing of docs/results.md ("Python bindings"). termes-decay is not part of
this project: fetch it yourself and give its folder.

    /usr/bin/python3 bench/python/time_termes_decay.py TERMES_DECAY_FOLDER 20 50 100

Prints one CSV row per size: size,seconds,solutions. Only its compiler is timed
(read_structGraph, LocationCSP, Solver.backtracking_search with sol_limit=1); the modules it
imports for plotting and optimisation are replaced by empty stand-ins, since the search does
not use them and Debian 12 lacks some of them.
"""
import os
import sys
import time
import types

for name in ["scipy", "scipy.optimize", "matplotlib", "matplotlib.pyplot", "seaborn", "cv2",
             "PIL", "PIL.Image", "holoviews", "holoviews.plotting", "holoviews.plotting.bokeh",
             "holoviews.plotting.bokeh.styles", "tqdm"]:
    sys.modules.setdefault(name, types.ModuleType(name))
sys.modules["scipy.optimize"].minimize = None
sys.modules["holoviews.plotting.bokeh.styles"].font_size = None
sys.modules["tqdm"].tqdm = None
sys.modules["PIL"].Image = sys.modules["PIL.Image"]

# Its search writes each solution into data/temp/ of its own folder.
folder = os.path.abspath(sys.argv[1])
os.makedirs(os.path.join(folder, "data", "temp"), exist_ok=True)
os.chdir(folder)
sys.path.insert(0, os.path.join(folder, "src"))
import numpy as np  # noqa: E402
from CRC_Analysis import read_structGraph  # noqa: E402
from CRC_Policy import LocationCSP, Solver  # noqa: E402

print("size,seconds,solutions")
for n in [int(a) for a in sys.argv[2:]]:
    started = time.perf_counter()
    graph, start, end = read_structGraph(np.ones((n, n), dtype=int))
    _, solutions = Solver().backtracking_search(csp=LocationCSP(graph, start, end), sol_limit=1)
    print(f"{n},{time.perf_counter() - started:.3f},{len(solutions)}", flush=True)
