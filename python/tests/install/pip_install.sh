#!/usr/bin/env bash
# The ctest check of `pip install ./python` (python/CMakeLists.txt, python_pip_install):
#   pip_install.sh PYTHON REPOSITORY BUILD SCRATCH
# makes a virtual environment as docs/python.md says (python3 -m venv --system-site-packages),
# installs the module into it with pip and no package index (the extension of BUILD, brought up
# to date by the build backend), and from a folder outside the repository imports it, uses it, and
# checks that interpreters that cannot load it are told why: one without numpy, one whose
# extension suffix differs, and pyenv's interpreters where there are any.
set -euo pipefail
python="$1" repository="$2" build="$3" scratch="$4"
rm -rf "$scratch"
mkdir -p "$scratch/outside"
"$python" -m venv --system-site-packages "$scratch/venv"
venv="$scratch/venv/bin/python"
"$venv" -m pip install --no-index --no-cache-dir --disable-pip-version-check \
  --config-settings=build-dir="$build" "$repository/python" >"$scratch/pip.log" 2>&1 ||
  { cat "$scratch/pip.log"; echo "FAIL: pip install ./python"; exit 1; }
grep -E "^Successfully installed" "$scratch/pip.log"

cd "$scratch/outside"
site="$("$venv" -c 'import sysconfig; print(sysconfig.get_paths()["platlib"])')"
"$venv" "$repository/python/tests/install/check_installed.py" "$site"

# An interpreter without numpy: -S leaves out every site folder but the one given (and with it
# Debian's numpy).
message="$("$venv" -S -c "import sys; sys.path.insert(0, '$site'); import termes" 2>&1)" &&
  { echo "FAIL: termes imported without numpy"; exit 1; }
grep -q "termes needs numpy" <<<"$message" ||
  { echo "$message"; echo "FAIL: no message about numpy"; exit 1; }
echo "without numpy: $(tail -n 1 <<<"$message" | cut -c1-150)..."

# An extension built for another interpreter: the installed package with the extension renamed.
mkdir -p other
cp -r "$site/termes" other/
for module in other/termes/_termes.*.so; do mv "$module" other/termes/_termes.cpython-399-x86_64-linux-gnu.so; done
message="$(PYTHONPATH="$PWD/other" "$venv" -c "import termes" 2>&1)" &&
  { echo "FAIL: termes imported with another interpreter's extension"; exit 1; }
grep -q "termes cannot load its C++ extension" <<<"$message" && grep -q "built as" <<<"$message" ||
  { echo "$message"; echo "FAIL: no message about the extension"; exit 1; }
echo "another interpreter's extension: $(tail -n 1 <<<"$message" | cut -c1-150)..."

# pyenv's interpreters (on this kind of machine first on PATH): each imports termes, or is told
# why it cannot.
for other in /root/.pyenv/versions/3.*/bin/python3; do
  [ -x "$other" ] || continue
  if message="$(PYTHONPATH="$site" "$other" -c "import termes; termes.Structure.from_text('1S 1E').heights" 2>&1)"; then
    echo "$other: imports and uses termes"
  elif grep -qE "termes needs numpy|termes cannot load its C\+\+ extension" <<<"$message"; then
    echo "$other: $(tail -n 1 <<<"$message" | cut -c1-110)..."
  else
    echo "$message"
    echo "FAIL: $other failed without saying why"
    exit 1
  fi
done
echo "pip install: every check passed"
