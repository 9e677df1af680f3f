"""Run by pip_install.sh from a folder outside the repository with the virtual environment's
python: the module installed by pip is the one imported, and it works (numpy included)."""

import os
import sys

site = os.path.realpath(sys.argv[1])
import termes  # noqa: E402

where = os.path.realpath(termes.__file__)
assert where.startswith(site + os.sep), f"imported {where}, not the installed module in {site}"
structure = termes.Structure.from_text("1S 1 1\n1 2 1\n1 1 1E\n")
assert structure.heights.sum() == 10, structure.heights  # numpy
result = termes.compile(structure)
assert result.status == "map", result.reason
assert termes.validate(structure, result.map).valid
print(f"imported {where} (termes {termes.__version__}): compiled and validated a map")
