#!/usr/bin/env bash
# clang-tidy 14 over src/ and render/ with the checked-in .clang-tidy (findings are errors),
# reading the compile commands of build/ (configured here if it is not yet).
#   TIDY_JOBS  files checked at once (nproc)     TIDY_TIMEOUT  seconds for the whole run (1200)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${TIDY_BUILD_DIR:-$here/build}
"$here/scripts/deps.sh"
if [[ ! -f $build/compile_commands.json ]]; then
  cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release -DSLIDERLAB_WERROR=ON >/dev/null
fi
# the compile commands are g++'s: clang does not know some of its warning flags
log=$(mktemp)
trap 'rm -f "$log"' EXIT
status=0
timeout --kill-after=30 "${TIDY_TIMEOUT:-1200}" \
  run-clang-tidy -clang-tidy-binary clang-tidy-14 -p "$build" -j "${TIDY_JOBS:-$(nproc)}" -quiet \
  -extra-arg=-Wno-unknown-warning-option "$here/(src|render)/.*\.cc$" >"$log" 2>&1 || status=$?
# the findings and their context, without colours and the per-file banners
sed 's/\x1b\[[0-9;]*m//g' "$log" |
  grep -v -E '^(clang-tidy-14 |[0-9]+ warnings? (and [0-9]+ errors? )?generated|Suppressed [0-9]+ warnings|Use -header-filter|Enabled checks:|Running clang-tidy for|$)' || true
((status == 0)) && echo "clang-tidy: clean" || echo "clang-tidy: findings (exit $status)"
exit "$status"
