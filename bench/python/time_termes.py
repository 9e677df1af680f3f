#!/usr/bin/env python3
"""Times `termes.compile(..., "location-csp")` through the Python module on flat N x N structures
(start top-left, exit bottom-right), median of 3, every map checked by termes.validate: the
other half of the side-by-side timing in docs/results.md ("Python bindings").

    PYTHONPATH=build/release/python /usr/bin/python3 bench/python/time_termes.py 20 50 100
"""
import sys
import time

import numpy as np
import termes

print("size,seconds")
for n in [int(a) for a in sys.argv[1:]]:
    times = []
    for _ in range(3):
        started = time.perf_counter()
        s = termes.Structure.from_heights(np.ones((n, n), dtype=int), start=(0, 0),
                                          exits=[(n - 1, n - 1)])
        result = termes.compile(s, "location-csp")
        times.append(time.perf_counter() - started)
        valid, _ = termes.validate(s, result.map)
        assert result.status == "map" and valid
    print(f"{n},{sorted(times)[1]:.4f}", flush=True)
