"""The build backend of `pip install ./python` (PEP 517), with nothing but the standard library.

The module `termes` is a C++ extension over the libraries of the whole repository, built by its
CMake project (python/CMakeLists.txt, target termes_python); this backend runs that build and puts
what it made into a wheel. It needs no package from an index: pyproject.toml names no build
requirements and points at this folder (an in-tree backend, PEP 517 "backend-path"), so pip
installs offline, with or without build isolation. What the build needs comes from Debian's
packages (build.sh): CMake, a C++20 compiler, the libraries, pybind11-dev and python3-dev (or the
headers of the interpreter that runs pip).

Configuration (pip's --config-settings, or the environment):
  build-dir=DIR (TERMES_BUILD_DIR)  the CMake build folder: an existing one (for example
      build/release, already built) is reused as it is configured, and only termes_python is
      brought up to date in it; a new one is configured for the interpreter that runs pip.
      A relative DIR is taken from the top of the repository. Default:
      build/python-<interpreter>-<version> there, kept between installs so that a second
      install rebuilds only what changed.
  jobs=N (CMAKE_BUILD_PARALLEL_LEVEL)  parallel compile jobs (default: the number of cores).

docs/python.md ("Installing with pip") says what works and how long it takes.
"""

import base64
import hashlib
import os
import pathlib
import re
import shutil
import subprocess
import sys
import sysconfig
import zipfile

_PYTHON_DIR = pathlib.Path(__file__).resolve().parent.parent
_REPOSITORY = _PYTHON_DIR.parent
_NAME = "termes"


class BuildError(RuntimeError):
    """A build step failed; the message says which and what to do."""


def _version():
    text = (_REPOSITORY / "CMakeLists.txt").read_text(encoding="utf-8")
    match = re.search(r"project\(\s*termes\s+VERSION\s+([0-9][0-9.]*)", text)
    if not match:
        raise BuildError(f"{_REPOSITORY / 'CMakeLists.txt'}: no `project(termes VERSION x.y.z)`")
    return match.group(1)


def _setting(config_settings, name, variable):
    value = (config_settings or {}).get(name)
    if isinstance(value, list):  # given more than once: the last one counts
        value = value[-1]
    return value if value else os.environ.get(variable) or None


def _wheel_tag():
    """cp311-cp311-linux_x86_64 for Debian 12's CPython: the extension is for exactly this
    interpreter's ABI."""
    if sys.implementation.name != "cpython":
        raise BuildError(f"the termes module is built for CPython; this is {sys.implementation.name}")
    python = f"cp{sys.version_info.major}{sys.version_info.minor}"
    abi = python + ("d" if sysconfig.get_config_var("Py_DEBUG") else "")
    platform = sysconfig.get_platform().replace("-", "_").replace(".", "_")
    return f"{python}-{abi}-{platform}"


def _run(command, what):
    print(f"termes build backend: {what}: {' '.join(str(c) for c in command)}", flush=True)
    try:
        subprocess.run([str(c) for c in command], check=True)
    except FileNotFoundError:
        raise BuildError(f"{what}: {command[0]} is not installed (on Debian 12: ./build.sh "
                         "installs what the build needs, or apt-get install cmake ninja-build "
                         "g++)") from None
    except subprocess.CalledProcessError as error:
        raise BuildError(
            f"{what} failed (exit status {error.returncode}); its output is above") from None


def _build_module(config_settings):
    """Builds termes_python and returns the folder that holds the package `termes`."""
    cmake = shutil.which("cmake")
    if cmake is None:
        raise BuildError("cmake is not installed (on Debian 12: apt-get install cmake, or "
                         "./build.sh, which installs everything the build needs)")
    given = _setting(config_settings, "build-dir", "TERMES_BUILD_DIR")
    if given:
        build = _REPOSITORY / given  # relative: to the top of the repository
    else:
        build = _REPOSITORY / "build" / (
            f"python-{sys.implementation.name}-{sys.version_info.major}.{sys.version_info.minor}")
    if not (build / "CMakeCache.txt").exists():
        configure = [cmake, "-S", _REPOSITORY, "-B", build, "-DCMAKE_BUILD_TYPE=Release",
                     "-DTERMES_PYTHON=ON", "-DTERMES_BUILD_TESTS=OFF",
                     f"-DPython3_EXECUTABLE={sys.executable}"]
        if shutil.which("ninja"):
            configure += ["-G", "Ninja"]
        _run(configure, "configuring the CMake build")
    jobs = _setting(config_settings, "jobs", "CMAKE_BUILD_PARALLEL_LEVEL") or str(os.cpu_count() or 1)
    _run([cmake, "--build", build, "--target", "termes_python", "--parallel", jobs],
         "building the extension")
    package = build / "python" / _NAME
    suffix = sysconfig.get_config_var("EXT_SUFFIX")
    modules = sorted(package.glob("_termes*.so"))
    if not any(m.name == "_termes" + suffix for m in modules):
        found = ", ".join(m.name for m in modules) or "none"
        raise BuildError(
            f"{build} built the extension for another interpreter (found {found}; this Python, "
            f"{sys.executable}, loads _termes{suffix}). Build for this one: pass no build-dir "
            f"(a build folder of its own is configured), or configure {build} with "
            f"-DPython3_EXECUTABLE={sys.executable}")
    return package, suffix


def _metadata(version):
    return "\n".join([
        "Metadata-Version: 2.1",
        f"Name: {_NAME}",
        f"Version: {version}",
        "Summary: Compilers and tools for TERMES robot-collective structures",
        f"Requires-Python: =={sys.version_info.major}.{sys.version_info.minor}.*",
        "Requires-Dist: numpy",
        "Provides-Extra: networkx",
        "Requires-Dist: networkx; extra == \"networkx\"",
        "",
        "The Python module of the TERMES toolkit (docs/python.md of its repository): structures,",
        "every registered compiler, the one validator, the generators, transition probabilities",
        "and the construction simulator.",
        "",
    ])


def _dist_info(version):
    return f"{_NAME}-{version}.dist-info"


def _write_metadata(folder, version, tag):
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "METADATA").write_text(_metadata(version), encoding="utf-8")
    (folder / "WHEEL").write_text(
        f"Wheel-Version: 1.0\nGenerator: termes_build_backend {version}\n"
        f"Root-Is-Purelib: false\nTag: {tag}\n", encoding="utf-8")
    (folder / "top_level.txt").write_text(_NAME + "\n", encoding="utf-8")


def _record_line(name, data):
    digest = base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode()
    return f"{name},sha256={digest},{len(data)}"


# PEP 517 hooks.

def get_requires_for_build_wheel(config_settings=None):
    return []


def prepare_metadata_for_build_wheel(metadata_directory, config_settings=None):
    version = _version()
    _write_metadata(pathlib.Path(metadata_directory) / _dist_info(version), version, _wheel_tag())
    return _dist_info(version)


def build_wheel(wheel_directory, config_settings=None, metadata_directory=None):
    version, tag = _version(), _wheel_tag()
    try:
        package, suffix = _build_module(config_settings)
    except BuildError as error:
        sys.exit(f"termes build backend: {error}")
    files = [p for p in sorted(package.iterdir())
             if p.is_file() and (p.suffix == ".py" or p.name == "_termes" + suffix)]
    wheel = pathlib.Path(wheel_directory) / f"{_NAME}-{version}-{tag}.whl"
    info = _dist_info(version)
    staging = pathlib.Path(wheel_directory) / f".{info}"
    shutil.rmtree(staging, ignore_errors=True)
    _write_metadata(staging, version, tag)
    record = []
    with zipfile.ZipFile(wheel, "w", compression=zipfile.ZIP_DEFLATED) as archive:
        for path in files:
            name = f"{_NAME}/{path.name}"
            data = path.read_bytes()
            archive.writestr(zipfile.ZipInfo.from_file(path, name), data,
                             compress_type=zipfile.ZIP_DEFLATED)
            record.append(_record_line(name, data))
        for path in sorted(staging.iterdir()):
            name = f"{info}/{path.name}"
            data = path.read_bytes()
            archive.writestr(name, data)
            record.append(_record_line(name, data))
        record.append(f"{info}/RECORD,,")
        archive.writestr(f"{info}/RECORD", "\n".join(record) + "\n")
    shutil.rmtree(staging, ignore_errors=True)
    print(f"termes build backend: wrote {wheel.name} from {package}", flush=True)
    return wheel.name
