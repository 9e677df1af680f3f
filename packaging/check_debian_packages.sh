#!/usr/bin/env bash
# The ctest check of `cpack -G DEB` (packaging/CMakeLists.txt):
#   check_debian_packages.sh BUILD OUT VERSION MAN_PAGES(0|1) PYTHON(0|1) CONSUMER_SOURCES
# builds the Debian packages of BUILD into OUT, and checks them: their files (dpkg-deb -c), the
# dependencies they declare and that apt-get can resolve them on this machine (a simulated
# install: nothing is installed), `termes --version` and a compile from the extracted package,
# and the CMake package of libtermes-dev, relocated, found by the consumer project. Exit 77 (ctest:
# skipped) where dpkg-deb or cpack's DEB generator is not available.
set -euo pipefail
build="$1" out="$2" version="$3" man_pages="$4" python="$5" consumer="$6"

command -v dpkg-deb >/dev/null || { echo "skipped: dpkg-deb not found (not Debian?)"; exit 77; }
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

rm -rf "$out"
mkdir -p "$out"
cpack -G DEB --config "$build/CPackConfig.cmake" -B "$out" >"$out/cpack.log" 2>&1 ||
  { cat "$out/cpack.log"; echo "FAIL: cpack -G DEB"; exit 1; }
architecture="$(dpkg --print-architecture)"
programs="$out/termes_${version}_${architecture}.deb"
dev="$out/libtermes-dev_${version}_${architecture}.deb"
module="$out/python3-termes_${version}_${architecture}.deb"
packages=("$programs" "$dev")
[ "$python" = 1 ] && packages+=("$module")
for deb in "${packages[@]}"; do
  [ -f "$deb" ] || { ls -l "$out"; echo "FAIL: cpack made no $(basename "$deb")"; exit 1; }
  echo "$(basename "$deb"): $(du -k "$deb" | cut -f1) KiB; Depends: $(dpkg-deb -f "$deb" Depends)"
done

# has DEB PATH...: every path is in the package.
has() {
  local deb="$1" listing
  shift
  listing="$(dpkg-deb -c "$deb" | awk '{print $6}')"
  for path in "$@"; do
    grep -qxF "./$path" <<<"$listing" || fail "$(basename "$deb") lacks /$path"
  done
}
# depends DEB PACKAGE...: the package declares a dependency on each.
depends() {
  local deb="$1" declared
  shift
  declared="$(dpkg-deb -f "$deb" Depends)"
  for package in "$@"; do
    grep -qE "(^|, )$package( |,|$)" <<<"$declared" || fail "$(basename "$deb") does not depend on $package"
  done
}

has "$programs" usr/bin/termes usr/bin/termes-bench usr/bin/csp-examples \
  usr/share/bash-completion/completions/termes usr/share/bash-completion/completions/termes-bench \
  usr/share/doc/termes/README.md usr/share/doc/termes/guide.md
[ "$man_pages" = 1 ] && has "$programs" usr/share/man/man1/termes.1.gz \
  usr/share/man/man1/termes-bench.1.gz usr/share/man/man1/csp-examples.1.gz
depends "$programs" libc6 'libstdc\+\+6' 'libfmt[0-9]+' 'libmimalloc[0-9.]+' 'libnlopt[0-9]+'
has "$dev" usr/lib/cmake/termes/termesConfig.cmake usr/lib/cmake/termes/termesConfigVersion.cmake \
  usr/lib/cmake/termes/FindCaDiCaL.cmake usr/lib/cmake/termes/termes-csp-targets.cmake \
  usr/lib/libtermes_csp.a usr/lib/libtermes_registry.a usr/include/csp/csp.hpp \
  usr/include/termes/model/structure.hpp usr/include/termes/compilers/compiler.hpp \
  usr/include/bfd/registry.hpp
depends "$dev" libboost-graph-dev libfmt-dev nlohmann-json3-dev libeigen3-dev libnlopt-cxx-dev \
  libcadical-dev
if [ "$python" = 1 ]; then
  has "$module" usr/lib/python3/dist-packages/termes/__init__.py \
    usr/lib/python3/dist-packages/termes/_build_info.py
  dpkg-deb -c "$module" | grep -qE '/termes/_termes\.cpython-[^/]*\.so$' ||
    fail "python3-termes lacks the extension _termes.cpython-*.so"
  depends "$module" python3 python3-numpy 'libfmt[0-9]+'
fi

# The dependencies resolve: apt-get plans the install of the packages without doing it.
if command -v apt-get >/dev/null; then
  apt-get install --simulate --no-install-recommends "${packages[@]}" >"$out/apt-simulate.log" 2>&1 ||
    { cat "$out/apt-simulate.log"; fail "apt-get cannot install the packages (simulated)"; }
fi

# The programs and man pages of the extracted package.
root="$out/extracted"
for deb in "${packages[@]}"; do dpkg-deb -x "$deb" "$root"; done
reported="$("$root/usr/bin/termes" --version)"
[ "$reported" = "termes $version" ] || fail "extracted termes --version says '$reported'"
echo "extracted: $reported; $("$root/usr/bin/termes-bench" --version)"
printf '1S 1 1\n1 2 1\n1 1 1E\n' >"$out/small.txt"
"$root/usr/bin/termes" validate "$out/small.txt" <("$root/usr/bin/termes" compile "$out/small.txt" 2>/dev/null) ||
  fail "the extracted termes does not compile and validate a small structure"
if [ "$man_pages" = 1 ]; then
  zcat "$root/usr/share/man/man1/termes.1.gz" | grep -q '^\.SS "termes compile"' ||
    fail "termes(1) has no section for termes compile"
  zcat "$root/usr/share/man/man1/termes-bench.1.gz" | grep -q -- 'experiment' ||
    fail "termes-bench(1) does not describe --experiment"
fi

# libtermes-dev relocated: the consumer project finds every component under the extracted /usr.
cmake -S "$consumer" -B "$out/consumer" -DCMAKE_PREFIX_PATH="$root/usr" >"$out/consumer.log" 2>&1 ||
  { cat "$out/consumer.log"; fail "the consumer project does not configure against libtermes-dev"; }
grep -q "termes_DIR:PATH=$root/usr/lib/cmake/termes" "$out/consumer/CMakeCache.txt" ||
  fail "the consumer project found another termes package than the extracted one"

if [ "$failures" -gt 0 ]; then
  echo "$failures check(s) failed"
  exit 1
fi
echo "debian packages: every check passed"
