#!/usr/bin/env bash
# clang-tidy 14 over src/ and render/ with the checked-in .clang-tidy (findings are errors),
# reading the compile commands of build/ (configured here if it is not yet). A file whose
# preprocessed text, compile command, .clang-tidy and clang-tidy version are those of an
# earlier clean check is not checked again (scripts/tidy_files.py; the cache is kept in
# TIDY_CACHE, '' for none).
#   TIDY_JOBS  files checked at once (nproc)     TIDY_TIMEOUT  seconds for the whole run (1200)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${TIDY_BUILD_DIR:-$here/build}
"$here/scripts/deps.sh" test
if [[ ! -f $build/compile_commands.json ]]; then
  source "$here/scripts/cmake_env.sh"
  configure "$build" -DCMAKE_BUILD_TYPE=Release -DSLIDERLAB_WERROR=ON
fi
# --foreground keeps it in the caller's process group, so a stage limit stops it too
timeout --foreground --kill-after=30 "${TIDY_TIMEOUT:-1200}" \
  python3 "$here/scripts/tidy_files.py" "$build" "$here" "$here/(src|render)/.*\\.cc$" \
  --jobs "${TIDY_JOBS:-$(nproc)}" --cache "${TIDY_CACHE-${XDG_CACHE_HOME:-$HOME/.cache}/sliderlab/tidy}"
