#!/usr/bin/env bash
# The ctest check of the bash completion (packaging/CMakeLists.txt):
#   check_bash_completion.sh COMPLETION_FILE TERMES_DIR TERMES_BENCH_DIR
# completes command lines as bash does on TAB, against the real programs, and compares with what
# their --help lists.
set -uo pipefail
# shellcheck source=/dev/null
source "$1"
export PATH="$2:$3:$PATH"
failures=0 checks=0

# expect "WORD..." "EXPECTED...": completing the last word of WORD... offers exactly EXPECTED.
expect() {
  local -a words
  read -r -a words <<<"$1"
  [[ "$1" == *" " ]] && words+=("")
  COMP_WORDS=("${words[@]}")
  COMP_CWORD=$((${#words[@]} - 1))
  COMPREPLY=()
  case "${words[0]}" in
    termes) _termes ;;
    termes-bench) _termes_bench ;;
  esac
  checks=$((checks + 1))
  if [ "${COMPREPLY[*]}" != "$2" ]; then
    echo "FAIL: '$1<TAB>' offers '${COMPREPLY[*]}', expected '$2'"
    failures=$((failures + 1))
  fi
}

compilers="$(termes-bench --help | awk '/^Registered compilers:/ {on = 1; next} on && /^[^ ]/ {on = 0} on && NF {print $1}' | paste -sd' ')"
[ -n "$compilers" ] || { echo "FAIL: termes-bench --help lists no compilers"; exit 1; }
expect "termes " "compile validate generate render optimize simulate repair --help --version"
expect "termes ren" "render"
expect "termes compile --comp" "--compiler"
expect "termes compile --compiler " "$compilers"
expect "termes compile --format " "json ascii svg"
expect "termes compile --set phas" "phases="
families="$(termes generate --help | grep -oE 'FAMILY TEXT:\{[^}]*\}' | sed -E 's/.*\{(.*)\}/\1/; s/,/ /g')"
[ -n "$families" ] || { echo "FAIL: termes generate --help lists no families"; exit 1; }
expect "termes generate " "$families"
expect "termes generate flat --size 3 " ""
expect "termes render s.txt --compiler bfd" "$(tr ' ' '\n' <<<"$compilers" | grep '^bfd' | paste -sd' ')"
bench_families="$(termes-bench --help | grep -E '^ +--family ' | sed -E 's/^ +--family [A-Z .]+ +//; s/ \(.*//; s/,? or /, /; s/, / /g')"
expect "termes-bench --family " "$bench_families"
expect "termes-bench --compiler " "$compilers all"
expect "termes-bench --experiment " "fig4"
expect "termes-bench --sh" "--shard"
expect "termes-bench --runs 3 --family r" "$(tr ' ' '\n' <<<"$bench_families" | grep '^r' | paste -sd' ')"
echo "$((checks - failures)) passed, $failures failed"
[ "$failures" -eq 0 ]
