"""Loads the C++ extension termes._termes, or says why this interpreter cannot and what to do.

Two things make an interpreter unable to use the module, and both used to surface late, as a
failure at the first use of numpy or as a bare "No module named 'termes._termes'":
- numpy is missing (pybind11 imports it only when an array is first made);
- the extension was built for another Python: another version or ABI (its file name ends in that
  interpreter's EXT_SUFFIX), or none was built at all (the source folder python/termes itself).
_build_info.py, written by the build (python/CMakeLists.txt), says which interpreter it was.
"""

import importlib
import os
import sys
import sysconfig

_HOW_TO_INSTALL = (
    "Build and install the module for this interpreter with `python -m pip install ./python` "
    "from the repository (a virtual environment made with `/usr/bin/python3 -m venv "
    "--system-site-packages` sees Debian's numpy), or run Debian's /usr/bin/python3 with "
    "PYTHONPATH=build/release/python after the normal build; docs/python.md")


def _interpreter():
    return f"{sys.executable} (Python {sys.version.split()[0]})"


def _check_numpy():
    try:
        import numpy  # noqa: F401  (only checked for here)
    except ImportError as error:
        raise ImportError(
            f"termes needs numpy, which this interpreter, {_interpreter()}, cannot import "
            f"({error}). Install it for this interpreter (Debian: apt-get install python3-numpy "
            f"for /usr/bin/python3; elsewhere `python -m pip install numpy`), or use an "
            f"interpreter that has it. {_HOW_TO_INSTALL}.") from None


def _build_info():
    try:
        return importlib.import_module("termes._build_info")
    except ImportError:
        return None


def load_extension():
    _check_numpy()
    try:
        return importlib.import_module("termes._termes")
    except ImportError as error:
        package = os.path.dirname(os.path.abspath(__file__))
        suffix = sysconfig.get_config_var("EXT_SUFFIX")
        info = _build_info()
        found = sorted(name for name in os.listdir(package)
                       if name.startswith("_termes.") and name.endswith(".so"))
        if info is None and not found:
            built = (f"{package} is the package's source folder, which has no compiled "
                     "extension")
        else:
            built = f"{package} has {', '.join(found) or 'no compiled extension'}"
            if info is not None:
                built += (f", built as {info.extension_file} for {info.python_executable} "
                          f"(Python {info.python_version})")
        raise ImportError(
            f"termes cannot load its C++ extension ({error}): {built}, and this interpreter, "
            f"{_interpreter()}, loads extensions named _termes{suffix}. {_HOW_TO_INSTALL}."
        ) from error
