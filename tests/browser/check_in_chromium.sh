#!/usr/bin/env bash
# The pictures in a real browser (docs/visual.md): headless Chromium loads the replay page of
# `termes simulate --replay --compare` and the isometric SVGs of `termes render --format iso`
# (bricks at 8 x 8, a surface at 100 x 100) without a single console message, takes screenshots
# of the replay at its first and its last step, and reads back what the last frame shows: in
# each panel the height checksum the page computes from the heights it draws must equal the
# checksum of the structure file, computed here independently, with every brick in place.
#   check_in_chromium.sh TERMES_BINARY SCREENSHOT_FOLDER
# Exit 77 (ctest: skipped) only where Chromium is not installed.
set -euo pipefail
termes="$1"
screenshots="$2"

browser="$(command -v chromium || command -v chromium-browser || true)"
if [ -z "$browser" ]; then
  echo "SKIP: Chromium is not installed (Debian package chromium; ./build.sh test installs it)"
  exit 77
fi
mkdir -p "$screenshots"
work="$(mktemp -d /tmp/termes-browser-XXXXXX)"
trap '[ -n "${KEEP:-}" ] || rm -rf "$work"' EXIT
console="$work/console.log"

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

# browse URL [FLAGS...]: Chromium without a window; the DOM (with --dump-dom) on standard output,
# the console on $console. Virtual time: the page's scripts see 20 s pass, however loaded the
# machine, so nothing here depends on the wall clock. --no-sandbox: tests may run as root.
browse() {
  local url="$1"
  shift
  timeout 180 "$browser" --headless --disable-gpu --no-sandbox --no-first-run \
    --user-data-dir="$work/profile" --enable-logging=stderr --v=0 \
    --virtual-time-budget=20000 "$@" "$url" 2>>"$console"
}
console_messages() { grep -c ":CONSOLE" "$console" || true; }

# The console check can fail: a page that logs and throws is caught.
cat >"$work/noisy.html" <<'PAGE'
<!DOCTYPE html><html><body><script>console.error("expected"); null.f();</script></body></html>
PAGE
browse "file://$work/noisy.html" --dump-dom >/dev/null
[ "$(console_messages)" -ge 2 ] || fail "Chromium's console messages are not seen on its log"
: >"$console"

# The structure, its map, optimised probabilities, the replay of both side by side.
"$termes" generate random-buildable --size 8 --seed 5 --max-height 3 --witness "$work/m.json" >"$work/s.txt"
"$termes" optimize "$work/s.txt" "$work/m.json" --method gradient --output "$work/o.json" 2>/dev/null
"$termes" simulate "$work/s.txt" "$work/m.json" --robots 5 --replay "$work/replay.html" \
  --compare "$work/o.json" >"$work/runs.csv" 2>"$work/simulate.err"
"$termes" render "$work/s.txt" "$work/o.json" --format iso --output "$work/s.svg" --quiet
"$termes" generate terrain --size 100 --seed 2 >"$work/t.txt"
"$termes" render "$work/t.txt" --format iso --output "$work/t.svg" --quiet

# The structure's checksum (termes::height_checksum: h = h * 31 + height mod 2^32, row-major,
# short rows padded with 0) and brick count, from the text file.
read -r expected_checksum expected_bricks < <(awk '
  BEGIN { rows = 0; cols = 0 }
  /^[[:space:]]*(#|$)/ { next }
  { n = split($0, token, /[[:space:],]+/); k = 0
    for (t = 1; t <= n; ++t) if (token[t] != "") { v = token[t]; sub(/[SsEe]$/, "", v); if (v == ".") v = 0; cell[rows, k++] = v + 0 }
    width[rows++] = k; if (k > cols) cols = k }
  END { h = 0; bricks = 0
        for (r = 0; r < rows; ++r) for (c = 0; c < cols; ++c) { v = (c < width[r]) ? cell[r, c] : 0; h = (h * 31 + v) % 4294967296; bricks += v }
        printf "%.0f %.0f\n", h, bricks }' "$work/s.txt")

# panel_values DOM ATTRIBUTE: the attribute's value in every panel, one per line.
panel_values() { grep -o "<section class=\"run\"[^>]*" "$1" | grep -o "$2=\"[0-9]*\"" | grep -o "[0-9]*"; }

browse "file://$work/replay.html#end" --dump-dom >"$work/end.html"
[ "$(grep -o '<section class="run"' "$work/end.html" | wc -l)" -eq 2 ] || fail "the replay does not show two panels"
for checksum in $(panel_values "$work/end.html" data-checksum); do
  [ "$checksum" = "$expected_checksum" ] ||
    fail "the last frame shows heights with checksum $checksum, the structure's is $expected_checksum"
done
for bricks in $(panel_values "$work/end.html" data-bricks); do
  [ "$bricks" = "$expected_bricks" ] || fail "the last frame shows $bricks bricks, the structure has $expected_bricks"
done
# The first panel's counters are the simulator's (the CSV row of run 1: run,seed,outcome,steps,trips,wasted).
IFS=, read -r _ _ _ steps trips wasted < <(sed -n 2p "$work/runs.csv")
[ "$(panel_values "$work/end.html" data-step | head -1)" = "$steps" ] || fail "steps differ from the simulator's $steps"
[ "$(panel_values "$work/end.html" data-trips | head -1)" = "$trips" ] || fail "trips differ from the simulator's $trips"
[ "$(panel_values "$work/end.html" data-wasted-trips | head -1)" = "$wasted" ] ||
  fail "wasted trips differ from the simulator's $wasted"

browse "file://$work/replay.html#step=0" --dump-dom >"$work/start.html"
for checksum in $(panel_values "$work/start.html" data-checksum); do
  [ "$checksum" = 0 ] || fail "the first frame is not the empty site (checksum $checksum)"
done

browse "file://$work/replay.html#step=0" --window-size=1280,720 --screenshot="$screenshots/replay-start.png" >/dev/null
browse "file://$work/replay.html#end" --window-size=1280,720 --screenshot="$screenshots/replay-end.png" >/dev/null
for shot in replay-start replay-end; do
  [ "$(stat -c %s "$screenshots/$shot.png")" -gt 10000 ] || fail "$shot.png is (nearly) empty"
done
cmp -s "$screenshots/replay-start.png" "$screenshots/replay-end.png" && fail "the first and the last frame look the same"

for svg in s t; do
  browse "file://$work/$svg.svg" --dump-dom >"$work/$svg.dom"
  grep -q "<svg" "$work/$svg.dom" || fail "$svg.svg: Chromium shows no SVG"
  grep -q "parsererror" "$work/$svg.dom" && fail "$svg.svg: Chromium cannot parse it"
done
browse "file://$work/s.svg" --window-size=900,700 --screenshot="$screenshots/iso.png" >/dev/null

messages="$(console_messages)"
if [ "$messages" -ne 0 ]; then
  grep ":CONSOLE" "$console" >&2
  fail "$messages console messages"
fi
echo "replay and pictures checked in $("$browser" --version 2>/dev/null | head -1); checksum $expected_checksum, $expected_bricks bricks; screenshots in $screenshots"
